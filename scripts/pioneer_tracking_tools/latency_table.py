#!/usr/bin/env python3
"""Latency compensation and online θ: the paper preset as printed, + the Smith
predictor, + online identification of θ, and both, on the circle and the eight, 20 seeds, under `lab_jitter` (the true latency jitters
between 80 and 120 ms; the controller assumes 100 ms) with the laser and the loaded plant — and,
to show where the predictor matters, with 3 samples (300 +- 20 ms) of latency.

Usage: latency_table.py [--runner PATH] [--seeds N] [--out DIR] [--no-readme]
Three tables: (1) the max error after reaching the path (the headline metric; it is set by the
start-up transient, before an estimate of theta can be trusted); (2) the max error over the counted
samples from t = 30 s on (settled: what online theta changes); (3) the run whose load changes at
t = 30 s (the laser plant, then the loaded one; the controller is not told): max error from the
change on, and from 15 s after it.
Writes DIR/latency.csv, DIR/latency.md and the block between `<!-- latency:begin -->` and
`<!-- latency:end -->` of docs/results.md (not with --no-readme). Cells: median / nearest-rank p95.
"""
import argparse
import csv
import json
import math
import os
import sys

from .blocks import check_block, publish_table
from .runner import ROOT, DEFAULT_RUNNER, run_parallel, run_runner, scenario_path
from .stats import median, percentile

CASES = [  # (label, extra runner args, latency the controller compensates [s])
    ("lab_jitter (100 +- 20 ms)", (), 0.1),
    ("3 samples (300 +- 20 ms)", ("--set", "profile.latency_samples=3"), 0.3),
]


MODES = [("paper", False, False), ("+ latency", True, False), ("+ online theta", False, True),
         ("both", True, True)]


SETTLED = 30.0  # [s] table 2 counts from here; table 3's load changes here
# Longer than the scenario files (3 laps, 2 eights), so that there is a minute after SETTLED.
DURATION = {"circle": 9 * 2.0 * math.pi / 0.6667157742618339, "eight": 1.5 * 67.00791065611912}
PLANTS = ("laser", "loaded", "change")  # change: laser, then loaded from t = SETTLED


def windowed_max(out, t0):
    """The max error [m] over the counted samples (reached, not avoiding) with t >= t0."""
    best = None
    with open(os.path.join(out, "log.csv")) as f:
        for r in csv.DictReader(f):
            if r["counted"] == "1" and float(r["t"]) >= t0 - 1e-9:
                best = max(best or 0.0, float(r["error"]))
    return best


def run(runner, scenario, plant, extra, comp, adaptive, seed, out):
    if plant == "change":
        extra = tuple(extra) + ("--set", "robot.load_change.time=%g" % SETTLED)
        plant = "laser"
    # The profile through --set (a --profile would replace the whole section, extra keys too).
    run_runner(runner, scenario_path(scenario),
               out, ["--set", "trajectory.duration=%.10g" % DURATION[scenario],
                     "--set", "profile.name=lab_jitter", "--plant", plant, "--preset", "paper",
                     "--seed", str(seed), "--set", "controller.latency=%g" % comp, "--set",
                     "controller.adaptive=%s" % str(adaptive).lower(), "--set",
                     "robot.laser.enabled=false"] + list(extra))
    with open(os.path.join(out, "summary.json")) as f:
        r = json.load(f)
    r["max_settled"] = windowed_max(out, SETTLED)
    r["max_after_change"] = windowed_max(out, SETTLED + 15.0)
    return r


def cell(values):
    """median / p95 in mm of the values given (None: not reached), with the count reached."""
    errs = [1000.0 * x for x in values if x is not None]
    c = "%.1f / %.1f" % (median(errs), percentile(errs, 0.95)) if errs else "—"
    if len(errs) < len(values):
        c += " (%d/%d reached)" % (len(errs), len(values))
    return c


