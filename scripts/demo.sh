#!/usr/bin/env bash
# The demo command: install what is missing, build, run the main job headless, and leave its
# results in a folder it names (default results/demo; override with the first argument).
#
# Until the scenario runner exists, the main job is the core's example program: the paper's
# eight (Fig. 4) and circle (Fig. 3) with the paper preset against the loaded and nominal plants,
# and the kinematic-only baseline beside them.
set -euo pipefail
here=$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)
source "$here/env.sh"
out=$(realpath -m "${1:-$PT_ROOT/results/demo}")

bash "$here/install-deps.sh"
bash "$here/build.sh"
pt_source "$PT_WS/devel/setup.bash"
bin="$PT_WS/devel/lib/pioneer_tracking/pioneer_tracking_example"

mkdir -p "$out"
echo "== running the paper's trajectories headless -> $out"
for tr in eight circle; do
  for plant in nominal loaded; do
    "$bin" --trajectory "$tr" --plant "$plant" --out "$out/$tr-$plant"
    "$bin" --trajectory "$tr" --plant "$plant" --kinematic --out "$out/$tr-$plant-kinematic"
  done
done
echo
echo "Results: $out (one folder per run: log.csv, summary.json)"
