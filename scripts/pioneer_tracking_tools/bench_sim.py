"""The bench_sim block of docs/benchmarks.md from scripts/bench_sim.sh's raw results: the
core's real-time factors (pioneer_tracking_bench_world's JSON) and simulator_node's
(bench_sim_node.sh's lines).

  python3 -m pioneer_tracking_tools.bench_sim OUT_DIR DOCS SMOKE   (DOCS, SMOKE: 1 or 0)

With SMOKE, exit status 1 unless every figure is there and positive (the harness works).
"""
import json
import os
import re
import sys

from .blocks import replace_block


def main(argv=None):
    argv = sys.argv if argv is None else argv
    out, docs, smoke = argv[1], argv[2] == "1", argv[3] == "1"
    d = json.load(open(os.path.join(out, "bench_world.json")))
    rows = {}
    for b in d["benchmarks"]:
        if b.get("run_type") == "aggregate" and b.get("aggregate_name") != "median":
            continue
        rows.setdefault(b["run_name"], b)

    def get(name):
        for n, b in rows.items():
            if n.startswith(name):
                return b
        raise SystemExit("bench_sim: %s missing from the run" % name)

    lines = {}
    for l in open(os.path.join(out, "sim_node.txt")):
        k, _, v = l.partition(":")
        m = re.search(r"([0-9.]+)\s*x real time", v) or re.search(r"\(([0-9.]+)x", v)
        lines[k.strip()] = (m.group(1) if m else None, v.strip())
    ok = True

    def node(world):
        f, raw = lines.get(world, (None, ""))
        nonlocal ok
        if f is None:
            ok = False
            return "(no figure: %s)" % (raw or "missing")
        return "%s×" % f
    c0, c10 = get("BM_SimulatorCore/moving:0"), get("BM_SimulatorCore/moving:10")
    s0, s10 = get("BM_Scan361/circles:0"), get("BM_Scan361/circles:10")
    ctx = d["context"]
    load = ", ".join("%.2f" % x for x in ctx.get("load_avg", []))
    body = "\n".join([
        "`bash scripts/bench_sim.sh` (machine: %d × %.0f MHz, load average %s at the start; %s):"
        % (ctx["num_cpus"], ctx["mhz_per_cpu"], load, ctx["date"][:10]),
        "",
        "| what | ours | aim |",
        "|---|---|---|",
        "| core: one robot, 361-beam laser at 10 Hz (`pioneer_tracking_bench_world`) "
        "| %.0f× real time | ≥ 2000× |" % c0["real_time_factor"],
        "| core: the same with 10 moving obstacles | %.0f× | ≥ 2000× |" % c10["real_time_factor"],
        "| one 361-beam scan (room, 7 static shapes; 10 moving circles) | %.1f µs; %.1f µs | |"
        % (s0["real_time"] / 1e3, s10["real_time"] / 1e3),
        "| `simulator_node`, pace fast, room (1 person), no subscribers "
        "(`scripts/bench_sim_node.sh`) | %s | ≥ 1000× (Stage 580–670×) |" % node("room"),
        "| `simulator_node`, pace fast, 10 moving people | %s | ≥ 500× (Stage 240–310×) |"
        % node("room10"),
        "",
        "Wall time (the core's figures are medians of 5 repetitions). The node figures are "
        "without subscribers to `scan` (no serialisation); the odometry, ground truth, tf and "
        "clock are always sent. Stage's figures are quoted, not measured here.",
    ])
    print(body)
    if docs:
        replace_block("bench_sim", body)
    if smoke:
        finite = all(v > 0 for v in (c0["real_time_factor"], c10["real_time_factor"]))
        print("bench_sim smoke: %s (harness only, not speed)" % ("ok" if ok and finite else "FAILED"))
        return 0 if ok and finite else 1
    return 0


if __name__ == "__main__":
    sys.exit(main())
