#!/usr/bin/env bash
# The demo command: install what is missing, build, run the main job headless, and leave its
# results in a folder it names (default results/demo; override with the first argument).
#
# The main job: the paper's eight (Fig. 4) in the ROS loop — simulator_node + tracker_node +
# robot_state_publisher via `roslaunch pioneer_tracking sim.launch scenario:=eight`, headless, in
# lockstep on sim time, on a private roscore bound to loopback — leaving truth.csv and
# summary.json. Beside it the same eight through the headless runner (lab profile, laser plant,
# paper preset and the project's default) and the circle; each leaves log.csv and summary.json.
set -euo pipefail
here=$(cd "$(dirname "$(readlink -f "${BASH_SOURCE[0]}")")" && pwd -P)
source "$here/env.sh"
out=$(realpath -m "${1:-$PT_ROOT/results/demo}")

bash "$here/install-deps.sh"
bash "$here/build.sh"
run="$PT_WS/devel/lib/pioneer_tracking/pioneer_tracking_run"
scenarios="$PT_ROOT/config/scenarios"

mkdir -p "$out"
echo "== pioneer_tracking demo: the ROS loop (sim.launch scenario:=eight, lockstep) -> $out/eight-ros"
pt_source "$PT_WS/devel/setup.bash"
source "$here/ros_env.sh"
PT_ROSCORE_LOG="$out/roscore.log" pt_start_roscore
roslaunch -p "$PT_ROS_PORT" pioneer_tracking sim.launch scenario:=eight profile:=lab seed:=1 \
  results_dir:="$out/eight-ros" > "$out/eight-ros.log" 2>&1 || true
grep -o "eight \[profile.*" "$out/eight-ros.log" | sed 's/\x1b\[[0-9;]*m//g' || {
  echo "the ROS run failed: see $out/eight-ros.log" >&2
  exit 1
}
echo
echo "== headless runs (no ROS master) -> $out"
for preset in paper default; do
  "$run" "$scenarios/eight.yaml" --profile lab --plant laser --preset "$preset" --seed 1 \
    --out "$out/eight-lab-laser-$preset"
done
"$run" "$scenarios/circle.yaml" --profile lab --plant laser --seed 1 --out "$out/circle-lab-laser-paper"
/usr/bin/python3 "$here/pt_results.py" "$out/eight-lab-laser-paper" > /dev/null
report=$(/usr/bin/python3 "$here/pt_results.py" "$out/eight-ros")
echo
echo "Results: $out"
echo "  main job (ROS loop): $out/eight-ros/{truth.csv,summary.json}, log $out/eight-ros.log"
echo "  headless runner:     $out/eight-lab-laser-paper/{log.csv,summary.json,report.html}"
echo "Report: $report"
