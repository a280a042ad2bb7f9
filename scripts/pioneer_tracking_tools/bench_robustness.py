#!/usr/bin/env python3
"""How far the robot may be from the controller's model: the default law on plants whose theta1
and theta2 are 0.3x to 3x the nominal ones, behind 0 to 3 samples of actuation latency, and on the
driver-model robot (profile `driver`), against the same law without the response estimate, the
paper's kinematic part and Kanayama through the same inverse dynamics told the true latency.

Usage: bench_robustness.py [--runner PATH] [--seeds N] [--first-seed S] [--jobs N] [--out DIR]
                           [--smoke] [--no-docs]

Every run: lab's noise, the laser off, the controller keeping the nominal theta (it is not told
the plant); trajectories the paper's circle and eight (config/scenarios). A cell is the p95 over
the seeds of the max error after reaching the path, and the largest share over the seeds of the
commands at a limit once on the path (20 % or more: the sign of a limit cycle). Seeds 1..10 by default.

Writes DIR/runs.csv, DIR/bench_robustness.md and, unless --no-docs, the block `bench_robustness`
of docs/benchmarks.md and docs/images/bench_robustness.png.
--smoke: one seed of a few cells into a temporary directory, docs untouched.
"""
import argparse
import csv
import json
import os
import sys
import tempfile

from .blocks import check_block, replace_block
from .runner import ROOT, DEFAULT_RUNNER, run_parallel, run_runner, scenario_path
from .stats import percentile

IMAGE = os.path.join(ROOT, "docs", "images", "bench_robustness.png")
NOMINAL = dict(theta1=0.24089, theta2=0.2424, theta3=-0.00093603, theta4=0.99629,
               theta5=-0.0037256, theta6=1.0915)  # Theta::nominal()
SCALES = [0.3, 0.5, 1.0, 2.0, 3.0]
LATENCIES = [0, 1, 2, 3]
TRAJECTORIES = ["circle", "eight"]
# label -> runner arguments; {latency} is the plant's latency [s].
METHODS = [
    ("linear_algebra, default", []),
    ("default without estimate_response", ["--set", "controller.estimate_response=false"]),
    ("kinematic-only", ["--set", "controller.kinematic_only=true", "--set",
                        "controller.mid_heading=false", "--set", "controller.predict_step=false"]),
    ("kanayama_dynamic + latency told", ["--set", "controller.method=kanayama_dynamic", "--set",
                                         "controller.latency={latency}"]),
]
LIMIT_CYCLE = 0.2  # share of the commands at a limit on the path from which a cell is a cycle


def plants():
    """(label, runner arguments, latency [s]) of every plant of the grid, then the driver."""
    out = []
    for s in SCALES:
        th = dict(NOMINAL, theta1=NOMINAL["theta1"] * s, theta2=NOMINAL["theta2"] * s)
        theta = "{" + ", ".join("%s: %.9g" % kv for kv in th.items()) + "}"
        for n in LATENCIES:
            out.append(("x%g, %d" % (s, n), ["--set", "profile.name=lab", "--set",
                                             "profile.latency_samples=%d" % n, "--set",
                                             "robot.theta=" + theta], 0.1 * n))
    out.append(("driver", ["--set", "profile.name=driver"], 0.3))
    return out


def run_cell(runner, method, trajectory, plant, seed, tmp):
    margs = next(a for m, a in METHODS if m == method)
    pargs, lat = next((a, lat) for p, a, lat in plants() if p == plant)
    out = os.path.join(tmp, "%d-%s-%s-%d" % ([m for m, _ in METHODS].index(method), trajectory,
                                             plant.replace(", ", "_"), seed))
    args = ["--preset", "default"] + [a.replace("{latency}", "%g" % lat) for a in margs] + \
        pargs + ["--seed", str(seed), "--set", "robot.laser.enabled=false"]
    run_runner(runner, scenario_path(trajectory), out, args)
    with open(os.path.join(out, "summary.json")) as f:
        s = json.load(f)
    return dict(method=method, trajectory=trajectory, plant=plant, seed=seed,
                reached=s["reached"], max_error_m=s["max_error_m"],
                saturated_fraction=s.get("saturated_fraction"))


