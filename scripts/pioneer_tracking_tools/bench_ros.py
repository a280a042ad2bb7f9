#!/usr/bin/env python3
"""End to end in ROS: odometry published -> cmd_vel received, on wall time (bench/ros/latency.launch,
the probe src/ros/latency_probe.cpp). Four runs, one after the other: tracker_node as its own
process, TrackerNodelet in the probe's nodelet manager, and the bare round trip of each (a relay
in place of the tracker). Needs a ROS master (ROS_MASTER_URI; scripts/bench_ros.sh starts one).

  bench_ros.py [--cycles 2000] [--out DIR] [--no-readme]   table -> docs/benchmarks.md, bench_ros
  bench_ros.py --smoke                                      the harness works (not a timing test)
  bench_ros.py --method nmpc [--cycles N]                   the tracker (node and nodelet) running
                                                            another law; the share of the cycles
                                                            answered within the period ->
                                                            DIR/bench_ros_METHOD.md (docs untouched)
"""
import argparse
import json
import math
import os
import subprocess
import sys
import time

from .blocks import publish_table
from .runner import ROOT
from .stats import median, percentile

RUNS = [  # (key, mode, relay, what)
    ("node", "node", False, "tracker_node (own process, TCP)"),
    ("node_relay", "node", True, "relay process instead of the tracker (TCP round trip only)"),
    ("nodelet", "nodelet", False, "TrackerNodelet in the probe's manager (intra-process)"),
    ("nodelet_relay", "nodelet", True, "relay nodelet instead of the tracker (intra-process only)"),
]


def run_one(key, mode, relay, cycles, rate, out, overrides=()):
    path = os.path.join(out, "latency_%s.json" % key)
    if os.path.exists(path):
        os.remove(path)
    port = os.environ["ROS_MASTER_URI"].rsplit(":", 1)[1]
    cmd = ["roslaunch", "-p", port, "pioneer_tracking", "latency.launch", "mode:=" + mode,
           "relay:=" + ("true" if relay else "false"), "cycles:=%d" % cycles, "rate:=%g" % rate,
           "output:=" + path]
    if overrides:
        cmd.append("overrides:=[%s]" % ", ".join("'%s'" % o for o in overrides))
    log = os.path.join(out, "latency_%s.log" % key)
    timeout = 90 + 2.0 * cycles / rate
    with open(log, "w") as f:
        p = subprocess.run(cmd, stdout=f, stderr=subprocess.STDOUT, timeout=timeout)
    if not os.path.exists(path):
        raise RuntimeError("%s: no result (roslaunch exit %d; log %s)" % (key, p.returncode, log))
    with open(path) as f:
        return json.load(f)


def summary(d, period_us=1e5):
    lat = d["latency_us"]
    cycles = len(lat) + d["missing"]
    within = sum(1 for x in lat if x <= period_us)
    return {"n": len(lat), "median": median(lat), "p99": percentile(lat, 0.99),
            "p999": percentile(lat, 0.999), "max": max(lat) if lat else float("nan"),
            "missing": d["missing"], "extra": d["extra"], "bad": d["bad"],
            "within": within / cycles if cycles else float("nan")}


