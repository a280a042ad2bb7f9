#!/usr/bin/env python3
"""The tracking suite: the paper's law and the project's default law against the baselines,
same simulator.

Usage: bench_tracking.py [--runner PATH] [--seeds N] [--first-seed S] [--jobs N] [--out DIR]
                         [--smoke] [--no-docs] [--only LABEL ...]

Methods (all through the same runner, limits and plant): linear_algebra with the paper preset
(the law as printed, reversing allowed as (A2) prints it) and with the project's default preset
(the law with mid_heading, predict_step, exact_inverse, estimate_latency, estimate_response and
estimate_offset with offset_slope); the default with each of those switched off in turn, with the latency told
instead of estimated, with online theta, with velocity_ramp and with the delta observer; the baselines: the paper's kinematic part only (kinematic_only),
Kanayama et al. (1990), the same through the default's inverse dynamics (kanayama_dynamic) and
through eq. (7) as printed, with the latency told to its Smith predictor, and pure pursuit
(Coulter 1992), with the gains tuned by
scripts/tune_baselines.py on seeds 1000-1009 (the ControllerParams defaults); and nonlinear MPC on
the same model (method nmpc, Ipopt; horizon and weights tuned the same way), with and without the
latency told to its predictor, compared with the default law in a table of its own (p95 ratio
default/NMPC per cell).
Trajectories: the paper's circle and eight (config/scenarios, their own start states) and a
family of random smooth trajectories, one per seed (random_trajectory() below: written as CSV
and scenario files into DIR/scenarios).
Profiles: ideal (nominal plant), lab (laser plant), lab+loaded (lab with the loaded plant),
lab_jitter+loaded (the latency jittering 80-120 ms, loaded plant), driver (a robot that is not the
theta model: the velocity follows the set-point ramped at the driver's acceleration limits, three
samples of latency, quantised commands and odometry, as RosAria drives AMRISim).
Seeds 1..20 by default (the tuning used 1000-1009).

Writes DIR/runs.csv (every run), DIR/bench_tracking.md (the tables), and unless --no-docs the
block `bench_tracking` of docs/benchmarks.md and docs/images/bench_tracking.png (p95 of the max
error per method, trajectory and profile). Statistics: median and nearest-rank p95 over the
seeds of the max and RMS error after reaching the path (the runner's summary); runs that never
reach the path are counted in `reached` and left out of the statistics.
--smoke: 1 seed of a few cells into a temporary directory, docs untouched (the harness works).
--only LABEL (repeatable): run only the methods with these labels (e.g. the default and the NMPC
rows: --only "linear_algebra, default" --only nmpc --only "nmpc + latency told"); docs untouched.
The NMPC rows are the slow ones: one Ipopt solve per sample (a few ms) instead of microseconds.
"""
import argparse
import csv
import json
import math
import os
import random
import sys
import tempfile
import time

from .blocks import check_block, replace_block
from .runner import ROOT, DEFAULT_RUNNER, run_parallel, run_runner, scenario_path
from .stats import median, percentile

IMAGE = os.path.join(ROOT, "docs", "images", "bench_tracking.png")

