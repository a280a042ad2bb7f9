#!/usr/bin/env bash
# Build and run the core's Google Benchmark suite: 20 repetitions, medians and spread reported.
#   bash scripts/bench.sh [OUT_DIR]      (default results/bench; writes bench.json, bench.md)
# Benchmarks report speed; they are not tests and never fail on a slow machine.
set -euo pipefail
here=$(cd "$(dirname "$(readlink -f "${BASH_SOURCE[0]}")")" && pwd -P)
source "$here/env.sh"
out=$(realpath -m "${1:-$PT_ROOT/results/bench}")
bash "$here/install-deps.sh"
bash "$here/build.sh"
mkdir -p "$out"
"$PT_WS/devel/lib/pioneer_tracking/pioneer_tracking_bench" --benchmark_repetitions=20 \
  --benchmark_report_aggregates_only=true --benchmark_out="$out/bench.json" \
  --benchmark_out_format=json > /dev/null
/usr/bin/python3 - "$out/bench.json" > "$out/bench.md" <<'PY'
import json, sys
d = json.load(open(sys.argv[1]))
ctx = d["context"]
print("Machine: %d x %.0f MHz, load %s; library %s build; %s" % (
    ctx["num_cpus"], ctx["mhz_per_cpu"], ", ".join("%.2f" % l for l in ctx.get("load_avg", [])),
    ctx.get("library_build_type", "?"), ctx["date"]))
print()
print("| benchmark | median | stddev | unit |")
print("|---|---|---|---|")
rows = {}
for b in d["benchmarks"]:
    if b.get("run_type") != "aggregate":
        continue
    rows.setdefault(b["run_name"], {})[b["aggregate_name"]] = b
for name, agg in rows.items():
    m, s = agg["median"], agg.get("stddev", {})
    print("| %s | %.1f | %.1f | %s |" % (name, m["real_time"], s.get("real_time", 0.0), m["time_unit"]))
PY
cat "$out/bench.md"
echo "Written: $out/bench.json, $out/bench.md"
