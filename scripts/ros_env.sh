# Sourced by scripts that run ROS nodes: a private roscore on a free loopback port, stopped on exit.
# Usage: source scripts/ros_env.sh; pt_start_roscore
pt_start_roscore() {
  local port
  port=$(/usr/bin/python3 -c 'import socket; s=socket.socket(); s.bind(("127.0.0.1", 0)); print(s.getsockname()[1])')
  export ROS_MASTER_URI=http://localhost:$port
  PT_ROS_PORT=$port
  roscore -p "$port" > "${PT_ROSCORE_LOG:-/dev/null}" 2>&1 &
  PT_ROSCORE_PID=$!
  trap 'kill $PT_ROSCORE_PID 2>/dev/null; wait $PT_ROSCORE_PID 2>/dev/null || true' EXIT
  local i
  for i in $(seq 100); do rosparam list > /dev/null 2>&1 && return 0; sleep 0.1; done
  echo "roscore did not come up on port $port" >&2
  return 1
}
