#!/usr/bin/env bash
# End to end in ROS (wall time): odometry published -> cmd_vel received, tracker_node and the
# TrackerNodelet, and the bare round trip of each (pioneer_tracking_tools.bench_ros; a private
# roscore on a free loopback port). Writes docs/benchmarks.md's bench_ros block (not with
# --smoke/--no-readme).
#   bash scripts/bench_ros.sh [--cycles N] [--out DIR] [--no-readme] [--no-build]
#   bash scripts/bench_ros.sh --smoke      the harness works, commands come back finite (not speed)
set -euo pipefail
here=$(cd "$(dirname "$(readlink -f "${BASH_SOURCE[0]}")")" && pwd -P)
source "$here/env.sh"
args=()
build=1
for a in "$@"; do
  if [ "$a" = "--no-build" ]; then build=0; else args+=("$a"); fi
done
[ $build -eq 1 ] && bash "$here/build.sh" > /dev/null
pt_source "$PT_WS/devel/setup.bash"
source "$here/ros_env.sh"
pt_start_roscore
pt_tool bench_ros "${args[@]}"
