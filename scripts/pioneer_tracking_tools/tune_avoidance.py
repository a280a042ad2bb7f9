#!/usr/bin/env python3
"""Tunes an avoidance method on the tuning seed (not the reported one) by a grid search.

Usage: tune_avoidance.py --method potential_field|dwa --grid KEY=V1,V2,... [--grid ...]
                         [--episodes N] [--seed S] [--set KEY=VALUE]... [--jobs N] [--out DIR]

Every combination of the grids (keys of the method's section, e.g. potential_field.eta) runs the
episodes of scripts/bench_avoidance.py for seed S (default 2; the benchmark reports seed 1) and is
scored by successes, then fewer at-fault collisions, then the shorter median travel-time delay.
Prints one line per combination, best last; writes DIR/METHOD.csv.
"""
import argparse
import csv
import itertools
import os
import shutil
import sys
import tempfile

from . import bench_avoidance as ba
from .runner import ROOT, DEFAULT_RUNNER
from .stats import median


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--method", required=True, choices=ba.METHODS)
    ap.add_argument("--grid", action="append", default=[])
    ap.add_argument("--set", action="append", default=[])
    ap.add_argument("--episodes", type=int, default=40)
    ap.add_argument("--oncoming", type=int, default=0, help="people walking at the robot")
    ap.add_argument("--doorway", type=int, default=0, help="walls with a doorway")
    ap.add_argument("--seed", type=int, default=2)
    ap.add_argument("--runner", default=DEFAULT_RUNNER)
    ap.add_argument("--jobs", type=int, default=os.cpu_count() or 2)
    ap.add_argument("--out", default=os.path.join(ROOT, "results", "tune_avoidance"))
    args = ap.parse_args(argv)
    if args.seed == 1:
        print("tune_avoidance.py: seed 1 is the reported one; tune on another", file=sys.stderr)
        return 2
    keys, values = [], []
    for g in args.grid:
        k, v = g.split("=", 1)
        keys.append(k)
        values.append(v.split(","))
    os.makedirs(args.out, exist_ok=True)
    results = []
    for combo in itertools.product(*values) if keys else [()]:
        sets = args.set + ["%s=%s" % kv for kv in zip(keys, combo)]
        tmp = tempfile.mkdtemp(prefix="tune_avoidance_")
        try:
            rows, _, failures = ba.run_suite(args.episodes, args.seed, [args.method], sets,
                                             args.runner, args.jobs, tmp, quiet=True,
                                             oncoming=args.oncoming, doorway=args.doorway)
        finally:
            shutil.rmtree(tmp, ignore_errors=True)
        if failures:
            return 1
        arr = [r for r in rows if r["arrived"]]
        res = dict(zip(keys, combo), success=sum(r["success"] for r in rows),
                   no_contact=sum(r["no_contact"] for r in rows),
                   at_fault=sum(r["at_fault"] for r in rows),
                   timeouts=sum(r["timeout"] for r in rows),
                   delay_s=round(median([r["travel_time_s"] - r["nominal_time_s"]
                                         for r in arr]), 2),
                   min_clear=round(min(r["min_clearance_m"] for r in rows), 3),
                   rms_mm=round(median([r["rms_outside_mm"] for r in rows]), 1))
        results.append(res)
        print(res, flush=True)
    results.sort(key=lambda r: (r["success"], -r["at_fault"], -r["delay_s"]))
    with open(os.path.join(args.out, args.method + ".csv"), "w", newline="") as f:
        w = csv.DictWriter(f, fieldnames=list(results[0].keys()))
        w.writeheader()
        w.writerows(results)
    print("best:", results[-1])
    return 0


if __name__ == "__main__":
    sys.exit(main())
