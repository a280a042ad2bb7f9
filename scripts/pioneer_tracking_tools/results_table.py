#!/usr/bin/env python3
"""Regenerate the results table (docs/results.md) from the headless runner's output.

Usage: results_table.py [--runner PATH] [--seeds N] [--jobs N] [--out DIR] [--no-readme]
                        [--from-csv RUNS_CSV]

Runs pioneer_tracking_run for every combination of scenario (circle, eight), controller preset
(paper, default), profile (ideal, lab) and plant (nominal, laser, loaded), each with seeds
1..N (default 20), reads every summary.json, and writes
  DIR/runs.csv       one row per run (the raw numbers)
  DIR/results.md     the table: median and p95 of the max and RMS error after reaching the path
and replaces the block between `<!-- results:begin -->` and `<!-- results:end -->` of
docs/results.md (not with --no-readme).
--from-csv: no runs, the table from an earlier run's runs.csv.
p95 is the nearest-rank 95th percentile (with 20 seeds: the 19th smallest value). A run that
never reached the path is counted in the "reached" column and left out of the statistics.
"""
import argparse
import concurrent.futures as cf
import csv
import json
import os
import sys
import tempfile

from .blocks import block_file, check_block, publish_table
from .runner import ROOT, DEFAULT_RUNNER, run_runner, scenario_path
from .stats import median, percentile

SCENARIOS = ["circle", "eight"]
PRESETS = ["paper", "default"]
PROFILES = ["ideal", "lab"]
PLANTS = ["nominal", "laser", "loaded"]
PAPER_MM = {"circle": 20, "eight": 60}  # the paper's experimental maxima (Section 3.3)


def run_one(runner, scenario, preset, profile, plant, seed, tmp):
    out = os.path.join(tmp, "%s-%s-%s-%s-%d" % (scenario, preset, profile, plant, seed))
    run_runner(runner, scenario_path(scenario), out, ["--preset", preset, "--profile", profile,
                                                      "--plant", plant, "--seed", str(seed)])
    with open(os.path.join(out, "summary.json")) as f:
        s = json.load(f)
    return dict(scenario=scenario, preset=preset, profile=profile, plant=plant, seed=seed,
                reached=s["reached"], max_error_m=s["max_error_m"], rms_error_m=s["rms_error_m"],
                reach_time_s=s["reach_time_s"], path_length_m=s["path_length_m"])


def read_csv(path):
    """The rows of a runs.csv written by an earlier run (the numbers as the runs gave them)."""
    with open(path) as f:
        rows = list(csv.DictReader(f))
    for r in rows:
        r["seed"] = int(r["seed"])
        r["reached"] = r["reached"] == "True"
        for k in ("max_error_m", "rms_error_m", "reach_time_s", "path_length_m"):
            r[k] = float(r[k]) if r[k] not in ("", "None") else None
    return rows


def run_all(args):
    """Every combination, in parallel; the rows in the table's order, also in DIR/runs.csv."""
    combos = [(sc, pr, pf, pl, seed) for sc in SCENARIOS for pr in PRESETS for pf in PROFILES
              for pl in PLANTS for seed in range(1, args.seeds + 1)]
    rows = []
    with tempfile.TemporaryDirectory() as tmp, cf.ThreadPoolExecutor(args.jobs) as pool:
        futures = [pool.submit(run_one, args.runner, *c, tmp) for c in combos]
        for i, fut in enumerate(cf.as_completed(futures), 1):
            rows.append(fut.result())
            if i % 40 == 0 or i == len(futures):
                sys.stderr.write("\r%d/%d runs" % (i, len(futures)))
    sys.stderr.write("\n")
    rows.sort(key=lambda r: (SCENARIOS.index(r["scenario"]), PRESETS.index(r["preset"]),
                             PROFILES.index(r["profile"]), PLANTS.index(r["plant"]), r["seed"]))
    with open(os.path.join(args.out, "runs.csv"), "w", newline="") as f:
        w = csv.DictWriter(f, fieldnames=list(rows[0].keys()))
        w.writeheader()
        w.writerows(rows)
    return rows


def table(rows, seeds):
    """The markdown table: median and p95 over the reached runs of every combination."""
    lines = ["Max and RMS error after reaching the path [mm], median and p95 over %d seeds "
             "(`bash scripts/results_table.sh`; raw runs in `results/table/runs.csv`). Controller "
             "θ nominal; `plant` is the simulated robot's θ." % seeds, "",
             "| scenario | preset | profile | plant | max median | max p95 | RMS median | "
             "RMS p95 | reached | paper (max, experiment) |",
             "|---|---|---|---|---|---|---|---|---|---|"]
    for sc in SCENARIOS:
        for pr in PRESETS:
            for pf in PROFILES:
                for pl in PLANTS:
                    g = [r for r in rows if (r["scenario"], r["preset"], r["profile"],
                                             r["plant"]) == (sc, pr, pf, pl)]
                    ok = [r for r in g if r["reached"]]
                    if ok:
                        mx = [1000 * r["max_error_m"] for r in ok]
                        rm = [1000 * r["rms_error_m"] for r in ok]
                        stats = "%.1f | %.1f | %.1f | %.1f" % (
                            median(mx), percentile(mx, 0.95), median(rm), percentile(rm, 0.95))
                    else:
                        stats = "— | — | — | —"
                    lines.append("| %s | %s | %s | %s | %s | %d/%d | %d |" % (
                        sc, pr, pf, pl, stats, len(ok), len(g), PAPER_MM[sc]))
    return "\n".join(lines) + "\n"


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--runner", default=DEFAULT_RUNNER)
    ap.add_argument("--seeds", type=int, default=20)
    ap.add_argument("--jobs", type=int, default=os.cpu_count() or 2)
    ap.add_argument("--out", default=os.path.join(ROOT, "results", "table"))
    ap.add_argument("--no-readme", action="store_true",
                    help="do not rewrite the block of the docs page (blocks.BLOCK_FILES)")
    ap.add_argument("--from-csv", help="no runs: the table from this runs.csv")
    args = ap.parse_args()
    if not args.from_csv and not os.access(args.runner, os.X_OK):
        print("results_table: no runner at %s (build first: bash scripts/build.sh)" % args.runner)
        return 2
    if not args.no_readme:
        check_block("results")
    os.makedirs(args.out, exist_ok=True)
    if args.from_csv:
        rows = read_csv(args.from_csv)
        seeds = len({r["seed"] for r in rows})
    else:
        rows, seeds = run_all(args), args.seeds
    publish_table(table(rows, seeds), os.path.join(args.out, "results.md"), "results",
                  not args.no_readme)
    if not args.no_readme:
        print("%s updated; raw runs: %s" % (os.path.relpath(block_file("results"), ROOT),
                                            args.from_csv or os.path.join(args.out, "runs.csv")))
    return 0


if __name__ == "__main__":
    sys.exit(main())
