#!/usr/bin/env python3
"""The avoidance benchmark: the paper's force field against two classic baselines, headless.

Usage: bench_avoidance.py [--episodes N] [--seed S] [--methods M,...] [--set KEY=VALUE]...
                          [--runner PATH] [--jobs N] [--out DIR] [--smoke] [--no-docs]

Methods (avoidance.method, TrackerCore runs each): force_field (the paper's, Section 4),
potential_field (Khatib 1986), dwa (Fox, Burgard, Thrun 1997); core/local_planners.hpp.
Episodes, the same for every method (scripts/episodes.py generates both families):
  moving   part 2's generated episodes (episodes.episode): a person or a Pioneer crossing the line
           in the open, or coming along a corridor 2.5 m wide; N/2 of them;
  clutter  an open field with 10-20 random boxes and cylinders near a straight or S-curved 15 m
           reference, avoidable by construction (episodes.clutter_episode); N/2 of them.
  oncoming a person walking at the robot in a corridor 1.8-2.6 m wide (episodes.oncoming_episode);
           --oncoming of them (default 50);
  doorway  a wall across the path with a gap 0.9-1.2 m wide, off the reference
           (episodes.doorway_episode); --doorway of them (default 50).
Default N = 200 per method, seed 1 (the seed of part 2's table); the baselines were tuned on
seed 2 (scripts/tune_avoidance.py), the force field's paced variant on seeds 2 and 3, so the seed
reported is not a seed tuned on.

Metrics per episode, in the style of MRPB 1.0 (Wen et al. 2021, "MRPB 1.0: A unified benchmark
for the evaluation of mobile robot local planning approaches", ICRA 2021: safety = minimum distance
to obstacles and the share of time in the danger zone; efficiency = travel time, path length and
computation time per cycle; smoothness = mean |dv/dt|), all from the runner's outputs:
  success      no collision with the robot at fault (closing speed > 0.05 m/s) and arrived;
  no contact   no collision of any kind (also those the robot is not at fault for);
  arrived      within 0.25 m of the reference's end (where the tracker finishes) before the run ends;
  timeout      not arrived when the run ends (the trajectory's duration + 40 s);
  min clearance  footprint to the nearest obstacle over the run [m] (0: contact);
  danger share   share of the travel time with clearance < SAFETY_DISTANCE (0.2 m);
  error outside avoidance  RMS of |x_ref(t) - p| over the samples the method does not exclude
               (not avoiding or returning, Remark 6), t in [3 s, trajectory's end] (the first 3 s
               are the start from rest, alike for all); with the share of time it covers;
  travel time  first instant within 0.25 m of the end; path length of the controlled point until
               then; mean |du/dt| of the true u until then [m/s^2];
  time per call  wall time of TrackerCore::onOdometry (obstacles + avoidance + controller) per
               cycle, the run's mean (timing.json: NOT deterministic, unlike log.csv/summary.json).
Writes DIR/episodes.csv (one row per episode and method), DIR/table.md, the picture
docs/images/bench_avoid_clutter.png and the block `bench_avoidance` of docs/benchmarks.md.
--smoke: 2 episodes of each family per method in a temporary directory, docs untouched (the test
command checks the harness, not the numbers).
"""
import argparse
import csv
import json
import math
import os
import shutil
import sys
import tempfile

from . import episodes
from .blocks import check_block, replace_block
from .runner import ROOT, DEFAULT_RUNNER, run_parallel, run_runner
from .stats import median, percentile

METHODS = ("force_field", "potential_field", "dwa")
LABELS = {"force_field": "force field (paper)", "potential_field": "potential field (Khatib)",
          "dwa": "DWA (Fox et al.)"}
SAFETY_DISTANCE = 0.2  # [m] the danger zone: footprint clearance below this
START_SKIP = 3.0       # [s] the start from rest, not counted in the tracking error
PICTURE = os.path.join(ROOT, "docs", "images", "bench_avoid_clutter.png")