# label -> runner arguments; {latency} is the profile's actuation latency [s].
METHODS = [
    ("linear_algebra, paper preset", ["--preset", "paper"]),
    ("linear_algebra, default", ["--preset", "default"]),
    # The default's parts, one at a time switched off (what each contributes).
    ("default without mid_heading", ["--preset", "default", "--set",
                                     "controller.mid_heading=false"]),
    ("default without predict_step", ["--preset", "default", "--set",
                                      "controller.predict_step=false"]),
    ("default without exact_inverse", ["--preset", "default", "--set",
                                       "controller.exact_inverse=false"]),
    ("default without estimate_response", ["--preset", "default", "--set",
                                           "controller.estimate_response=false"]),
    ("default without estimate_offset", ["--preset", "default", "--set",
                                         "controller.estimate_offset=false"]),
    ("default without offset_slope", ["--preset", "default", "--set",
                                      "controller.offset_slope=false"]),
    ("default, latency told instead of estimated",
     ["--preset", "default", "--set", "controller.estimate_latency=false", "--set",
      "controller.latency={latency}"]),
    ("default + online theta", ["--preset", "default", "--set", "controller.adaptive=true"]),
    ("default + velocity_ramp", ["--preset", "default", "--set", "controller.velocity_ramp=true"]),
    ("default + delta observer", ["--preset", "default", "--set",
                                  "controller.estimate_disturbance=true"]),
    # The baselines. The kinematic-only law is the paper's kinematic part (the default's options
    # that act on eq. 15 off, as before); kanayama_dynamic goes through the same inverse dynamics
    # as the default (exact_inverse), and through eq. (7) as printed in its own row.
    ("kinematic-only (linear_algebra without eq. 7)",
     ["--preset", "default", "--set", "controller.kinematic_only=true", "--set",
      "controller.mid_heading=false", "--set", "controller.predict_step=false"]),
    ("kanayama", ["--preset", "default", "--set", "controller.method=kanayama"]),
    ("kanayama_dynamic", ["--preset", "default", "--set", "controller.method=kanayama_dynamic"]),
    ("kanayama_dynamic + latency told",
     ["--preset", "default", "--set", "controller.method=kanayama_dynamic", "--set",
      "controller.latency={latency}"]),
    ("kanayama_dynamic, eq. 7 as printed",
     ["--preset", "default", "--set", "controller.method=kanayama_dynamic", "--set",
      "controller.exact_inverse=false"]),
    ("pure_pursuit", ["--preset", "default", "--set", "controller.method=pure_pursuit"]),
    # Nonlinear MPC on the same model and limits (the precision reference; include/
    # pioneer_tracking/core/nmpc.hpp), its CPU-time budget off so that the runs are deterministic
    # (the iteration cap remains).
    ("nmpc", ["--preset", "default", "--set", "controller.method=nmpc", "--set",
              "controller.nmpc_time_budget=0"]),
    ("nmpc + latency told", ["--preset", "default", "--set", "controller.method=nmpc", "--set",
                             "controller.nmpc_time_budget=0", "--set",
                             "controller.latency={latency}"]),
]
OURS = "linear_algebra, default"
BASELINES = ["kinematic-only (linear_algebra without eq. 7)", "kanayama", "kanayama_dynamic",
             "kanayama_dynamic + latency told", "kanayama_dynamic, eq. 7 as printed",
             "pure_pursuit"]
NMPC = ["nmpc", "nmpc + latency told"]
PLOTTED = ["linear_algebra, paper preset", OURS] + BASELINES + NMPC
# name -> (runner arguments, the profile's latency a told compensation uses [s])
PROFILES = [
    ("ideal", ["--set", "profile.name=ideal"], 0.0),
    ("lab", ["--set", "profile.name=lab"], 0.1),
    ("lab+loaded", ["--set", "profile.name=lab", "--plant", "loaded"], 0.1),
    ("lab_jitter+loaded", ["--set", "profile.name=lab_jitter", "--plant", "loaded"], 0.1),
    ("driver", ["--set", "profile.name=driver"], 0.3),
]
TRAJECTORIES = ["circle", "eight", "random"]

RANDOM_DURATION = 60.0  # [s]
RANDOM_DT = 0.1         # [s] spacing of the CSV points (the loader splines them)


def random_trajectory(seed):
    """A smooth reference from `seed`: a unicycle-like point with speed 0.15-0.4 m/s and turn rate
    a sum of three random sinusoids (|rate| <= 0.6 rad/s, below omega_max = 1.05 rad/s with room
    for the correction), integrated at RANDOM_DT; and the robot's start, 0.2 m beside the
    reference's start, heading 0.3 rad off. Returns (points [(t, x, y)], initial dict)."""
    rng = random.Random(seed)
    speed = [(rng.uniform(0.03, 0.08), rng.uniform(0.05, 0.3), rng.uniform(0, 2 * math.pi))
             for _ in range(2)]
    turn = [(rng.uniform(0.1, 0.2), rng.uniform(0.05, 0.5), rng.uniform(0, 2 * math.pi))
            for _ in range(3)]
    psi0 = rng.uniform(-math.pi, math.pi)

    def v(t):
        return 0.27 + sum(a * math.sin(w * t + p) for a, w, p in speed)

    def w(t):
        return sum(a * math.sin(w_ * t + p) for a, w_, p in turn)

    pts, x, y, psi, t = [], 0.0, 0.0, psi0, 0.0
    n = int(round(RANDOM_DURATION / RANDOM_DT))
    sub = 10
    for k in range(n + 1):
        t = k * RANDOM_DT
        pts.append((t, x, y))
        h = RANDOM_DT / sub
        for j in range(sub):  # midpoint rule, fine steps
            tm = t + (j + 0.5) * h
            pm = psi + 0.5 * h * w(t + j * h)
            x += h * v(tm) * math.cos(pm)
            y += h * v(tm) * math.sin(pm)
            psi += h * w(tm)
    side = rng.choice([-1.0, 1.0])
    initial = dict(x=-0.2 * side * math.sin(psi0), y=0.2 * side * math.cos(psi0),
                   psi=psi0 + rng.choice([-0.3, 0.3]), u=0.0, omega=0.0)
    return pts, initial