def table(rows):
    return ["| " + " | ".join(rows[0]) + " |", "|" + "---|" * len(rows[0])] + [
        "| " + " | ".join(r) + " |" for r in rows[1:]]


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--runner", default=DEFAULT_RUNNER)
    ap.add_argument("--seeds", type=int, default=20)
    ap.add_argument("--out", default=os.path.join(ROOT, "results", "latency"))
    ap.add_argument("--no-readme", action="store_true",
                    help="do not rewrite the block of the docs page (blocks.BLOCK_FILES)")
    args = ap.parse_args(argv)
    if not args.no_readme:
        check_block("latency")
    os.makedirs(args.out, exist_ok=True)
    seeds = range(1, args.seeds + 1)
    cells = [(label, extra, lat, scenario, plant) for label, extra, lat in CASES
             for scenario in ("circle", "eight") for plant in PLANTS
             if plant != "change" or not extra]  # the load change under lab_jitter only
    calls = {}
    for label, extra, lat, scenario, plant in cells:
        for mode, use_lat, adaptive in MODES:
            comp = lat if use_lat else 0.0
            for seed in seeds:
                out = os.path.join(args.out, "%s-%s-%s-%g-%d-%d" % (
                    "3s" if extra else "jit", scenario, plant, comp, int(adaptive), seed))
                calls[(label, scenario, plant, mode, seed)] = (
                    lambda scenario=scenario, plant=plant, extra=extra, comp=comp,
                    adaptive=adaptive, seed=seed, out=out:
                    run(args.runner, scenario, plant, extra, comp, adaptive, seed, out))
    results, failures = run_parallel(calls, every=80)
    if failures:
        return 1

    def col(label, scenario, plant, mode, key):
        out = []
        for k in seeds:
            r = results[(label, scenario, plant, mode, k)]
            out.append(r[key] if r["reached"] and r.get(key) is not None else None)
        return out

    head = ["latency", "scenario", "plant"] + ["%s: median / p95 [mm]" % m for m, _, _ in MODES]
    t1, t2, t3 = [head], [head], [head[:2] + ["from"] + head[3:]]
    csv_rows = [["table", "latency", "scenario", "plant", "mode", "seed", "max_error_m",
                 "max_settled_m", "max_after_change_m"]]
    for label, extra, lat, scenario, plant in cells:
        for mode, _, _ in MODES:
            for k in seeds:
                r = results[(label, scenario, plant, mode, k)]
                csv_rows.append(["", label, scenario, plant, mode, k, r["max_error_m"],
                                 r["max_settled"], r["max_after_change"]])
        if plant == "change":
            t3.append([label, scenario, "the change (t = %g s)" % SETTLED] +
                      [cell(col(label, scenario, plant, m, "max_settled")) for m, _, _ in MODES])
            t3.append([label, scenario, "15 s after it"] +
                      [cell(col(label, scenario, plant, m, "max_after_change")) for m, _, _ in MODES])
            continue
        t1.append([label, scenario, plant] +
                  [cell(col(label, scenario, plant, m, "max_error_m")) for m, _, _ in MODES])
        t2.append([label, scenario, plant] +
                  [cell(col(label, scenario, plant, m, "max_settled")) for m, _, _ in MODES])
    with open(os.path.join(args.out, "latency.csv"), "w", newline="") as f:
        csv.writer(f).writerows(csv_rows)
    md = ["Paper preset, %d seeds (`python3 scripts/latency_table.py`, %d runs), circle 9 laps "
          "(%.0f s), eight 3 eights (%.0f s). The aim set for it (lab + loaded): p95 <= 10 mm circle, "
          "<= 15 mm eight." % (args.seeds, len(calls), DURATION["circle"], DURATION["eight"]), "",
          "**1. Max error after reaching the path** (the headline metric):", ""] + table(t1) + [
          "", "**2. Max error from t = %g s on** (settled; online theta is trusted by then in most "
          "runs):" % SETTLED, ""] + table(t2) + [
          "", "**3. Load change at t = %g s** (laser plant, then loaded; the controller is not "
          "told), max error:" % SETTLED, ""] + table(t3)
    text = "\n".join(md) + "\n"
    publish_table(text, os.path.join(args.out, "latency.md"), "latency", not args.no_readme)
    return 0


if __name__ == "__main__":
    sys.exit(main())