def make_episodes(n, seed, scen_dir, oncoming=0, doorway=0):
    """[(name, family, path, params, obstacles)]: n/2 moving + n/2 clutter (rounded up), then
    `oncoming` people walking at the robot and `doorway` walls with a gap."""
    os.makedirs(scen_dir, exist_ok=True)
    out = []
    n_moving = n // 2
    for i in range(n_moving):
        name, world, text, params = episodes.episode(i, seed)
        out.append((name, "moving", text, params, None))
    for i in range(n - n_moving):
        name, world, text, params, obs = episodes.clutter_episode(i, seed, scen_dir)
        out.append((name, "clutter", text, params, obs))
    for i in range(oncoming):
        name, world, text, params = episodes.oncoming_episode(i, seed)
        out.append((name, "oncoming", text, params, None))
    for i in range(doorway):
        name, world, text, params = episodes.doorway_episode(i, seed)
        out.append((name, "doorway", text, params, None))
    rows = []
    for name, fam, text, params, obs in out:
        path = os.path.join(scen_dir, name + ".yaml")
        with open(path, "w") as f:
            f.write(text)
        rows.append((name, fam, path, params, obs))
    return rows


def read_log(path):
    with open(path) as f:
        r = csv.reader(f)
        head = next(r)
        cols = {h: [] for h in head}
        for row in r:
            for h, v in zip(head, row):
                cols[h].append(float(v))
    return cols


def episode_metrics(run_dir, end_point, t_traj):
    """The MRPB-style numbers of one run (see the module's docstring)."""
    with open(os.path.join(run_dir, "summary.json")) as f:
        s = json.load(f)
    with open(os.path.join(run_dir, "timing.json")) as f:
        tm = json.load(f)
    c = read_log(os.path.join(run_dir, "log.csv"))
    t, x, y, u = c["t"], c["x"], c["y"], c["u"]
    n = len(t)
    dt = t[1] - t[0] if n > 1 else 0.1
    arrive = None
    for k in range(n):
        if math.hypot(x[k] - end_point[0], y[k] - end_point[1]) <= episodes.ARRIVED and \
                t[k] >= 0.5 * t_traj:
            arrive = k
            break
    last = arrive if arrive is not None else n - 1
    path = sum(math.hypot(x[k] - x[k - 1], y[k] - y[k - 1]) for k in range(1, last + 1))
    acc = (sum(abs(u[k] - u[k - 1]) for k in range(1, last + 1)) / (last * dt)) if last else 0.0
    danger = sum(1 for k in range(last + 1) if c["clearance"][k] < SAFETY_DISTANCE)
    err2, cnt, span = 0.0, 0, 0
    for k in range(n):
        if START_SKIP <= t[k] <= t_traj + 1e-9:
            span += 1
            if c["excluded"][k] == 0.0:
                err2 += c["error"][k] ** 2
                cnt += 1
    at_fault = s["collisions_robot_at_fault"]
    arrived = arrive is not None
    return dict(success=int(at_fault == 0 and arrived), arrived=int(arrived),
                no_contact=int(s["collisions"] == 0),
                timeout=int(not arrived), at_fault=at_fault,
                hit_not_at_fault=s["collisions"] - at_fault,
                min_clearance_m=s["min_clearance_m"] if s["min_clearance_m"] is not None else
                float("inf"),
                danger_share=danger / float(last + 1),
                rms_outside_mm=1000.0 * math.sqrt(err2 / cnt) if cnt else float("nan"),
                outside_share=cnt / float(span) if span else 0.0,
                travel_time_s=t[arrive] if arrived else float("nan"),
                nominal_time_s=t_traj,
                path_length_m=path, mean_abs_accel=acc,
                call_us=1e6 * tm["mean_s"], call_p95_us=1e6 * tm["p95_s"],
                avoiding_s=s["avoiding_time_s"])


def trajectory_end(params, obs_family, scen_path):
    """(end point, the trajectory's duration) from the scenario (line or the S-curve's CSV)."""
    if "end" in params:  # clutter: the generator says
        return tuple(params["end"]), params["duration"]
    return (10.0, 0.0), 10.0 / params["u_ref"]  # part 2's 10 m line


FAMILIES = ("moving", "clutter", "oncoming", "doorway")


