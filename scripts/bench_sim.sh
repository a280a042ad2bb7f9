#!/usr/bin/env bash
# The simulator's real-time factors again (README "The simulator", Speed): the core
# (pioneer_tracking_bench_world: one robot, 361-beam laser at 10 Hz, 0 and 10 moving obstacles; one
# 361-beam scan) and simulator_node free-running (scripts/bench_sim_node.sh). Writes the bench_sim
# block of docs/benchmarks.md (not with --smoke or --no-docs).
#   bash scripts/bench_sim.sh [--smoke] [--no-docs] [OUT_DIR]    (default results/bench_sim)
#   --smoke: a few iterations and 20 simulated seconds: the harness works (not speed)
set -euo pipefail
here=$(cd "$(dirname "$(readlink -f "${BASH_SOURCE[0]}")")" && pwd -P)
source "$here/env.sh"
smoke=0
docs=1
dir=""
for a in "$@"; do
  case "$a" in
    --smoke) smoke=1; docs=0 ;;
    --no-docs) docs=0 ;;
    *) dir=$a ;;
  esac
done
out=$(realpath -m "${dir:-$PT_ROOT/results/bench_sim}")
mkdir -p "$out"
bash "$here/build.sh" > "$out/build.log" 2>&1 || { tail -30 "$out/build.log"; exit 1; }
if [ $smoke -eq 1 ]; then
  gb=(--benchmark_min_time=0.001)
  seconds=20
else
  gb=(--benchmark_repetitions=5 --benchmark_report_aggregates_only=true)
  seconds=600
fi
echo "bench_sim: the core (pioneer_tracking_bench_world) ..." >&2
"$PT_WS/devel/lib/pioneer_tracking/pioneer_tracking_bench_world" "${gb[@]}" \
  --benchmark_out="$out/bench_world.json" --benchmark_out_format=json > /dev/null
echo "bench_sim: simulator_node, pace fast, $seconds simulated seconds per world ..." >&2
bash "$here/bench_sim_node.sh" "$seconds" | tee "$out/sim_node.txt" >&2
/usr/bin/python3 - "$out" "$docs" "$smoke" "$here" <<'PY'
import json, os, re, sys
sys.path.insert(0, sys.argv[4])
import pt_common
out, docs, smoke = sys.argv[1], sys.argv[2] == "1", sys.argv[3] == "1"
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
    global ok
    if f is None:
        ok = False
        return "(no figure: %s)" % (raw or "missing")
    return "%s×" % f
c0, c10 = get("BM_SimulatorCore/moving:0"), get("BM_SimulatorCore/moving:10")
s0, s10 = get("BM_Scan361/circles:0"), get("BM_Scan361/circles:10")
ctx = d["context"]
body = "\n".join([
    "`bash scripts/bench_sim.sh` (machine: %d × %.0f MHz, load average %s at the start; %s):" % (
        ctx["num_cpus"], ctx["mhz_per_cpu"], ", ".join("%.2f" % x for x in ctx.get("load_avg", [])),
        ctx["date"][:10]),
    "",
    "| what | ours | aim |",
    "|---|---|---|",
    "| core: one robot, 361-beam laser at 10 Hz (`pioneer_tracking_bench_world`) | %.0f× real time | ≥ 2000× |" % c0["real_time_factor"],
    "| core: the same with 10 moving obstacles | %.0f× | ≥ 2000× |" % c10["real_time_factor"],
    "| one 361-beam scan (room, 7 static shapes; 10 moving circles) | %.1f µs; %.1f µs | |" % (
        s0["real_time"] / 1e3, s10["real_time"] / 1e3),
    "| `simulator_node`, pace fast, room (1 person), no subscribers (`scripts/bench_sim_node.sh`) | %s | ≥ 1000× (Stage 580–670×) |" % node("room"),
    "| `simulator_node`, pace fast, 10 moving people | %s | ≥ 500× (Stage 240–310×) |" % node("room10"),
    "",
    "Wall time (the core's figures are medians of 5 repetitions). The node figures are without "
    "subscribers to `scan` (no serialisation); the odometry, ground truth, tf and clock are always "
    "sent. Stage's figures are the issue's, not measured here.",
])
print(body)
if docs:
    pt_common.replace_readme_block("bench_sim", body, readme=os.path.join(pt_common.ROOT, "docs", "benchmarks.md"))
if smoke:
    finite = all(v > 0 for v in (c0["real_time_factor"], c10["real_time_factor"]))
    print("bench_sim smoke: %s (harness only, not speed)" % ("ok" if ok and finite else "FAILED"))
    sys.exit(0 if ok and finite else 1)
PY