def cell(rows):
    """(p95 max [mm] or None, max saturated share, reached, n)."""
    ok = [r for r in rows if r["reached"]]
    mx = [1e3 * r["max_error_m"] for r in ok]
    sat = [r["saturated_fraction"] or 0.0 for r in ok]
    return (percentile(mx, 0.95) if mx else None, max(sat) if sat else None, len(ok), len(rows))


def tables(rows, seeds):
    by = {}
    for r in rows:
        by.setdefault((r["method"], r["trajectory"], r["plant"]), []).append(r)
    out = ["Seeds %s, lab noise, the controller keeping the nominal theta. Rows: the plant's "
           "theta1, theta2 as a multiple of the nominal ones, and its latency in samples (`driver`: "
           "the driver-model robot). Cells: p95 over the seeds of the max error after reaching "
           "[mm] / the largest share of commands at a limit on the path [%%]; **bold**: that share "
           "%d %% or more — the sign of a limit cycle (a robot 3x slower than theta also needs "
           "its limits to keep up); `n/N`: only n of N runs reached the path." %
           (seeds, int(100 * LIMIT_CYCLE)), ""]
    for tr in TRAJECTORIES:
        out.append("**%s**" % tr)
        out.append("")
        out.append("| plant | " + " | ".join(m for m, _ in METHODS) + " |")
        out.append("|---|" + "---|" * len(METHODS))
        for p, _, _ in plants():
            cells = []
            for m, _ in METHODS:
                p95, sat, n, total = cell(by.get((m, tr, p), []))
                if p95 is None:
                    cells.append("not reached")
                    continue
                text = "%.1f / %.0f" % (p95, 100 * sat)
                if sat >= LIMIT_CYCLE:
                    text = "**%s**" % text
                if n < total:
                    text += " (%d/%d)" % (n, total)
                cells.append(text)
            out.append("| %s | %s |" % (p, " | ".join(cells)))
        out.append("")
    out.append("Summary over the plants and both trajectories: cells at a limit in under 20 % "
               "of the steps (and every run reaching the path), and the worst p95 max:")
    out.append("")
    out.append("| method | under 20 % at a limit | worst p95 max [mm] |")
    out.append("|---|---|---|")
    for m, _ in METHODS:
        good, worst, total = 0, 0.0, 0
        for tr in TRAJECTORIES:
            for p, _, _ in plants():
                if not by.get((m, tr, p)):
                    continue  # not run (--smoke)
                p95, sat, n, t = cell(by.get((m, tr, p), []))
                total += 1
                if p95 is None:
                    worst = float("inf")
                    continue
                good += sat < LIMIT_CYCLE and n == t
                worst = max(worst, p95)
        out.append("| %s | %d/%d | %.1f |" % (m, good, total, worst))
    return "\n".join(out) + "\n"


def plot(rows, path):
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    import numpy as np
    by = {}
    for r in rows:
        by.setdefault((r["method"], r["trajectory"], r["plant"]), []).append(r)
    shown = ["default without estimate_response", "linear_algebra, default"]
    fig, axes = plt.subplots(len(TRAJECTORIES), len(shown), figsize=(10, 8.5))
    fig.subplots_adjust(hspace=0.45, top=0.9)
    for i, tr in enumerate(TRAJECTORIES):
        for j, m in enumerate(shown):
            grid = np.full((len(SCALES), len(LATENCIES)), np.nan)
            for a, s in enumerate(SCALES):
                for b, n in enumerate(LATENCIES):
                    p95, _, _, _ = cell(by.get((m, tr, "x%g, %d" % (s, n)), []))
                    grid[a, b] = p95 if p95 is not None else np.nan
            ax = axes[i][j]
            im = ax.imshow(np.log10(grid), vmin=0.0, vmax=2.3, cmap="viridis_r", origin="lower",
                           aspect="auto")
            for a in range(len(SCALES)):
                for b in range(len(LATENCIES)):
                    ax.text(b, a, "—" if np.isnan(grid[a, b]) else "%.0f" % grid[a, b],
                            ha="center", va="center", fontsize=9,
                            color="white" if grid[a, b] > 30 else "black")
            ax.set_xticks(range(len(LATENCIES)))
            ax.set_xticklabels([str(n) for n in LATENCIES])
            ax.set_yticks(range(len(SCALES)))
            ax.set_yticklabels(["%gx" % s for s in SCALES])
            ax.set_xlabel("plant latency [samples]")
            if j == 0:
                ax.set_ylabel("plant theta1, theta2")
            ax.set_title("%s: %s" % (tr, m), fontsize=10)
    fig.colorbar(im, ax=axes, label="log10 p95 max error [mm]", shrink=0.8)
    fig.suptitle("Plants unlike the model: p95 max error after reaching [mm] (lower is better)")
    os.makedirs(os.path.dirname(path), exist_ok=True)
    fig.savefig(path, dpi=90)
    plt.close(fig)