def write_random_scenario(seed, directory):
    """DIR/random_SEED.csv and DIR/random_SEED.yaml (the scenario); returns the yaml's path."""
    os.makedirs(directory, exist_ok=True)
    pts, init = random_trajectory(seed)
    csv_path = os.path.join(directory, "random_%d.csv" % seed)
    with open(csv_path, "w") as f:
        f.write("# random smooth trajectory, seed %d (scripts/bench_tracking.py)\nt,x,y\n" % seed)
        for t, x, y in pts:
            f.write("%.3f,%.9f,%.9f\n" % (t, x, y))
    yaml_path = os.path.join(directory, "random_%d.yaml" % seed)
    with open(yaml_path, "w") as f:
        f.write("# Generated by scripts/bench_tracking.py: a random smooth trajectory (seed %d).\n"
                "name: random_%d\n"
                "description: \"random smooth trajectory, seed %d\"\n"
                "trajectory: {type: csv, file: random_%d.csv}\n"
                "robot:\n  theta: auto\n  a: 0.2\n  u_max: 0.6\n"
                "  omega_max: 1.0471975511965976\n"
                "  initial: {x: %.9f, y: %.9f, psi: %.9f, u: 0.0, omega: 0.0}\n"
                "profile: {name: ideal}\n"
                "controller: {preset: default, theta: nominal, period: 0.1}\n"
                "metrics: {reach_threshold: 0.05}\n"
                % (seed, seed, seed, seed, init["x"], init["y"], init["psi"]))
    return yaml_path


def scenario_for(trajectory, seed, scenario_dir):
    if trajectory == "random":
        path = os.path.join(scenario_dir, "random_%d.yaml" % seed)
        return path if os.path.exists(path) else write_random_scenario(seed, scenario_dir)
    return scenario_path(trajectory)


def method_args(label, latency):
    for name, args in METHODS:
        if name == label:
            return [a.replace("{latency}", "%g" % latency) for a in args]
    raise KeyError(label)


def run_cell(runner, method, trajectory, profile, seed, tmp, scenario_dir, extra=()):
    """One run; returns the row of runs.csv."""
    pargs, lat = next((a, lat) for n, a, lat in PROFILES if n == profile)
    out = os.path.join(tmp, "%s-%s-%s-%d" % (METHODS.index(next(m for m in METHODS
                                                                 if m[0] == method)),
                                             trajectory, profile, seed))
    run_runner(runner, scenario_for(trajectory, seed, scenario_dir), out,
               method_args(method, lat) + pargs + ["--seed", str(seed), "--set",
                                                   "robot.laser.enabled=false"] + list(extra))
    with open(os.path.join(out, "summary.json")) as f:
        s = json.load(f)
    return dict(method=method, trajectory=trajectory, profile=profile, seed=seed,
                reached=s["reached"], max_error_m=s["max_error_m"], rms_error_m=s["rms_error_m"],
                reach_time_s=s["reach_time_s"], final_error_m=s["final_error_m"],
                saturated_fraction=s.get("saturated_fraction"))


def stats(rows):
    """(median max, p95 max, median RMS, p95 RMS) in mm over the reached runs, and n reached."""
    ok = [r for r in rows if r["reached"]]
    if not ok:
        return None, 0
    mx = [1e3 * r["max_error_m"] for r in ok]
    rms = [1e3 * r["rms_error_m"] for r in ok]
    return (median(mx), percentile(mx, 0.95), median(rms), percentile(rms, 0.95)), len(ok)


def cell_text(st):
    if st is None:
        return "—"
    return "%.1f / %.1f" % (st[0], st[1])


