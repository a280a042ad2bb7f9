#!/usr/bin/env bash
# The demo command: install what is missing, build, run the main job headless, and leave its
# results in a folder it names (default results/demo; override with the first argument).
#
# The main job: the paper's eight (Fig. 4) through the headless scenario runner, under the lab
# realism profile with the laser-identified plant — with the paper preset and with the project's
# default — and the circle (Fig. 3) beside it. Each run leaves log.csv and summary.json.
set -euo pipefail
here=$(cd "$(dirname "$(readlink -f "${BASH_SOURCE[0]}")")" && pwd -P)
source "$here/env.sh"
out=$(realpath -m "${1:-$PT_ROOT/results/demo}")

bash "$here/install-deps.sh"
bash "$here/build.sh"
run="$PT_WS/devel/lib/pioneer_tracking/pioneer_tracking_run"
scenarios="$PT_ROOT/config/scenarios"

mkdir -p "$out"
echo "== pioneer_tracking demo: headless runs -> $out"
for preset in paper default; do
  "$run" "$scenarios/eight.yaml" --profile lab --plant laser --preset "$preset" --seed 1 \
    --out "$out/eight-lab-laser-$preset"
done
"$run" "$scenarios/circle.yaml" --profile lab --plant laser --seed 1 --out "$out/circle-lab-laser-paper"
echo
echo "Results: $out"
echo "  main job: $out/eight-lab-laser-paper/{log.csv,summary.json}"
