#!/usr/bin/env bash
# One command for docs/benchmarks.md: installs what is missing, builds, runs every benchmark suite
# (quality of tracking and avoidance against the baselines, speed of the core, the simulator's
# real-time factors, ROS end to end) and rewrites each table between its markers in
# docs/benchmarks.md. Progress on stderr. Speed figures are reported, never judged.
#   bash scripts/benchmarks.sh [OUT_DIR]     (default results/benchmarks)
set -euo pipefail
here=$(cd "$(dirname "$(readlink -f "${BASH_SOURCE[0]}")")" && pwd -P)
source "$here/env.sh"
out=$(realpath -m "${1:-$PT_ROOT/results/benchmarks}")
mkdir -p "$out"
step() { echo "== benchmarks: $*" >&2; }
step "dependencies and build"
bash "$here/install-deps.sh"
bash "$here/build.sh" > "$out/build.log" 2>&1 || { tail -30 "$out/build.log"; exit 1; }
# Suites are appended here as they land (each writes its own block of docs/benchmarks.md).
step "speed of the core: Google Benchmark, 20 repetitions (bench_speed)"
bash "$here/bench.sh" "$out/bench" --write-docs > "$out/bench.log" 2>&1 || { tail -30 "$out/bench.log"; exit 1; }
step "the simulator's real-time factors (bench_sim)"
bash "$here/bench_sim.sh" "$out/bench_sim" 2>&1 | sed 's/^/   /' >&2
step "ROS end to end, 4 runs of 2000 cycles at 10 Hz, about 14 minutes (bench_ros)"
bash "$here/bench_ros.sh" --no-build --out "$out/bench_ros" > "$out/bench_ros.log"
step "tracking suite: 16 methods x circle, eight, random x 5 profiles x 20 seeds (about 4 minutes)"
/usr/bin/python3 "$here/bench_tracking.py" --out "$out/bench_tracking"
step "robots unlike the model: 4 methods x circle, eight x 21 plants x 10 seeds (about 2 minutes)"
/usr/bin/python3 "$here/bench_robustness.py" --out "$out/bench_robustness"
step "avoidance: force field vs potential field vs DWA, 200 episodes each (a few minutes)"
/usr/bin/python3 "$here/bench_avoidance.py" --out "$out/avoidance"
step "done: docs/benchmarks.md, raw results in $out"