def table(rows, methods, seed, n, oncoming=0, doorway=0):
    extra = ""
    if oncoming or doorway:
        extra = " + %d people walking at the robot in a corridor + %d doorways" % (oncoming, doorway)
    lines = ["%d episodes per method (seed %d: %d moving obstacles from part 2 + %d open field "
             "with static clutter%s; `python3 scripts/bench_avoidance.py`), lab profile, the same "
             "episodes for every method. Median over episodes unless said; no contact: episodes "
             "without any collision (also the ones the robot is not at fault for); danger zone: "
             "footprint clearance < %.1f m; error outside avoidance from t = %.0f s to the "
             "trajectory's end, on the samples the method does not exclude (its share of that "
             "time beside it); travel time, its delay (also in %% of the reference's duration), "
             "path length and mean |du/dt| until within %.2f m of the end (arrived episodes); time "
             "per call: mean wall time of one tracker cycle (obstacles + avoidance + controller), "
             "not deterministic."
             % (n + oncoming + doorway, seed, n // 2, n - n // 2, extra, SAFETY_DISTANCE,
                START_SKIP, episodes.ARRIVED), "",
             "| method | episodes | success | at-fault collisions (episodes) | hit while stopped / "
             "retreating | no contact | timeouts | min clearance: min / median [m] | danger share "
             "| error outside avoidance [mm] (share) | travel time [s] (delay, %) | path length "
             "[m] | mean \\|du/dt\\| [m/s²] | time per call [µs] (p95 of runs) |",
             "|---|---|---|---|---|---|---|---|---|---|---|---|---|---|"]
    fams = ["all"] + [f for f in FAMILIES if any(r["family"] == f for r in rows)]
    if any(r["family"] == "oncoming" and not r["room"] for r in rows):
        fams.insert(fams.index("oncoming") + 1, "oncoming, room")
    for fam in fams:
        for m in methods:
            if fam == "oncoming, room":
                sel = [r for r in rows if r["method"] == m and r["family"] == "oncoming" and
                       r["room"]]
            else:
                sel = [r for r in rows if r["method"] == m and (fam == "all" or r["family"] == fam)]
            if not sel:
                continue
            k = len(sel)
            arr = [r for r in sel if r["arrived"]]
            clear = sorted(r["min_clearance_m"] for r in sel)
            calls = sorted(r["call_us"] for r in sel)
            lines.append(
                "| %s%s | %d | %d (%.0f %%) | %d (%d) | %d | %d (%.0f %%) | %d | %.3f / %.3f | "
                "%.1f %% | %.1f (%.0f %%) | %.1f (%+.1f, %+.0f %%) | %.2f | %.3f | %.0f (%.0f) |"
                % ("" if fam == "all" else fam + ": ", LABELS[m], k,
                   sum(r["success"] for r in sel), 100.0 * sum(r["success"] for r in sel) / k,
                   sum(r["at_fault"] for r in sel), sum(1 for r in sel if r["at_fault"]),
                   sum(r["hit_not_at_fault"] for r in sel),
                   sum(r["no_contact"] for r in sel), 100.0 * sum(r["no_contact"] for r in sel) / k,
                   sum(r["timeout"] for r in sel),
                   clear[0], median(clear), 100.0 * median([r["danger_share"] for r in sel]),
                   median([r["rms_outside_mm"] for r in sel]),
                   100.0 * median([r["outside_share"] for r in sel]),
                   median([r["travel_time_s"] for r in arr]),
                   median([r["travel_time_s"] - r["nominal_time_s"] for r in arr]),
                   100.0 * median([(r["travel_time_s"] - r["nominal_time_s"]) / r["nominal_time_s"]
                                   for r in arr]),
                   median([r["path_length_m"] for r in arr]),
                   median([r["mean_abs_accel"] for r in arr]), median(calls),
                   percentile(calls, 0.95)))
    return "\n".join(lines) + "\n"


