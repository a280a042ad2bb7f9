#!/usr/bin/env bash
# Install pioneer_tracking into the workspace's install space, then build and run a separate
# package (test/downstream/pt_downstream) that finds it with find_package(catkin COMPONENTS
# pioneer_tracking) and links the core controller: the exported library and headers work.
set -euo pipefail
here=$(cd "$(dirname "$(readlink -f "${BASH_SOURCE[0]}")")" && pwd -P)
source "$here/env.sh"
pt_install
ws=$(mktemp -d)
trap 'rm -rf "$ws"' EXIT
mkdir -p "$ws/src"
cp -r "$PT_ROOT/test/downstream/pt_downstream" "$ws/src/"
pt_source "$PT_WS/install/setup.bash"
cd "$ws"
catkin_make -DPYTHON_EXECUTABLE=/usr/bin/python3 > "$ws/build.log" 2>&1 || { tail -30 "$ws/build.log"; exit 1; }
"$ws/devel/lib/pt_downstream/pt_downstream_step"
