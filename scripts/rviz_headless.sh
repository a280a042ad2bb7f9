#!/usr/bin/env bash
# launch-prefix for RViz in sim.launch dump:=true: runs RViz on a private Xvfb display (software
# OpenGL) and writes PNG snapshots of its window into PT_DUMP_DIR: every PT_DUMP_EVERY seconds
# (wall; 0 = none) and rviz_end.png when the launch stops it (SIGINT/SIGTERM).
#   launch-prefix="bash $(find pioneer_tracking)/scripts/rviz_headless.sh"
set -u
dir=${PT_DUMP_DIR:-$HOME/.ros/rviz_dump}
every=${PT_DUMP_EVERY:-0}
for tool in Xvfb rviz import; do
  command -v "$tool" > /dev/null || { echo "rviz_headless: missing $tool (apt-get install xvfb rviz imagemagick)" >&2; exit 2; }
done
mkdir -p "$dir"
display=:$(( (RANDOM % 400) + 100 ))
# Own sessions: the launch's SIGINT to our process group must not end them before the snapshot.
setsid Xvfb "$display" -screen 0 1200x800x24 -nolisten tcp > /dev/null 2>&1 &
xvfb=$!
export DISPLAY=$display LIBGL_ALWAYS_SOFTWARE=1
setsid "$@" &
app=$!
snap() { import -display "$display" -window root "$1" 2>/dev/null || true; }
finish() {
  sleep 1
  snap "$dir/rviz_end.png"
  kill "$app" 2>/dev/null
  wait "$app" 2>/dev/null
  kill "$xvfb" 2>/dev/null
  wait "$xvfb" 2>/dev/null
  echo "rviz_headless: $dir/rviz_end.png"
  exit 0
}
trap finish INT TERM
n=0
while kill -0 "$app" 2>/dev/null; do
  if [ "$every" != 0 ]; then
    sleep "$every"
    snap "$dir/rviz_$(printf %03d $n).png"
    n=$((n + 1))
  else
    sleep 0.2
  fi
done
finish
