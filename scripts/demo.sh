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
echo "== pioneer_tracking demo: the ROS loop (sim.launch scenario:=eight, lockstep, RViz headless) -> $out/eight-ros"
pt_source "$PT_WS/devel/setup.bash"
if PT_SIM_ARGS="profile:=lab seed:=1" bash "$here/rviz_dump.sh" eight "$out/eight-ros-rviz" > "$out/eight-ros.log" 2>&1; then
  rm -rf "$out/eight-ros"
  mv "$out/eight-ros-rviz/run" "$out/eight-ros"
  mv "$out/eight-ros-rviz/rviz_end.png" "$out/eight-ros/rviz.png"
  rm -rf "$out/eight-ros-rviz"
else
  # No RViz/Xvfb here (rviz_dump.sh says which): the same run without the picture.
  echo "(no RViz dump: $(tail -1 "$out/eight-ros.log"))"
  source "$here/ros_env.sh"
  PT_ROSCORE_LOG="$out/roscore.log" pt_start_roscore
  roslaunch -p "$PT_ROS_PORT" pioneer_tracking sim.launch scenario:=eight profile:=lab seed:=1 \
    results_dir:="$out/eight-ros" > "$out/eight-ros.log" 2>&1 || true
fi
[ -s "$out/eight-ros/summary.json" ] || { echo "the ROS run failed: see $out/eight-ros.log" >&2; exit 1; }
/usr/bin/python3 -c 'import json,sys; s=json.load(open(sys.argv[1])); print("eight in ROS [%s, %s plant, %s preset, seed %d]: reached at %.1f s; after it max %.1f mm, RMS %.1f mm; %d collisions" % (s["profile"], s["plant"], s["preset"], s["seed"], s["reach_time_s"] or 0, 1000*(s["max_error_m"] or 0), 1000*(s["rms_error_m"] or 0), s["collisions"]))' "$out/eight-ros/summary.json"
echo
echo "== headless runs (no ROS master) -> $out"
for preset in paper default; do
  "$run" "$scenarios/eight.yaml" --profile lab --plant laser --preset "$preset" --seed 1 \
    --out "$out/eight-lab-laser-$preset"
done
"$run" "$scenarios/circle.yaml" --profile lab --plant laser --seed 1 --out "$out/circle-lab-laser-paper"
/usr/bin/python3 "$here/pt_results.py" "$out/eight-lab-laser-paper" > /dev/null
rviz_arg=()
[ -f "$out/eight-ros/rviz.png" ] && rviz_arg=(--rviz "$out/eight-ros/rviz.png")
report=$(/usr/bin/python3 "$here/pt_results.py" "$out/eight-ros" "${rviz_arg[@]}")
echo
echo "Results: $out"
echo "  main job (ROS loop): $out/eight-ros/{truth.csv,summary.json,rviz.png,report.html}"
echo "  headless runner:     $out/eight-lab-laser-paper/{log.csv,summary.json,report.html}"
echo "Report: $report"