def picture(rows, eps, out_dir, path):
    """Example trajectories of every method in one clutter episode (the first where all differ)."""
    try:
        import matplotlib
        matplotlib.use("Agg")
        import matplotlib.pyplot as plt
        from matplotlib.patches import Circle, Polygon
    except ImportError:
        print("bench_avoidance: no matplotlib, no picture", file=sys.stderr)
        return False
    clutter = [e for e in eps if e[1] == "clutter"]
    if not clutter:
        return False
    # The first clutter episode where every method arrived or at least one did not (a contrast).
    pick = clutter[0]
    for e in clutter:
        res = [r for r in rows if r["name"] == e[0]]
        if len({r["success"] for r in res}) > 1:
            pick = e
            break
    name, _, scen, params, obs = pick
    fig, ax = plt.subplots(figsize=(10, 4.2))
    for o in obs:
        if o["kind"] == "circle":
            ax.add_patch(Circle(o["c"], o["r"], color="0.55"))
        else:
            cs, sn = math.cos(o["yaw"]), math.sin(o["yaw"])
            hx, hy = 0.5 * o["size"][0], 0.5 * o["size"][1]
            pts = [(o["c"][0] + cs * a - sn * b, o["c"][1] + sn * a + cs * b)
                   for a, b in ((hx, hy), (-hx, hy), (-hx, -hy), (hx, -hy))]
            ax.add_patch(Polygon(pts, color="0.55"))
    first = True
    colours = {"force_field": "tab:blue", "potential_field": "tab:orange", "dwa": "tab:green"}
    for m in METHODS:
        d = os.path.join(out_dir, "runs", m, name)
        if not os.path.exists(os.path.join(d, "log.csv")):
            continue
        c = read_log(os.path.join(d, "log.csv"))
        if first:
            ax.plot(c["x_ref"], c["y_ref"], "k:", lw=1, label="reference")
            first = False
        r = [q for q in rows if q["name"] == name and q["method"] == m][0]
        ax.plot(c["x"], c["y"], color=colours[m], lw=1.5,
                label="%s: %s, min clearance %.2f m" % (
                    LABELS[m], "success" if r["success"] else
                    ("collision" if r["at_fault"] else "timeout"), r["min_clearance_m"]))
    ax.set_aspect("equal")
    ax.set_xlabel("x [m]")
    ax.set_ylabel("y [m]")
    ax.set_title("%s (u_ref %.1f m/s, %s path, %d obstacles)" % (
        name, params["u_ref"], params["path"], params["obstacles"]))
    ax.legend(loc="upper left", fontsize=8, bbox_to_anchor=(1.01, 1.0))
    fig.tight_layout()
    os.makedirs(os.path.dirname(path), exist_ok=True)
    fig.savefig(path, dpi=110)
    plt.close(fig)
    return True