def plot(results, path):
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    fig, ax = plt.subplots(figsize=(7, 3.6))
    for key, _, _, what in RUNS:
        if key not in results:
            continue
        lat = sorted(results[key]["latency_us"])
        ax.plot(lat, [(i + 1) / len(lat) for i in range(len(lat))], label=what)
    ax.set_xscale("log")
    ax.set_xlabel("odometry published -> cmd_vel received [us] (wall time)")
    ax.set_ylabel("fraction of cycles")
    ax.axvline(1000, color="grey", ls=":", lw=1)
    ax.grid(True, which="both", alpha=0.3)
    ax.legend(fontsize=7, loc="lower right")
    fig.tight_layout()
    fig.savefig(path, dpi=110)
    plt.close(fig)


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--cycles", type=int, default=2000)
    ap.add_argument("--rate", type=float, default=10.0)
    ap.add_argument("--out", default=os.path.join(ROOT, "results", "bench_ros"))
    ap.add_argument("--no-readme", action="store_true", help="do not rewrite docs/benchmarks.md")
    ap.add_argument("--smoke", action="store_true",
                    help="200 cycles of the node and the nodelet; checks that every cycle is "
                         "answered with a finite, limited command (not speed)")
    ap.add_argument("--method", help="the tracker runs this controller.method (node and nodelet "
                    "only); reports the share answered within the period; docs untouched")
    a = ap.parse_args()
    os.makedirs(a.out, exist_ok=True)
    if a.method:
        return run_method(a)
    runs = [r for r in RUNS if not r[2]] if a.smoke else RUNS
    cycles = 200 if a.smoke else a.cycles
    results = {}
    for key, mode, relay, what in runs:
        t0 = time.monotonic()
        print("bench_ros: %s, %d cycles at %g Hz ..." % (what, cycles, a.rate), file=sys.stderr,
              flush=True)
        results[key] = run_one(key, mode, relay, cycles, a.rate, a.out)
        s = summary(results[key])
        print("bench_ros: %s: median %.0f us, p99 %.0f us, max %.0f us, %d answered, %d missing, "
              "%d bad (%.0f s)" % (key, s["median"], s["p99"], s["max"], s["n"], s["missing"],
                                   s["bad"], time.monotonic() - t0), file=sys.stderr, flush=True)
    if a.smoke:
        ok = True
        for key, d in results.items():
            s = summary(d)
            lat = d["latency_us"]
            # Every measured cycle answered (a few may miss on a loaded machine), no bad command.
            if s["bad"] or s["n"] < 0.9 * cycles or not all(math.isfinite(x) and x > 0 for x in lat):
                print("bench_ros smoke: %s failed: %s" % (key, s), file=sys.stderr)
                ok = False
        print("bench_ros smoke: %s (harness only, not a timing test)" % ("ok" if ok else "FAILED"))
        return 0 if ok else 1
    img = os.path.join(ROOT, "docs", "images", "bench_ros_latency.png")
    plot(results, img)
    rows = ["| configuration | cycles | median | p99 | max | unanswered |", "|---|---|---|---|---|---|"]
    for key, _, _, what in RUNS:
        s = summary(results[key])
        rows.append("| %s | %d | %.0f µs | %.0f µs | %.0f µs | %d |" % (
            what, s["n"], s["median"], s["p99"], s["max"], s["missing"]))
    load = os.getloadavg()
    body = "\n".join([
        "`bash scripts/bench_ros.sh` (%d cycles each at %g Hz after 20 of warm-up, wall time; "
        "load average at the end %.2f, %.2f, %.2f on %d cores; %s):" % (
            a.cycles, a.rate, load[0], load[1], load[2], os.cpu_count() or 0,
            time.strftime("%Y-%m-%d")),
        "",
        *rows,
        "",
        "Measured by the probe (src/ros/latency_probe.cpp) from just before it publishes the "
        "odometry (its scan of the same stamp went out just before) to the arrival of the "
        "answering cmd_vel. Nothing is subtracted: the relay rows are the transport's own share "
        "(the probe, the same messages, a relay answering at once). The tracker's status and "
        "markers have no subscribers. Aim: p99 ≤ 1 ms.",
        "",
        "![latency distribution](images/bench_ros_latency.png)",
    ])
    publish_table(body, os.path.join(a.out, "bench_ros.md"), "bench_ros", not a.no_readme)
    return 0


def run_method(a):
    """The tracker (node, nodelet) with controller.method = a.method: is every cycle answered
    within the sample period?"""
    period_us = 1e6 / a.rate
    rows = ["| configuration | cycles | median | p99 | p99.9 | max | unanswered | within %.0f ms |"
            % (period_us / 1e3), "|---|---|---|---|---|---|---|---|"]
    for key, mode, relay, what in RUNS:
        if relay:
            continue
        t0 = time.monotonic()
        print("bench_ros: %s with %s, %d cycles at %g Hz ..." % (what, a.method, a.cycles, a.rate),
              file=sys.stderr, flush=True)
        d = run_one("%s_%s" % (key, a.method), mode, False, a.cycles, a.rate, a.out,
                    ["controller.method=%s" % a.method])
        s = summary(d, period_us)
        print("bench_ros: %s: median %.0f us, p99 %.0f us, max %.0f us, within the period %.2f %% "
              "(%.0f s)" % (key, s["median"], s["p99"], s["max"], 100 * s["within"],
                            time.monotonic() - t0), file=sys.stderr, flush=True)
        rows.append("| %s, method %s | %d | %.0f µs | %.0f µs | %.0f µs | %.0f µs | %d | %.2f %% |"
                    % (what, a.method, s["n"] + s["missing"], s["median"], s["p99"], s["p999"],
                       s["max"], s["missing"], 100 * s["within"]))
    load = os.getloadavg()
    body = "\n".join([
        "`bash scripts/bench_ros.sh --method %s --cycles %d` (%g Hz, wall time; load average at the "
        "end %.2f, %.2f, %.2f on %d cores; %s):" % (
            a.method, a.cycles, a.rate, load[0], load[1], load[2], os.cpu_count() or 0,
            time.strftime("%Y-%m-%d")), "", *rows])
    path = os.path.join(a.out, "bench_ros_%s.md" % a.method)
    with open(path, "w") as f:
        f.write(body + "\n")
    print(body)
    return 0


if __name__ == "__main__":
    sys.exit(main())
