#!/usr/bin/env bash
# Headless RViz dump: runs `sim.launch scenario:=NAME` with RViz (config/pioneer_tracking.rviz,
# framed top-down on the scenario) under xvfb-run on software OpenGL, and writes PNG snapshots of
# the RViz window into OUT_DIR: rviz_end.png at the end, and rviz_NNN.png every N sim seconds with
# --every N. No display is needed.
#   bash scripts/rviz_dump.sh SCENARIO_NAME [OUT_DIR] [--every N]
# PT_SIM_ARGS adds roslaunch arguments (e.g. "profile:=lab seed:=1"). The run's truth.csv and
# summary.json land in OUT_DIR/run (python3 scripts/pt_results.py OUT_DIR/run --rviz ... reports).
set -euo pipefail
here=$(cd "$(dirname "$(readlink -f "${BASH_SOURCE[0]}")")" && pwd -P)
source "$here/env.sh"
scenario=${1:?usage: rviz_dump.sh SCENARIO_NAME [OUT_DIR] [--every N]}
out=$(realpath -m "${2:-$PT_ROOT/results/rviz/$scenario}")
every=0
if [ "${3:-}" = "--every" ]; then every=${4:?--every needs seconds}; fi
missing=()
for tool in ${PT_RVIZ_DUMP_TOOLS:-xvfb-run rviz import}; do
  command -v "$tool" > /dev/null || missing+=("$tool")
done
if [ ${#missing[@]} -gt 0 ]; then
  echo "rviz_dump: missing ${missing[*]}: apt-get install xvfb xauth rviz imagemagick" >&2
  exit 2
fi
scenario_file="$PT_ROOT/config/scenarios/$scenario.yaml"
[ -f "$scenario_file" ] || { echo "rviz_dump: no scenario $scenario_file" >&2; exit 2; }
mkdir -p "$out"
pt_source "$PT_WS/devel/setup.bash"

# Frame the whole scenario: the bounding box of the reference (from a headless run) and the world.
"$PT_WS/devel/lib/pioneer_tracking/pioneer_tracking_run" "$scenario_file" --quiet --out "$out/headless"
/usr/bin/python3 - "$out/headless/log.csv" "$PT_ROOT/config/pioneer_tracking.rviz" \
  "$out/view.rviz" <<'PY'
import csv, sys
xs, ys = [], []
with open(sys.argv[1]) as f:
    for r in csv.DictReader(f):
        xs += [float(r["x_ref"]), float(r["x"])]
        ys += [float(r["y_ref"]), float(r["y"])]
cx, cy = (min(xs) + max(xs)) / 2, (min(ys) + max(ys)) / 2
span = max(max(xs) - min(xs), max(ys) - min(ys), 1.0) * 1.25
scale = 600.0 / span  # pixels per metre: the render area is about 650 pixels high
text = open(sys.argv[2]).read()
text = text.replace("      Scale: 220\n", "      Scale: %.1f\n" % scale)
text = text.replace("      X: 0\n      Y: 0\n", "      X: %.3f\n      Y: %.3f\n" % (cx, cy))
open(sys.argv[3], "w").write(text)
PY

cat > "$out/inner.sh" <<INNER
#!/usr/bin/env bash
set -u
source "$here/ros_env.sh"
pt_start_roscore
rviz -d "$out/view.rviz" > "$out/rviz.log" 2>&1 &
rv=\$!
for i in \$(seq 300); do  # RViz up and listening to the tracker's markers
  rostopic info /tracker/markers 2>/dev/null | grep -q "/rviz" && break
  sleep 0.2
done
roslaunch -p "\$PT_ROS_PORT" pioneer_tracking sim.launch scenario:=$scenario \
  pace:=$([ "$every" = 0 ] && echo lockstep || echo realtime) wait_for:="[obstacles]" \
  results_dir:="$out/run" ${PT_SIM_ARGS:-} > "$out/sim.log" 2>&1 &
sim=\$!
n=0
if [ "$every" != 0 ]; then
  while kill -0 \$sim 2>/dev/null; do
    sleep $every
    import -window root "$out/rviz_\$(printf %03d \$n).png" 2>/dev/null || true
    n=\$((n + 1))
  done
fi
wait \$sim || true
sleep 3  # let RViz draw the last markers
import -window root "$out/rviz_end.png"
kill \$rv 2>/dev/null || true
INNER
chmod +x "$out/inner.sh"
LIBGL_ALWAYS_SOFTWARE=1 xvfb-run -a -s "-screen 0 1200x800x24" "$out/inner.sh"
rm -f "$out/inner.sh"
echo "rviz_dump: $out/rviz_end.png"
