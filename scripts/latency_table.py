#!/usr/bin/env python3
"""Latency compensation and online θ (issue 12): the paper preset as printed, + the Smith
predictor, + online identification of θ, and both, on the circle and the eight, 20 seeds, under `lab_jitter` (the true latency jitters
between 80 and 120 ms; the controller assumes 100 ms) with the laser and the loaded plant — and,
to show where the predictor matters, with 3 samples (300 +- 20 ms) of latency.

Usage: latency_table.py [--runner PATH] [--seeds N] [--out DIR] [--no-readme]
Writes DIR/latency.csv, DIR/latency.md and the README block between `<!-- latency:begin -->` and
`<!-- latency:end -->`. (The run whose load changes at t = 30 s is not in it yet.)
"""
import argparse
import csv
import json
import math
import os
import sys

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
sys.path.insert(0, os.path.join(ROOT, "scripts"))
from pt_common import (DEFAULT_RUNNER, replace_readme_block, run_parallel,  # noqa: E402
                       run_runner, scenario_path)

CASES = [  # (label, extra runner args, latency the controller compensates [s])
    ("lab_jitter (100 +- 20 ms)", (), 0.1),
    ("3 samples (300 +- 20 ms)", ("--set", "profile.latency_samples=3"), 0.3),
]


MODES = [("paper", False, False), ("+ latency", True, False), ("+ online theta", False, True),
         ("both", True, True)]


def run(runner, scenario, plant, extra, comp, adaptive, seed, out):
    # The profile through --set (a --profile would replace the whole section, extra keys too).
    run_runner(runner, scenario_path(scenario),
               out, ["--set", "profile.name=lab_jitter", "--plant", plant, "--preset", "paper",
                     "--seed", str(seed), "--set", "controller.latency=%g" % comp, "--set",
                     "controller.adaptive=%s" % str(adaptive).lower(), "--set",
                     "robot.laser.enabled=false"] + list(extra))
    with open(os.path.join(out, "summary.json")) as f:
        return json.load(f)


def pct(v, q):
    v = sorted(v)
    return v[min(len(v) - 1, max(0, int(math.ceil(q * len(v))) - 1))]


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--runner", default=DEFAULT_RUNNER)
    ap.add_argument("--seeds", type=int, default=20)
    ap.add_argument("--out", default=os.path.join(ROOT, "results", "latency"))
    ap.add_argument("--no-readme", action="store_true")
    args = ap.parse_args(argv)
    os.makedirs(args.out, exist_ok=True)
    jobs = []
    for label, extra, lat in CASES:
        for scenario in ("circle", "eight"):
            for plant in ("laser", "loaded"):
                for mode, use_lat, adaptive in MODES:
                    for seed in range(1, args.seeds + 1):
                        jobs.append((label, extra, scenario, plant, mode, lat if use_lat else 0.0,
                                     adaptive, seed))
    calls = {}
    for j in jobs:
        label, extra, scenario, plant, mode, comp, adaptive, seed = j
        out = os.path.join(args.out, "%s-%s-%s-%g-%d-%d" % (
            "3s" if extra else "jit", scenario, plant, comp, int(adaptive), seed))
        calls[j] = (lambda scenario=scenario, plant=plant, extra=extra, comp=comp,
                    adaptive=adaptive, seed=seed, out=out:
                    run(args.runner, scenario, plant, extra, comp, adaptive, seed, out))
    results, failures = run_parallel(calls, every=80)
    if failures:
        return 1
    rows = [["latency", "scenario", "plant"] + ["%s: median / p95 [mm]" % m for m, _, _ in MODES]]
    for label, extra, lat in CASES:
        for scenario in ("circle", "eight"):
            for plant in ("laser", "loaded"):
                row = [label, scenario, plant]
                for mode, use_lat, adaptive in MODES:
                    s = [results[(label, extra, scenario, plant, mode, lat if use_lat else 0.0,
                                  adaptive, k)] for k in range(1, args.seeds + 1)]
                    errs = [1000.0 * x["max_error_m"] for x in s if x["reached"]]
                    cell = "%.1f / %.1f" % (pct(errs, 0.5), pct(errs, 0.95)) if errs else "—"
                    if len(errs) < len(s):
                        cell += " (%d/%d reached)" % (len(errs), len(s))
                    row.append(cell)
                rows.append(row)
    with open(os.path.join(args.out, "latency.csv"), "w", newline="") as f:
        csv.writer(f).writerows(rows)
    md = ["Paper preset, max error after reaching the path, %d seeds (`python3 "
          "scripts/latency_table.py`). Aim of issue 12 (lab + loaded, with online theta too): "
          "p95 <= 10 mm circle, <= 15 mm eight." % args.seeds, "",
          "| " + " | ".join(rows[0]) + " |", "|" + "---|" * len(rows[0])]
    md += ["| " + " | ".join(r) + " |" for r in rows[1:]]
    table = "\n".join(md) + "\n"
    with open(os.path.join(args.out, "latency.md"), "w") as f:
        f.write(table)
    print(table)
    if not args.no_readme:
        replace_readme_block("latency", table)
    return 0


if __name__ == "__main__":
    sys.exit(main())