def tables(rows, seeds):
    by = {}
    for r in rows:
        by.setdefault((r["trajectory"], r["method"], r["profile"]), []).append(r)
    out = []
    out.append("Seeds %s; the cells are **median / p95** over the seeds in mm, after reaching the "
               "path (5 cm). Max = the largest error, RMS = its root mean square. "
               "`reached` counts the runs that reached the path (the others are left out)."
               % seeds)
    out.append("")
    heads = []
    for p, _, _ in PROFILES:
        heads += ["%s max" % p, "%s RMS" % p]
    out.append("| trajectory | method | " + " | ".join(heads) + " | reached |")
    out.append("|---|---|" + "---|" * len(heads) + "---|")
    for tr in TRAJECTORIES:
        for m, _ in METHODS:
            cells, reached, total = [], 0, 0
            for p, _, _ in PROFILES:
                rr = by.get((tr, m, p), [])
                st, n = stats(rr)
                reached += n
                total += len(rr)
                cells += [cell_text(st), "—" if st is None else "%.1f / %.1f" % (st[2], st[3])]
            if total == 0:
                continue
            out.append("| %s | %s | %s | %d/%d |" % (tr, m, " | ".join(cells), reached, total))
    out.append("")
    # A limit cycle shows as commands at a limit: the share of them once on the path.
    out.append("Commands at a limit once on the path (a limit cycle saturates), `driver` profile, "
               "median / max over the seeds [%]:")
    out.append("")
    out.append("| method | " + " | ".join(TRAJECTORIES) + " |")
    out.append("|---|" + "---|" * len(TRAJECTORIES))
    for m, _ in METHODS:
        cells = []
        for tr in TRAJECTORIES:
            v = sorted(100.0 * r["saturated_fraction"] for r in by.get((tr, m, "driver"), [])
                       if r.get("saturated_fraction") is not None)
            cells.append("%.0f / %.0f" % (median(v), v[-1]) if v else "—")
        if any(c != "—" for c in cells):
            out.append("| %s | %s |" % (m, " | ".join(cells)))
    out.append("")
    # Headline: ours against the best baseline by p95 of the max error.
    out.append("Headline, p95 of the max error [mm]: ours (`%s`) against the best baseline "
               "(of %s) per trajectory and profile." % (OURS, ", ".join(BASELINES)))
    out.append("")
    out.append("| trajectory | profile | ours | best baseline | its p95 | ratio ours/best |")
    out.append("|---|---|---|---|---|---|")
    for tr in TRAJECTORIES:
        for p, _, _ in PROFILES:
            st, _ = stats(by.get((tr, OURS, p), []))
            if st is None and not by.get((tr, OURS, p)):
                continue
            best = None
            for b in BASELINES:
                bs, _ = stats(by.get((tr, b, p), []))
                if bs is not None and (best is None or bs[1] < best[1]):
                    best = (b, bs[1])
            ours = st[1] if st else float("nan")
            out.append("| %s | %s | %.1f | %s | %s | %s |" % (
                tr, p, ours, best[0] if best else "—", "%.1f" % best[1] if best else "—",
                "%.2f" % (ours / best[1]) if best and st else "—"))
    if any(by.get((tr, m, p)) for tr in TRAJECTORIES for m in NMPC for p, _, _ in PROFILES):
        out.append("")
        out.append(nmpc_table(by))
    return "\n".join(out) + "\n"


def nmpc_table(by):
    """Ours against NMPC (the better of its rows per cell) by p95 of the max error; target: the
    ratio at most 1.2."""
    out = ["Ours (`%s`) against nonlinear MPC on the same model (the better of %s per cell), "
           "p95 of the max error [mm]; the ratio ours/NMPC (target ≤ 1.2)." % (
               OURS, ", ".join("`%s`" % m for m in NMPC)),
           "",
           "| trajectory | profile | ours | NMPC | which | ratio ours/NMPC |",
           "|---|---|---|---|---|---|"]
    for tr in TRAJECTORIES:
        for p, _, _ in PROFILES:
            st, _ = stats(by.get((tr, OURS, p), []))
            best = None
            for m in NMPC:
                ms, _ = stats(by.get((tr, m, p), []))
                if ms is not None and (best is None or ms[1] < best[1]):
                    best = (m, ms[1])
            if best is None and st is None:
                continue
            out.append("| %s | %s | %s | %s | %s | %s |" % (
                tr, p, "%.1f" % st[1] if st else "—", "%.1f" % best[1] if best else "—",
                best[0] if best else "—", "%.2f" % (st[1] / best[1]) if best and st else "—"))
    return "\n".join(out)


