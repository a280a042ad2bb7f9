#!/usr/bin/env bash
# Real-time factor of simulator_node free-running (pace fast, no subscribers besides the tf and
# robot_state_publisher wiring of simulator.launch), one robot with a 181-beam LMS200 at 10 Hz:
# the room with one walking person, and the room with 10 moving people. Uses its own roscore on
# a free loopback port. Prints the node's own "sim time in wall time" line for each.
#   bash scripts/bench_sim_node.sh [SIM_SECONDS]     (default 600)
set -euo pipefail
here=$(cd "$(dirname "$(readlink -f "${BASH_SOURCE[0]}")")" && pwd -P)
source "$here/env.sh"
seconds=${1:-600}
bash "$here/build.sh" > /dev/null
pt_source "$PT_WS/devel/setup.bash"
source "$here/ros_env.sh"
pt_start_roscore
port=$PT_ROS_PORT
for world in "$PT_ROOT/config/worlds/room.yaml" "$PT_ROOT/bench/worlds/room10.yaml"; do
  line=$(roslaunch -p "$port" pioneer_tracking simulator.launch world_file:="$world" pace:=fast \
           duration:="$seconds" 2>&1 | grep -o "ran .* real time)" || true)
  echo "$(basename "$world" .yaml): $line"
done
