#!/usr/bin/env bash
# Fuzz the tracker's message -> validate -> control-cycle path for a fixed budget:
#   bash scripts/fuzz.sh [SECONDS]      (default 300)
# Builds test/fuzz/fuzz_tracker_cycle.cpp with Debian's clang++ and libFuzzer, AddressSanitizer
# and UndefinedBehaviorSanitizer (every UB report aborts), outside catkin: the core's sources,
# src/ros/conversions.cpp, and Debian's ROS headers in /usr/include (roscpp_serialization,
# rostime: the only ROS libraries linked). Runs it over a copy of test/fuzz/corpus/ in
# .fuzz/corpus (new inputs libFuzzer finds stay there; the committed corpus is not touched),
# prints execs, execs/s, coverage and findings, writes .fuzz/report.txt, and exits non-zero on a
# finding (a crash, a sanitizer report, a non-finite or unlimited command: the target aborts;
# artifacts in .fuzz/artifacts/). Environment: PT_FUZZ_DIR (default .fuzz), PT_FUZZ_ARGS (more
# libFuzzer flags), CXX (default clang++).
set -euo pipefail
here=$(cd "$(dirname "$(readlink -f "${BASH_SOURCE[0]}")")" && pwd -P)
source "$here/env.sh"
budget=${1:-300}
case "$budget" in '' | *[!0-9]*) echo "usage: fuzz.sh [SECONDS]" >&2; exit 2 ;; esac
root=$PT_ROOT
out=${PT_FUZZ_DIR:-$root/.fuzz}
cxx=${CXX:-clang++}
if ! command -v "$cxx" > /dev/null || ! ls /usr/lib/llvm-*/lib/clang/*/lib/linux/libclang_rt.fuzzer-x86_64.a > /dev/null 2>&1; then
  echo "fuzz.sh: needs Debian's clang and libFuzzer: apt-get install clang libclang-rt-dev" >&2
  exit 2
fi
mkdir -p "$out/obj" "$out/artifacts" "$out/corpus"

# Build: one object per source, rebuilt when it or any project header is newer.
flags=(-std=c++17 -g -O1 -fno-omit-frame-pointer -fsanitize=fuzzer,address,undefined
  -fno-sanitize-recover=all -Wall -Wextra -Werror -I"$root/include"
  -isystem /usr/include/eigen3)
newest_header=$(find "$root/include" -name '*.hpp' -newer "$out/.built" 2>/dev/null | head -1 || true)
[ -f "$out/.built" ] || newest_header=all
sources=("$root"/src/core/*.cpp "$root"/src/sim/*.cpp "$root/src/ros/conversions.cpp" "$root/test/fuzz/fuzz_tracker_cycle.cpp")
objs=()
for src in "${sources[@]}"; do
  objs+=("$out/obj/$(basename "$(dirname "$src")")_$(basename "$src" .cpp).o")
done
for src in "${sources[@]}"; do
  obj="$out/obj/$(basename "$(dirname "$src")")_$(basename "$src" .cpp).o"
  if [ -n "$newest_header" ] || [ ! -f "$obj" ] || [ "$src" -nt "$obj" ]; then
    echo "$src"
  fi
done | xargs -r -P "$(nproc 2> /dev/null || echo 2)" -I{} bash -c \
  'src={}; obj="$0/obj/$(basename "$(dirname "$src")")_$(basename "$src" .cpp).o"; '"$cxx"' "${@}" -c "$src" -o "$obj" || exit 255' \
  "$out" "${flags[@]}"
"$cxx" "${flags[@]}" "${objs[@]}" -lroscpp_serialization -lrostime -o "$out/fuzz_tracker_cycle"
touch "$out/.built"

# Run over a copy of the committed corpus.
cp -n "$root"/test/fuzz/corpus/* "$out/corpus/"
rm -f "$out"/artifacts/*
log="$out/fuzz.log"
echo "fuzz.sh: fuzzing for ${budget} s (log: $log)"
set +e
# shellcheck disable=SC2086
"$out/fuzz_tracker_cycle" -max_total_time="$budget" -max_len=65536 -timeout=10 -rss_limit_mb=2048 \
  -print_final_stats=1 -artifact_prefix="$out/artifacts/" ${PT_FUZZ_ARGS:-} "$out/corpus" > "$log" 2>&1
rc=$?
set -e

# Figures.
execs=$(sed -n 's/^stat::number_of_executed_units: *//p' "$log" | tail -1)
rate=$(sed -n 's/^stat::average_exec_per_sec: *//p' "$log" | tail -1)
rss=$(sed -n 's/^stat::peak_rss_mb: *//p' "$log" | tail -1)
counters=$(sed -n 's/.*Loaded [0-9]* modules *(\([0-9]*\) inline 8-bit counters).*/\1/p' "$log" | head -1)
last=$(grep -E '^#[0-9]+' "$log" | tail -1 || true)
cov=$(echo "$last" | sed -n 's/.*cov: \([0-9]*\).*/\1/p')
ft=$(echo "$last" | sed -n 's/.*ft: \([0-9]*\).*/\1/p')
init_cov=$(grep -E '^#[0-9]+.*(INITED|DONE)' "$log" | head -1 | sed -n 's/.*cov: \([0-9]*\).*/\1/p')
corpus_n=$(find "$out/corpus" -type f | wc -l)
seeds_n=$(find "$root/test/fuzz/corpus" -type f | wc -l)
findings=$(find "$out/artifacts" -type f | wc -l)
{
  echo "fuzz_tracker_cycle ($(date -u +%Y-%m-%dT%H:%M:%SZ), commit $(git -C "$root" rev-parse --short HEAD 2>/dev/null || echo ?), $cxx $("$cxx" -dumpversion), -fsanitize=fuzzer,address,undefined)"
  echo "budget: ${budget} s; executions: ${execs:-?}; execs/s: ${rate:-?}; peak RSS: ${rss:-?} MB"
  echo "coverage: ${cov:-?} edges (of ${counters:-?} instrumented; ${init_cov:-?} after the seed corpus), ${ft:-?} features"
  echo "corpus: ${seeds_n} seeds -> ${corpus_n} inputs in $out/corpus"
  echo "findings: ${findings} (libFuzzer exit status ${rc})"
  find "$out/artifacts" -type f | sed 's/^/  /'
} | tee "$out/report.txt"
if [ "$rc" -ne 0 ] || [ "$findings" -ne 0 ]; then
  echo "fuzz.sh: FINDING; the tail of $log:" >&2
  grep -E -A25 'ERROR|FINDING|runtime error|deadly signal' "$log" | head -60 >&2 || tail -40 "$log" >&2
  exit 1
fi