def plot(rows, path):
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    by = {}
    for r in rows:
        by.setdefault((r["trajectory"], r["method"], r["profile"]), []).append(r)
    fig, axes = plt.subplots(1, len(TRAJECTORIES), figsize=(15, 6.0), sharey=True)
    width = 0.8 / len(PLOTTED)
    colors = plt.get_cmap("tab10")
    for ax, tr in zip(axes, TRAJECTORIES):
        for i, m in enumerate(PLOTTED):
            ys = []
            for p, _, _ in PROFILES:
                st, _ = stats(by.get((tr, m, p), []))
                ys.append(st[1] if st else float("nan"))
            xs = [j + (i - (len(PLOTTED) - 1) / 2) * width for j in range(len(PROFILES))]
            ax.bar(xs, ys, width, label=m if tr == TRAJECTORIES[0] else None, color=colors(i))
            for x, y in zip(xs, ys):
                if y != y:  # no run reached the path
                    ax.text(x, 0.6, "not reached", rotation=90, fontsize=7, ha="center",
                            va="bottom", color=colors(i))
        ax.set_xticks(range(len(PROFILES)))
        ax.set_xticklabels([p for p, _, _ in PROFILES])
        ax.set_title(tr)
        ax.set_yscale("log")
        ax.set_ylim(0.5, 300.0)
        ax.grid(axis="y", which="both", alpha=0.3)
    axes[0].set_ylabel("p95 over seeds of the max error after reaching [mm]")
    fig.legend(fontsize=8, loc="lower center", ncol=4)
    fig.suptitle("Tracking: p95 max error per method and profile (lower is better)")
    fig.tight_layout(rect=(0, 0.1, 1, 1))
    os.makedirs(os.path.dirname(path), exist_ok=True)
    fig.savefig(path, dpi=90)
    plt.close(fig)


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--runner", default=DEFAULT_RUNNER)
    ap.add_argument("--seeds", type=int, default=20)
    ap.add_argument("--first-seed", type=int, default=1)
    ap.add_argument("--jobs", type=int, default=os.cpu_count() or 2)
    ap.add_argument("--out", default=os.path.join(ROOT, "results", "bench_tracking"))
    ap.add_argument("--smoke", action="store_true")
    ap.add_argument("--no-docs", action="store_true")
    ap.add_argument("--from-csv", help="no runs: tables and picture from this runs.csv")
    ap.add_argument("--nmpc-docs", action="store_true",
                    help="write the NMPC comparison (ours and the NMPC rows of this run) into "
                         "docs/benchmarks.md's bench_nmpc block (also with --only)")
    ap.add_argument("--only", action="append", metavar="LABEL",
                    help="run only this method (its label in METHODS; repeatable); docs untouched")
    args = ap.parse_args(argv)
    labels = [m for m, _ in METHODS]
    for o in args.only or []:
        if o not in labels:
            print("bench_tracking: --only %r is none of: %s" % (o, "; ".join(labels)))
            return 2
    if not os.access(args.runner, os.X_OK):
        print("bench_tracking: no runner at %s (build first: bash scripts/build.sh)" % args.runner)
        return 2
    seeds = list(range(args.first_seed, args.first_seed + args.seeds))
    cells = [(m, tr, p) for m, _ in METHODS for tr in TRAJECTORIES for p, _, _ in PROFILES
             if not args.only or m in args.only]
    if args.only:
        args.no_docs = True
    tmp_holder = None
    if args.smoke:
        seeds = seeds[:1]
        cells = [(m, tr, "lab") for m in (OURS, "kanayama", "kanayama_dynamic", "pure_pursuit")
                 for tr in ("circle", "random")]
        tmp_holder = tempfile.TemporaryDirectory()
        args.out = tmp_holder.name
        args.no_docs = True
    if args.nmpc_docs:
        check_block("bench_nmpc")
    if not args.no_docs:
        check_block("bench_tracking")
    if args.from_csv:
        return from_csv(args)
    t_start = time.monotonic()
    os.makedirs(args.out, exist_ok=True)
    scen_dir = os.path.join(args.out, "scenarios")
    for s in seeds:
        write_random_scenario(s, scen_dir)
    runs_dir = os.path.join(args.out, "runs")
    calls = {}
    for m, tr, p in cells:
        for s in seeds:
            calls[(m, tr, p, s)] = (lambda m=m, tr=tr, p=p, s=s: run_cell(
                args.runner, m, tr, p, s, runs_dir, scen_dir))
    print("bench_tracking: %d runs (%d methods x %d trajectories x %d profiles x %d seeds)"
          % (len(calls), len({c[0] for c in cells}), len(TRAJECTORIES), len(PROFILES), len(seeds)),
          file=sys.stderr)
    results, failures = run_parallel(calls, jobs=args.jobs, every=100, what="tracking runs")
    rows = sorted(results.values(), key=lambda r: (TRAJECTORIES.index(r["trajectory"]),
                                                  r["method"], r["profile"], r["seed"]))
    with open(os.path.join(args.out, "runs.csv"), "w", newline="") as f:
        w = csv.DictWriter(f, fieldnames=list(rows[0].keys()) if rows else ["method"])
        w.writeheader()
        w.writerows(rows)
    seed_text = ("%d-%d" % (seeds[0], seeds[-1])) if len(seeds) > 1 else str(seeds[0])
    body = tables(rows, seed_text)
    with open(os.path.join(args.out, "bench_tracking.md"), "w") as f:
        f.write(body)
    if args.smoke:
        # The harness must have produced every cell with numbers.
        bad = [k for k in calls if k not in results]
        ok = not failures and not bad and all(r["reached"] for r in rows) and \
            all(math.isfinite(r["max_error_m"]) for r in rows)
        print(body)
        print("bench_tracking --smoke: %s (%d runs)" % ("ok" if ok else "FAILED", len(rows)))
        return 0 if ok else 1
    if failures:
        print("bench_tracking: %d runs failed; docs not updated" % len(failures), file=sys.stderr)
        return 1
    if args.nmpc_docs:
        write_nmpc_docs(rows, seed_text, time.monotonic() - t_start)
    if not args.no_docs:
        write_docs(rows, body)
    print(body)
    return 0


