#!/usr/bin/env bash
# The simulator's real-time factors again (docs/results.md, Speed): the core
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
pt_tool bench_sim "$out" "$docs" "$smoke"