def publish(rows, seed_text, no_docs):
    """Prints the tables; unless no_docs, writes the picture and the docs block."""
    body = tables(rows, seed_text)
    print(body)
    if no_docs:
        return
    plot(rows, IMAGE)
    replace_block("bench_robustness", (
        "Generated by `scripts/bench_robustness.py` (%d runs).\n\n" % len(rows)) + body +
        "\n![robustness to the plant](images/bench_robustness.png)\n")


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--runner", default=DEFAULT_RUNNER)
    ap.add_argument("--seeds", type=int, default=10)
    ap.add_argument("--first-seed", type=int, default=1)
    ap.add_argument("--jobs", type=int, default=os.cpu_count() or 2)
    ap.add_argument("--out", default=os.path.join(ROOT, "results", "bench_robustness"))
    ap.add_argument("--smoke", action="store_true")
    ap.add_argument("--no-docs", action="store_true")
    ap.add_argument("--from-csv", help="no runs: tables and picture from this runs.csv")
    args = ap.parse_args(argv)
    if not args.no_docs and not args.smoke:
        check_block("bench_robustness")
    if args.from_csv:
        with open(args.from_csv) as f:
            rows = [dict(r, seed=int(r["seed"]), reached=r["reached"] == "True",
                         max_error_m=float(r["max_error_m"]) if r["max_error_m"] else None,
                         saturated_fraction=float(r["saturated_fraction"] or 0.0))
                    for r in csv.DictReader(f)]
        seeds = sorted({r["seed"] for r in rows})
        publish(rows, "%d-%d" % (seeds[0], seeds[-1]), args.no_docs)
        return 0
    if not os.access(args.runner, os.X_OK):
        print("bench_robustness: no runner at %s (build first: bash scripts/build.sh)"
              % args.runner)
        return 2
    seeds = list(range(args.first_seed, args.first_seed + args.seeds))
    cells = [(m, tr, p) for m, _ in METHODS for tr in TRAJECTORIES for p, _, _ in plants()]
    holder = None
    if args.smoke:
        seeds = seeds[:1]
        cells = [(m, "eight", p) for m, _ in METHODS[:2] for p in ("x0.3, 0", "driver")]
        holder = tempfile.TemporaryDirectory()
        args.out, args.no_docs = holder.name, True
    os.makedirs(args.out, exist_ok=True)
    runs = os.path.join(args.out, "runs")
    calls = {(m, tr, p, s): (lambda m=m, tr=tr, p=p, s=s: run_cell(args.runner, m, tr, p, s, runs))
             for m, tr, p in cells for s in seeds}
    print("bench_robustness: %d runs" % len(calls), file=sys.stderr)
    results, failures = run_parallel(calls, jobs=args.jobs, every=200, what="robustness runs")
    rows = sorted(results.values(), key=lambda r: (r["method"], r["trajectory"], r["plant"],
                                                  r["seed"]))
    with open(os.path.join(args.out, "runs.csv"), "w", newline="") as f:
        w = csv.DictWriter(f, fieldnames=list(rows[0].keys()) if rows else ["method"])
        w.writeheader()
        w.writerows(rows)
    seed_text = ("%d-%d" % (seeds[0], seeds[-1])) if len(seeds) > 1 else str(seeds[0])
    if args.smoke:
        body = tables(rows, seed_text)
        print(body)
        ok = not failures and len(rows) == len(calls) and all(r["reached"] for r in rows)
        print("bench_robustness --smoke: %s (%d runs)" % ("ok" if ok else "FAILED", len(rows)))
        return 0 if ok else 1
    if failures:
        print("bench_robustness: %d runs failed; docs not updated" % len(failures),
              file=sys.stderr)
        return 1
    with open(os.path.join(args.out, "bench_robustness.md"), "w") as f:
        f.write(tables(rows, seed_text))
    publish(rows, seed_text, args.no_docs)
    return 0


if __name__ == "__main__":
    sys.exit(main())
