#!/usr/bin/env bash
# Build and run the core's Google Benchmark suite: 20 repetitions, medians and spread reported.
#   bash scripts/bench.sh [OUT_DIR] [--write-docs]   (default results/bench; writes bench.json,
#   bench.md; --write-docs also the bench_speed block of docs/benchmarks.md, with the ratio of the
#   full cycle to the DWA baseline's cycle when BM_DwaCycle is built)
# Benchmarks report speed; they are not tests and never fail on a slow machine.
set -euo pipefail
here=$(cd "$(dirname "$(readlink -f "${BASH_SOURCE[0]}")")" && pwd -P)
source "$here/env.sh"
readme=""
if [ "${1:-}" = "--write-docs" ]; then readme="$PT_ROOT/docs/benchmarks.md"; shift; fi
if [ "${2:-}" = "--write-docs" ]; then readme="$PT_ROOT/docs/benchmarks.md"; fi
out=$(realpath -m "${1:-$PT_ROOT/results/bench}")
bash "$here/install-deps.sh"
bash "$here/build.sh"
mkdir -p "$out"
"$PT_WS/devel/lib/pioneer_tracking/pioneer_tracking_bench" --benchmark_repetitions=20 \
  --benchmark_report_aggregates_only=true --benchmark_out="$out/bench.json" \
  --benchmark_out_format=json > /dev/null
pt_tool bench_speed "$out/bench.json" ${readme:+--readme "$readme"} > "$out/bench.md"
cat "$out/bench.md"
echo "Written: $out/bench.json, $out/bench.md"
