#!/usr/bin/env python3
"""Sweeps: scenarios x a parameter grid x seeds, run in parallel with the headless runner.

Usage: sweep.py --scenario FILE [--scenario FILE ...] [--grid KEY=V1,V2,...]... [--seeds N]
                [--profile ideal|lab] [--jobs N] [--out DIR] [--runner PATH]

Every combination runs `pioneer_tracking_run FILE --set KEY=V ... --seed S`; progress and an ETA
go to stderr; a failing run is reported with its one-line error and the others go on. At the
end DIR/sweep.csv (one row per run) and DIR/sweep.md (per combination: runs, failures, reached,
median and p95 of the max and RMS error after reaching, in mm) are written and the table is
printed. Exit status 1 when any run failed, 0 otherwise.
"""
import argparse
import concurrent.futures as cf
import csv
import itertools
import json
import os
import sys
import tempfile
import time

from .runner import ROOT, DEFAULT_RUNNER, RunnerError, run_runner
from .stats import median, percentile


def run_one(runner, scenario, sets, seed, profile, tmp):
    name = "%s-%s-s%d" % (os.path.splitext(os.path.basename(scenario))[0],
                          "-".join(s.replace("=", "_") for s in sets) or "base", seed)
    out = os.path.join(tmp, name)
    args = ["--seed", str(seed)] + (["--profile", profile] if profile else [])
    for s in sets:
        args += ["--set", s]
    row = {"scenario": scenario, "grid": " ".join(sets), "seed": seed}
    try:
        run_runner(runner, scenario, out, args)
    except RunnerError as e:
        row["error"] = e.line
        return row
    with open(os.path.join(out, "summary.json")) as f:
        s = json.load(f)
    row.update(reached=s["reached"], max_error_m=s["max_error_m"], rms_error_m=s["rms_error_m"],
               collisions=s.get("collisions", 0))
    return row


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--scenario", action="append", required=True)
    ap.add_argument("--grid", action="append", default=[])
    ap.add_argument("--seeds", type=int, default=5)
    ap.add_argument("--profile", default="")
    ap.add_argument("--jobs", type=int, default=os.cpu_count() or 2)
    ap.add_argument("--out", default=os.path.join(ROOT, "results", "sweep"))
    ap.add_argument("--runner", default=DEFAULT_RUNNER)
    args = ap.parse_args()
    if not os.access(args.runner, os.X_OK):
        print("sweep: no runner at %s (build first: bash scripts/build.sh)" % args.runner)
        return 2
    axes = []
    for g in args.grid:
        key, _, values = g.partition("=")
        if not key or not values:
            print("sweep: --grid needs KEY=V1,V2,... (got %r)" % g)
            return 2
        axes.append(["%s=%s" % (key, v) for v in values.split(",")])
    combos = [(sc, list(sets), seed) for sc in args.scenario
              for sets in (itertools.product(*axes) if axes else [()])
              for seed in range(1, args.seeds + 1)]
    rows, failed = [], 0
    start = time.monotonic()
    with tempfile.TemporaryDirectory() as tmp, cf.ThreadPoolExecutor(args.jobs) as pool:
        futs = [pool.submit(run_one, args.runner, sc, sets, seed, args.profile, tmp)
                for sc, sets, seed in combos]
        for i, fut in enumerate(cf.as_completed(futs), 1):
            row = fut.result()
            rows.append(row)
            if "error" in row:
                failed += 1
                sys.stderr.write("\nsweep: FAILED %s [%s] seed %d: %s\n"
                                 % (row["scenario"], row["grid"], row["seed"], row["error"]))
            el = time.monotonic() - start
            eta = el / i * (len(futs) - i)
            width = 30
            bar = "#" * int(width * i / len(futs))
            sys.stderr.write("\r[%-*s] %d/%d  %.1f s elapsed, ETA %.1f s%s"
                             % (width, bar, i, len(futs), el, eta, " " * 4))
    sys.stderr.write("\n")
    os.makedirs(args.out, exist_ok=True)
    fields = ["scenario", "grid", "seed", "reached", "max_error_m", "rms_error_m", "collisions",
              "error"]
    rows.sort(key=lambda r: (r["scenario"], r["grid"], r["seed"]))
    with open(os.path.join(args.out, "sweep.csv"), "w", newline="") as f:
        w = csv.DictWriter(f, fieldnames=fields)
        w.writeheader()
        for r in rows:
            w.writerow({k: r.get(k, "") for k in fields})
    lines = ["| scenario | grid | runs | failed | reached | max median [mm] | max p95 [mm] | "
             "RMS median [mm] | RMS p95 [mm] |", "|---|---|---|---|---|---|---|---|---|"]
    for (sc, grid), group in itertools.groupby(rows, key=lambda r: (r["scenario"], r["grid"])):
        group = list(group)
        ok = [r for r in group if "error" not in r and r["reached"]]
        mx = [1000 * r["max_error_m"] for r in ok]
        rm = [1000 * r["rms_error_m"] for r in ok]
        lines.append("| %s | %s | %d | %d | %d | %.1f | %.1f | %.1f | %.1f |" % (
            os.path.basename(sc), grid or "—", len(group),
            sum("error" in r for r in group), len(ok), median(mx), percentile(mx, 0.95),
            median(rm), percentile(rm, 0.95)))
    table = "\n".join(lines) + "\n"
    with open(os.path.join(args.out, "sweep.md"), "w") as f:
        f.write(table)
    print(table)
    print("sweep: %d runs, %d failed -> %s/sweep.{csv,md}" % (len(rows), failed, args.out))
    return 1 if failed else 0


if __name__ == "__main__":
    sys.exit(main())
