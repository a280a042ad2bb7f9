#!/usr/bin/env python3
"""The Google Benchmark table of the core (pioneer_tracking_bench's JSON) in markdown: median and
stddev of the repetitions, wall and CPU time, and the ratio of the tracker's full cycle to the
DWA baseline's cycle when BM_DwaCycle is in the run ("n/a" otherwise).

  bench_speed.py BENCH.json [--readme docs/benchmarks.md]   (the bench_speed block)
"""
import argparse
import json
import sys

from .blocks import replace_block

WHAT = {
    "BM_ControllerStep": "one controller step",
    "BM_ControllerStepWithTrajectory": "one step with the two trajectory evaluations (eight)",
    "BM_PlantRk4Step": "one plant step (RK4)",
    "BM_HeadlessRunCircle": "a headless run: circle, 3 laps, lab (283 samples)",
    "BM_FullCycle": "**the tracker's full cycle** (onScan + onOdometry, 361 beams)",
    "BM_CycleValidation": "… scan validation (checkScan)",
    "BM_CycleClustering": "… clusters and segments (extractObstacles)",
    "BM_CycleTracking": "… obstacle tracking (eq. 20)",
    "BM_CycleMemory": "… memory of returns out of view (incl. copying the set)",
    "BM_CycleForceField": "… force field (eqs. 16–21)",
    "BM_CycleController": "… controller (eqs. A13, A10, A14, 15, 7)",
    "BM_DwaCycle": "DWA baseline's cycle",
    "BM_DefaultLawStepCpu": "the default law's step, replayed closed loop (eight, lab)",
    "BM_NmpcSolve": "one NMPC step (an Ipopt solve), the same replay",
}


def table(d):
    ctx = d["context"]
    rows = {}
    for b in d["benchmarks"]:
        if b.get("run_type") != "aggregate":
            continue
        rows.setdefault(b["run_name"], {})[b["aggregate_name"]] = b
    out = ["Machine: %d × %.0f MHz, load average %s at the start; Google Benchmark %s build; %s; "
           "%s repetitions." % (
               ctx["num_cpus"], ctx["mhz_per_cpu"],
               ", ".join("%.2f" % x for x in ctx.get("load_avg", [])),
               ctx.get("library_build_type", "?"), ctx["date"][:10],
               next(iter(rows.values()))["median"].get("repetitions", "?") if rows else "?"),
           "",
           "| benchmark | | median (CPU) | stddev (CPU) | median (wall) | unit |",
           "|---|---|---|---|---|---|"]
    for name, agg in rows.items():
        if "BM_CycleScene" in name:
            continue
        m, s = agg["median"], agg.get("stddev", {})
        base = name.split("/")[0]
        out.append("| %s | %s | %.1f | %.1f | %.1f | %s |" % (
            name, WHAT.get(base, ""), m["cpu_time"], s.get("cpu_time", 0.0), m["real_time"],
            m["time_unit"]))

    def median(name, key="cpu_time"):
        for n, agg in rows.items():
            if n.split("/")[0] == name:
                t = agg["median"][key]
                return t * {"ns": 1.0, "us": 1e3, "ms": 1e6, "s": 1e9}[agg["median"]["time_unit"]]
        return None

    full, dwa = median("BM_FullCycle"), median("BM_DwaCycle")
    out.append("")
    out.append("Full cycle / DWA cycle (CPU medians): %s." % (
        "%.2f (%.2f µs / %.2f µs)" % (full / dwa, full / 1e3, dwa / 1e3) if full and dwa else "n/a"
        " (no BM_DwaCycle in this run)"))
    law, nmpc = rows.get("BM_DefaultLawStepCpu", {}).get("median"), \
        rows.get("BM_NmpcSolve", {}).get("median")
    if law and nmpc:
        out.append("Per control step, CPU time of the thread (medians over the repetitions of "
                   "each step's median and p99): default law %.2f µs / %.2f µs, NMPC %.0f µs / "
                   "%.0f µs (%d fallbacks): NMPC costs %.0f× the default law (medians)." % (
                       law["cpu_median_us"], law["cpu_p99_us"], nmpc["cpu_median_us"],
                       nmpc["cpu_p99_us"], nmpc.get("fallbacks", 0),
                       nmpc["cpu_median_us"] / law["cpu_median_us"]))
    scene = rows.get("BM_CycleScene/iterations:1", {}).get("median")
    if scene:
        out.append("The recorded scene of the cycle benchmarks: %d beams, %.1f clusters and %.0f "
                   "returns per scan on average, the force field avoiding or returning in %.0f %% "
                   "of the cycles, %d collisions." % (
                       scene["beams"], scene["clusters"], scene["returns"],
                       100 * scene["avoiding_share"], scene["collisions"]))
    return "\n".join(out)


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("json")
    ap.add_argument("--readme", help="write the table into this file's bench_speed block")
    a = ap.parse_args()
    with open(a.json) as f:
        body = table(json.load(f))
    print(body)
    if a.readme:
        replace_block("bench_speed", body, a.readme)
    return 0


if __name__ == "__main__":
    sys.exit(main())
