#!/usr/bin/env bash
# The install space works on its own: after `catkin_make install`, with only install/setup.bash
# sourced (not the devel space), `roslaunch pioneer_tracking sim.launch` runs the circle for 3 s
# of sim time on a private loopback roscore and leaves its summary.
set -euo pipefail
here=$(cd "$(dirname "$(readlink -f "${BASH_SOURCE[0]}")")" && pwd -P)
source "$here/env.sh"
pt_install
out=$(mktemp -d)
trap 'rm -rf "$out"' EXIT
(
  # A clean environment: the install space only.
  env -i HOME="$HOME" PATH=/usr/bin:/bin ROS_HOSTNAME=localhost bash -c '
    set -e
    set +u; source "'"$PT_WS"'/install/setup.bash"; set -u
    case "$(rospack find pioneer_tracking)" in
      "'"$PT_WS"'/install/"*) ;;
      *) echo "pioneer_tracking resolves to $(rospack find pioneer_tracking), not the install space"; exit 1 ;;
    esac
    source "'"$here"'/ros_env.sh"
    pt_start_roscore
    roslaunch -p "$PT_ROS_PORT" pioneer_tracking sim.launch scenario:=circle duration:=3 \
      results_dir:="'"$out"'/run" > "'"$out"'/launch.log" 2>&1 || true
    test -s "'"$out"'/run/summary.json" || { tail -30 "'"$out"'/launch.log"; exit 1; }
    grep -q "\"scenario\": \"circle\"" "'"$out"'/run/summary.json"
    echo "install space: sim.launch ran: $(grep -o "\"samples\": [0-9]*" "'"$out"'/run/summary.json")"
  '
)
