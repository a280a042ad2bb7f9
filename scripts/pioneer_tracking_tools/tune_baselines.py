#!/usr/bin/env python3
"""Tune the tracking laws' gains (coordinate search on a grid) on the TUNING seeds.

Usage: tune_baselines.py [--runner PATH] [--seeds 1000-1009] [--passes 2] [--jobs N] [--out DIR]
                         [--method kanayama|pure_pursuit|linear_algebra|nmpc ...]

Criterion (lower is better): the mean over the trajectories circle, eight and random (those of
scripts/bench_tracking.py, same generator) of the p95 over the tuning seeds of the max error
after reaching the path [mm], under the `lab` profile (laser plant, noise, one sample of
latency) for the baselines; for the default linear-algebra law (`--method linear_algebra`: k_x,
k_y, k_psi) under lab, lab+loaded and lab_jitter+loaded (PROFILES below); for NMPC
(`--method nmpc`: horizon, rate and terminal weights) on its row with the latency told to its
predictor (`lab` has 100 ms of it, which the default law estimates), under `lab` as the
baselines. A run that never
reaches the path counts as 1000 mm. The suite reports seeds 1-20, which
the tuning never sees.

Coordinate search: starting from the ControllerParams defaults, each gain in turn takes every
value of its grid with the others fixed and keeps the best; `--passes` rounds. Prints the
result per method and writes DIR/tuning.csv (every evaluation). The tuned values are then the
defaults in include/pioneer_tracking/core/controller.hpp (by hand, with a comment naming this
script and the criterion).
"""
import argparse
import csv
import os
import sys
import tempfile

from . import bench_tracking as bt
from .runner import ROOT, DEFAULT_RUNNER, run_parallel
from .stats import mean, percentile

GRIDS = {
    "kanayama": [("kanayama_k_x", [0.5, 1.0, 2.0, 3.0, 5.0, 8.0]),
                 ("kanayama_k_y", [4.0, 8.0, 16.0, 32.0, 64.0, 100.0]),
                 ("kanayama_k_theta", [1.0, 2.0, 4.0, 8.0, 12.0, 16.0])],
    "pure_pursuit": [("pursuit_lookahead", [0.3, 0.5, 0.8, 1.0, 1.5, 2.0, 3.0]),
                     ("pursuit_k_v", [0.0, 0.5, 1.0, 2.0, 3.0, 5.0])],
    # The project's default law (mid_heading, predict_step, exact_inverse, estimate_latency).
    "linear_algebra": [("k_x", [0.8, 0.85, 0.88, 0.9, 0.92, 0.95]),
                       ("k_y", [0.8, 0.85, 0.88, 0.9, 0.92, 0.95]),
                       ("k_psi", [0.0, 0.1, 0.3, 0.5]),
                       ("offset_gain", [0.01, 0.02, 0.03, 0.05, 0.1])],
    # Nonlinear MPC (nmpc.hpp): the horizon [samples] and the weights of its objective.
    # (NMPC is slow, several ms per sample: a coarse grid, one pass is what fits; the terminal
    # weight stays 1.)
    "nmpc": [("nmpc_horizon", [10, 15]),
             ("nmpc_rate_weight", [1e-4, 1e-3, 1e-2])],
}
# kanayama and kanayama_dynamic share their gains (the same ControllerParams entries): they are
# tuned together, on the mean of the two methods' criteria.
SHARED = {"kanayama": ["kanayama", "kanayama_dynamic"], "pure_pursuit": ["pure_pursuit"],
          "linear_algebra": ["linear_algebra, default"],
          "nmpc": ["nmpc + latency told"]}
# The profiles of the criterion: the baselines were tuned under `lab`; the default law under lab,
# lab with the loaded plant and lab_jitter with it, since its gains must not trade robustness to
# the plant for precision on the nominal one (k_x = 0.85 is best under lab alone and loses the
# loaded eight).
PROFILES = {"kanayama": ["lab"], "pure_pursuit": ["lab"],
            "linear_algebra": ["lab", "lab+loaded", "lab_jitter+loaded"], "nmpc": ["lab"]}