def write_nmpc_docs(rows, seeds, seconds):
    by = {}
    for r in rows:
        by.setdefault((r["trajectory"], r["method"], r["profile"]), []).append(r)
    lines = ["| trajectory | method | " + " | ".join("%s max | %s RMS" % (p, p) for p, _, _ in
                                                      PROFILES) + " |",
             "|---|---|" + "---|" * (2 * len(PROFILES))]
    for tr in TRAJECTORIES:
        for m in [OURS] + NMPC:
            cells = []
            for p, _, _ in PROFILES:
                st = stats(by.get((tr, m, p), []))[0]
                cells += [cell_text(st), "—" if st is None else "%.1f / %.1f" % (st[2], st[3])]
            if any(by.get((tr, m, p)) for p, _, _ in PROFILES):
                lines.append("| %s | %s | %s |" % (tr, m, " | ".join(cells)))
    how = ("%.0f minutes with 2 jobs on this shared 2-core machine" % (seconds / 60.0)
           if seconds is not None else "runs.csv of several runs merged, --from-csv")
    text = ("Generated by `scripts/bench_tracking.py --only \"%s\" --only \"nmpc + latency "
            "told\" --nmpc-docs` (%d runs, seeds %s, %s). Cells: median / p95 over the seeds of "
            "the max error and of the RMS error after reaching [mm].\n\n" % (OURS, len(rows), seeds,
                                                                  how)) + \
        "\n".join(lines) + "\n\n" + nmpc_table(by) + "\n"
    replace_block("bench_nmpc", text)


def write_docs(rows, body):
    plot(rows, IMAGE)
    text = ("Generated by `scripts/bench_tracking.py` (%d runs); raw results: runs.csv in its "
            "output directory.\n\n" % len(rows)) + body + \
        "\n![p95 max error per method](images/bench_tracking.png)\n"
    replace_block("bench_tracking", text)


def from_csv(args):
    rows = []
    with open(args.from_csv) as f:
        for r in csv.DictReader(f):
            r["seed"] = int(r["seed"])
            r["reached"] = r["reached"] == "True"
            for k in ("max_error_m", "rms_error_m", "reach_time_s", "final_error_m",
                      "saturated_fraction"):
                if k not in r:
                    continue
                r[k] = float(r[k]) if r[k] not in ("", "None") else None
            rows.append(r)
    seeds = sorted({r["seed"] for r in rows})
    body = tables(rows, "%d-%d" % (seeds[0], seeds[-1]))
    if not args.no_docs:
        write_docs(rows, body)
    if args.nmpc_docs:
        write_nmpc_docs(rows, "%d-%d" % (seeds[0], seeds[-1]), None)
    print(body)
    return 0


if __name__ == "__main__":
    sys.exit(main())