def run_suite(n, seed, methods, sets, runner, jobs, out, quiet=False, oncoming=0, doorway=0):
    """Runs every episode for every method; returns (rows, episodes, failures)."""
    eps = make_episodes(n, seed, os.path.join(out, "scenarios"), oncoming, doorway)
    calls = {}
    for m in methods:
        for name, fam, path, params, obs in eps:
            d = os.path.join(out, "runs", m, name)
            args = ["--set", "avoidance.method=%s" % m]
            for kv in sets:
                args += ["--set", kv]
            calls[(m, name)] = (lambda p=path, d=d, a=args: run_runner(runner, p, d, a))
    _, failures = run_parallel(calls, jobs=jobs, every=50 if not quiet else 10 ** 9,
                               what="avoidance runs")
    rows = []
    for m in methods:
        for name, fam, path, params, obs in eps:
            if (m, name) in [f[0] for f in failures]:
                continue
            end, t_traj = trajectory_end(params, fam, path)
            met = episode_metrics(os.path.join(out, "runs", m, name), end, t_traj)
            rows.append(dict(method=m, name=name, family=fam, u_ref=params["u_ref"],
                             room=params.get("room", 1), **met))
    return rows, eps, failures


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--episodes", type=int, default=200)
    ap.add_argument("--seed", type=int, default=1)
    ap.add_argument("--methods", default=",".join(METHODS))
    ap.add_argument("--set", action="append", default=[], help="runner --set for every run")
    ap.add_argument("--runner", default=DEFAULT_RUNNER)
    ap.add_argument("--jobs", type=int, default=os.cpu_count() or 2)
    ap.add_argument("--out", default=os.path.join(ROOT, "results", "bench_avoidance"))
    ap.add_argument("--oncoming", type=int, default=50,
                    help="episodes of people walking at the robot in a corridor")
    ap.add_argument("--doorway", type=int, default=50, help="episodes of a wall with a doorway")
    ap.add_argument("--smoke", action="store_true")
    ap.add_argument("--no-docs", action="store_true")
    ap.add_argument("--from-csv", help="no runs: the table from this episodes.csv (the picture "
                    "is kept: it needs the runs' logs)")
    args = ap.parse_args(argv)
    if args.from_csv:
        return from_csv(args)
    methods = [m for m in args.methods.split(",") if m]
    if any(m not in METHODS for m in methods) or not methods:
        print("bench_avoidance.py: --methods takes %s" % ",".join(METHODS), file=sys.stderr)
        return 2
    tmp = None
    if args.smoke:
        args.episodes, args.no_docs, args.oncoming, args.doorway = 4, True, 1, 1
        tmp = args.out = tempfile.mkdtemp(prefix="bench_avoidance_smoke_")
    if args.episodes < 2:
        print("bench_avoidance.py: --episodes must be >= 2", file=sys.stderr)
        return 2
    if not args.no_docs:
        check_block("bench_avoidance")
    try:
        rows, eps, failures = run_suite(args.episodes, args.seed, methods, args.set, args.runner,
                                        args.jobs, args.out, oncoming=args.oncoming,
                                        doorway=args.doorway)
        if failures or not rows:
            return 1
        with open(os.path.join(args.out, "episodes.csv"), "w", newline="") as f:
            w = csv.DictWriter(f, fieldnames=list(rows[0].keys()))
            w.writeheader()
            w.writerows(rows)
        text = table(rows, methods, args.seed, args.episodes, args.oncoming, args.doorway)
        with open(os.path.join(args.out, "table.md"), "w") as f:
            f.write(text)
        print(text)
        if args.smoke:
            # The harness works: every run gave every metric, and they are sane.
            assert len(rows) == len(methods) * (args.episodes + args.oncoming + args.doorway), \
                len(rows)
            for r in rows:
                assert 0.0 <= r["danger_share"] <= 1.0 and r["path_length_m"] >= 0.0, r
                assert r["call_us"] > 0.0, r
            ok = picture(rows, eps, args.out, os.path.join(args.out, "picture.png"))
            print("smoke: %d runs, picture %s" % (len(rows), "made" if ok else "skipped"))
        if not args.no_docs:
            picture(rows, eps, args.out, PICTURE)
            publish(text)
        return 0
    finally:
        if tmp:
            shutil.rmtree(tmp, ignore_errors=True)


def publish(text):
    """The block `bench_avoidance`: the table and the example picture."""
    replace_block("bench_avoidance", text + "\n![example: the three methods in one clutter "
                  "episode](images/%s)\n" % os.path.basename(PICTURE))


def _value(text):
    """A number of episodes.csv (int when it is one; an empty cell is nan)."""
    if text == "":
        return float("nan")
    try:
        return int(text)
    except ValueError:
        return float(text)


def from_csv(args):
    """The table (and unless --no-docs the block) from an episodes.csv of an earlier run: the
    families' sizes are read from it, the seed is --seed."""
    with open(args.from_csv) as f:
        rows = [{k: (v if k in ("method", "name", "family") else _value(v)) for k, v in r.items()}
                for r in csv.DictReader(f)]
    methods = [m for m in METHODS if any(r["method"] == m for r in rows)]
    if not methods:
        print("bench_avoidance.py: %s has no rows" % args.from_csv, file=sys.stderr)
        return 2
    first = [r for r in rows if r["method"] == methods[0]]
    count = {fam: sum(r["family"] == fam for r in first) for fam in FAMILIES}
    text = table(rows, methods, args.seed, count["moving"] + count["clutter"], count["oncoming"],
                 count["doorway"])
    print(text)
    if not args.no_docs:
        publish(text)
    return 0


if __name__ == "__main__":
    sys.exit(main())