START = {"kanayama_k_x": 2.0, "kanayama_k_y": 16.0, "kanayama_k_theta": 8.0,
         "pursuit_lookahead": 0.8, "pursuit_k_v": 1.0,  # = the defaults before tuning
         "k_x": 0.9, "k_y": 0.9, "k_psi": 0.0, "offset_gain": 0.05,
         "nmpc_horizon": 15, "nmpc_rate_weight": 1e-3}
PENALTY_MM = 1000.0


def evaluate(runner, methods, gains, seeds, tmp, scen_dir, jobs, profiles=("lab",)):
    """The criterion (mean over `methods` and trajectories) and the p95 per method and
    trajectory."""
    extra = []
    for k, v in sorted(gains.items()):
        extra += ["--set", "controller.%s=%g" % (k, v)]
    calls = {}
    for m in methods:
        for tr in bt.TRAJECTORIES:
            for pf in profiles:
                for s in seeds:
                    calls[(m, tr, pf, s)] = (lambda m=m, tr=tr, pf=pf, s=s: bt.run_cell(
                        runner, m, tr, pf, s, tmp, scen_dir, extra))
    res, _ = run_parallel(calls, jobs=jobs, every=10 ** 9, what="runs")
    per = []
    for m in methods:
        for tr in bt.TRAJECTORIES:
            for pf in profiles:
                v = [1e3 * res[(m, tr, pf, s)]["max_error_m"]
                     if (m, tr, pf, s) in res and res[(m, tr, pf, s)]["reached"] else PENALTY_MM
                     for s in seeds]
                per.append(("%s %s %s" % (m, tr, pf), percentile(v, 0.95)))
    return mean(c for _, c in per), per


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--runner", default=DEFAULT_RUNNER)
    ap.add_argument("--seeds", default="1000-1009")
    ap.add_argument("--passes", type=int, default=2)
    ap.add_argument("--jobs", type=int, default=os.cpu_count() or 2)
    ap.add_argument("--out", default=os.path.join(ROOT, "results", "tune_baselines"))
    ap.add_argument("--method", action="append", choices=sorted(GRIDS))
    args = ap.parse_args(argv)
    lo, hi = (int(x) for x in args.seeds.split("-"))
    seeds = list(range(lo, hi + 1))
    os.makedirs(args.out, exist_ok=True)
    scen_dir = os.path.join(args.out, "scenarios")
    for s in seeds:
        bt.write_random_scenario(s, scen_dir)
    log = []
    best_all = {}
    with tempfile.TemporaryDirectory() as tmp:
        for method in args.method or sorted(GRIDS):
            gains = {k: START[k] for k, _ in GRIDS[method]}
            cache = {}

            def cost(g):
                key = tuple(sorted(g.items()))
                if key not in cache:
                    cache[key] = evaluate(args.runner, SHARED[method], g, seeds, tmp, scen_dir,
                                          args.jobs, PROFILES[method])
                    log.append(dict(method=method, **g, cost_mm=cache[key][0],
                                    **{"p95 %s mm" % t: c for t, c in cache[key][1]}))
                return cache[key][0]

            best = cost(gains)
            for _ in range(args.passes):
                for name, grid in GRIDS[method]:
                    for v in grid:
                        g = dict(gains, **{name: v})
                        c = cost(g)
                        if c < best - 1e-9:
                            best, gains = c, g
                print("%s: pass done, best %.1f mm with %s" % (method, best, gains),
                      file=sys.stderr, flush=True)
            best_all[method] = (best, gains, cache[tuple(sorted(gains.items()))][1])
    with open(os.path.join(args.out, "tuning.csv"), "w", newline="") as f:
        keys = []
        for r in log:
            keys += [k for k in r if k not in keys]
        w = csv.DictWriter(f, fieldnames=keys)
        w.writeheader()
        w.writerows(log)
    for m, (c, g, per) in best_all.items():
        print("%s: criterion %.1f mm (p95 max: %s) with %s" % (
            m, c, ", ".join("%s %.1f" % (t, p) for t, p in per),
            ", ".join("%s = %g" % kv for kv in sorted(g.items()))))
    return 0


if __name__ == "__main__":
    sys.exit(main())
