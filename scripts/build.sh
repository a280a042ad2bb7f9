#!/usr/bin/env bash
# Build the package in a catkin workspace at .ws/ (override with PT_WS=...).
#   scripts/build.sh [--tests] [extra catkin_make arguments]
# --tests also builds the test executables. The workspace's src/ holds one symlink back to the
# repository, whose root is the catkin package.
set -euo pipefail
source "$(dirname "${BASH_SOURCE[0]}")/env.sh"
build_tests=0
if [ "${1:-}" = "--tests" ]; then build_tests=1; shift; fi

mkdir -p "$PT_WS/src"
if [ ! -e "$PT_WS/src/pioneer_tracking" ]; then
  ln -s "$PT_ROOT" "$PT_WS/src/pioneer_tracking"
fi
cd "$PT_WS"
jobs=$(nproc 2>/dev/null || echo 2)
args=(-DPYTHON_EXECUTABLE=/usr/bin/python3 -DCMAKE_BUILD_TYPE=Release -DCATKIN_ENABLE_TESTING=ON)
catkin_make "${args[@]}" -j"$jobs" "$@"
if [ $build_tests -eq 1 ]; then
  catkin_make "${args[@]}" -j"$jobs" tests "$@"
fi
