#!/usr/bin/env bash
# The test command: install what is missing, build, run every test (gtest on the core, the checks
# recorded as tests; rostests as they arrive), and end with one line `N passed, N failed`
# counted from the JUnit result files. Exits non-zero on any failure, on a build failure, or when
# no test ran.
#   bash scripts/test.sh
set -uo pipefail
here=$(cd "$(dirname "$(readlink -f "${BASH_SOURCE[0]}")")" && pwd -P)
source "$here/env.sh"

if ! bash "$here/install-deps.sh"; then
  echo "0 passed, 1 failed"
  echo "test.sh: installing the dependencies failed" >&2
  exit 1
fi
if ! bash "$here/build.sh" --tests; then
  echo "test.sh: the build failed" >&2
  echo "0 passed, 1 failed"
  exit 1
fi

results="$PT_WS/build/test_results/pioneer_tracking"
rm -rf "$results"
cd "$PT_WS"
# run_tests keeps going past failing tests; the verdict comes from the result files.
catkin_make -DPYTHON_EXECUTABLE=/usr/bin/python3 run_tests -j1 || true
# Checks that need the finished build (not run inside make): another package links the core.
/usr/bin/python3 "$here/junit_check.py" "$results/check-downstream.xml" checks downstream_links_core \
  -- bash "$here/check_downstream.sh"
# The install space alone runs sim.launch.
/usr/bin/python3 "$here/junit_check.py" "$results/check-install_space.xml" checks install_space_sim_launch \
  -- bash "$here/check_install_space.sh"
# pytest (Debian's python3-pytest) on the Python tools: plots and reports.
/usr/bin/python3 -m pytest -q -p no:cacheprovider "$PT_ROOT/test/python" \
  --junitxml="$results/pytest-python.xml" || true
# The README's results table script still runs end to end (1 seed, nothing rewritten).
/usr/bin/python3 "$here/junit_check.py" "$results/check-results_table.xml" checks results_table_smoke \
  -- /usr/bin/python3 "$here/results_table.py" --seeds 1 --no-readme --out "$PT_WS/results_table_smoke"
# Smoke runs of the benchmark suites: the harnesses work (not timing tests; the Google Benchmark
# smoke runs inside make as check-bench_smoke). The simulator's factors, and ROS end to end: 200
# cycles of tracker_node and of the nodelet, every cycle answered with a finite, limited command.
/usr/bin/python3 "$here/junit_check.py" "$results/check-bench_sim_smoke.xml" checks bench_sim_smoke \
  -- bash "$here/bench_sim.sh" --smoke "$PT_WS/bench_sim_smoke"
/usr/bin/python3 "$here/junit_check.py" "$results/check-bench_ros_smoke.xml" checks bench_ros_smoke \
  -- bash "$here/bench_ros.sh" --smoke --no-build --out "$PT_WS/bench_ros_smoke"
# The tracking suite's harness (docs/benchmarks.md): 1 seed of a few cells, docs untouched.
/usr/bin/python3 "$here/junit_check.py" "$results/check-bench_tracking.xml" checks bench_tracking_smoke \
  -- /usr/bin/python3 "$here/bench_tracking.py" --smoke
# The robustness benchmark's harness (plants unlike the model; a few cells, docs untouched).
/usr/bin/python3 "$here/junit_check.py" "$results/check-bench_robustness.xml" checks bench_robustness_smoke \
  -- /usr/bin/python3 "$here/bench_robustness.py" --smoke
# The avoidance benchmark's harness (a few episodes per method, temp dir, docs untouched).
/usr/bin/python3 "$here/junit_check.py" "$results/check-bench_avoidance.xml" checks bench_avoidance_smoke \
  -- /usr/bin/python3 "$here/bench_avoidance.py" --smoke
# The integration check against the driver stack (RosAria on AriaCoda, AMRISim as the robot):
# only when their sources are given (PT_ARIA_SOURCES, or PT_ARIACODA_SRC / PT_ROSARIA_SRC /
# PT_AMRISIM_SRC); without them its test cases are recorded as skipped.
bash "$here/integration_rosaria.sh" --if-sources --config shipped \
  --junit "$results/integration-rosaria.xml" > "$PT_WS/integration_rosaria.log" 2>&1 || true
tail -5 "$PT_WS/integration_rosaria.log"
echo
echo "== results: $results"
/usr/bin/python3 "$here/count_results.py" "$results" --expect-file "$PT_ROOT/test/expected_tests.txt"
