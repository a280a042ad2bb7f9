# Sourced by the project's scripts: the environment ROS 1 tools need on this kind of machine.
# - Debian's /usr/bin/python3 first: `python3` may be a pyenv shim without the ROS modules.
# - the workspace lives in .ws/ inside the checkout (src/pioneer_tracking -> the repository).
PT_ROOT=$(cd "$(dirname "$(readlink -f "${BASH_SOURCE[0]}")")/.." && pwd -P)
PT_WS=${PT_WS:-$PT_ROOT/.ws}
export PATH=/usr/bin:/bin:$PATH
export PYTHONNOUSERSITE=1
unset PYTHONHOME PYTHONPATH
# Anything that starts a ROS master stays on loopback.
export ROS_HOSTNAME=localhost
unset ROS_IP
export ROS_MASTER_URI=${ROS_MASTER_URI:-http://localhost:11311}

# Source a catkin setup file from a script that runs with `set -u` (ROS's profile scripts read
# unset variables).
pt_source() {
  local had_u=0
  case $- in *u*) had_u=1 ;; esac
  set +u
  # shellcheck disable=SC1090
  source "$1"
  [ $had_u -eq 1 ] && set -u
  return 0
}

# `catkin_make install` into the workspace's install space; its log in $PT_WS/install.log, the
# tail shown on failure.
pt_install() {
  (cd "$PT_WS" && catkin_make -DPYTHON_EXECUTABLE=/usr/bin/python3 install > "$PT_WS/install.log" 2>&1) ||
    { tail -30 "$PT_WS/install.log"; return 1; }
}

# Run one of the Python tools as a module: pt_tool NAME ARGS... is
# `python3 -m pioneer_tracking_tools.NAME ARGS...` with scripts/ first on the import path (ROS's
# own PYTHONPATH, when a setup file was sourced, kept behind it).
pt_tool() {
  local name=$1
  shift
  PYTHONPATH="$PT_ROOT/scripts${PYTHONPATH:+:$PYTHONPATH}" /usr/bin/python3 -m "pioneer_tracking_tools.$name" "$@"
}
