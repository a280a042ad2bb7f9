#!/usr/bin/env bash
# Integration check against the driver stack a lab runs: this package's robot.launch driving
# RosAria (built on AriaCoda) connected to AMRISim (the open continuation of MobileSim) as the
# robot, on the circle, the eight and the line with a box. Optional: nothing of those projects is
# in this repository; the script builds them from source folders you give it, in a scratch folder
# outside the repository, and reports the same metrics as the simulator's runner plus what the
# driver does to the commands (latency in samples, set-point ramps, quantisation).
# docs/integration.md explains the set-up, the metrics and what was measured.
#
#   bash scripts/integration_rosaria.sh [options]
#
# Sources (each a folder holding that project's checkout; a copy is made in the scratch folder and
# patched there, the folder itself is never written):
#   --aria DIR       AriaCoda            (env PT_ARIACODA_SRC)
#   --rosaria DIR    RosAria             (env PT_ROSARIA_SRC)
#   --amrisim DIR    AMRISim with Stage  (env PT_AMRISIM_SRC)
#   --sources DIR    one folder with AriaCoda/, rosaria/ and AMRISim/ in it (env PT_ARIA_SOURCES)
#   --clone          clone the missing ones from their public repositories (needs the network):
#                    github.com/reedhedges/AriaCoda, amor-ros-pkg/rosaria, reedhedges/AMRISim
# Where:
#   --scratch DIR    build folder (env PT_INTEG_SCRATCH; default ${TMPDIR:-/tmp}/pioneer_tracking_integ);
#                    must be outside the repository. Builds are reused; --rebuild starts afresh.
#   --results DIR    results folder (default SCRATCH/results/YYYYmmdd-HHMMSS): per run its bag,
#                    every process's log, metrics.json; summary.md / summary.json for all runs.
# What to run:
#   --scenarios "circle eight line"   scenario names in config/scenarios/ or paths to YAML files
#   --config LABEL[:KEY=VALUE,...]    a tracker configuration to run, repeatable; the KEY=VALUEs go
#                    into robot.launch's overrides (scenario keys, e.g. controller.kinematic_only=true).
#                    Default: "shipped" (no overrides) and "kinematic_only:controller.kinematic_only=true".
#   --set KEY=VALUE  add one override to every configuration (repeatable)
#   --overlay FILE   robot.launch's overlay for every run (e.g. a calibration file)
#   --after S        how long to keep recording after the trajectory's end (default 20 s)
#   --build-only     build, run nothing;   --no-build: use the builds in SCRATCH as they are
#   --junit FILE     write one JUnit test case per scenario of the first configuration
#                    (IntegrationRosAria.<scenario>): passed when the run reached the path and did
#                    not hunt after the end; with no sources (and no --clone) every case is written
#                    as skipped and the script exits 0.
#   --if-sources     exit 0 quietly (after writing the skipped JUnit cases) when no source is given
#
# Known snags of these sources on Debian 12, patched in the scratch copies only: Stage's gui.c
# divides by an undeclared `i` (one character: s/i -> s/r); RosAria's boost::bind placeholders
# need their namespace; RosAria's laser publisher reports angle_min = angle_max = 0 for the
# simulated LMS200 (its angles are taken from the laser's degrees choice instead); AMRISim needs a
# robot name (-r p3dx:robot1) and an X display even with --no-gui (it runs under Xvfb here).
# Runs are on wall time (AMRISim runs in real time); the verdicts come from statistics of the
# recorded run, never from sleeps. Ground truth: AMRISim's odometry with its error model off
# (--no-error), i.e. the simulated robot's true motion from its start pose.
# Build dependencies beyond the project's: the "integration check" block of
# scripts/debian-packages.txt (GTK 2, autotools, ROS tf); Xvfb.
set -euo pipefail
here=$(cd "$(dirname "$(readlink -f "${BASH_SOURCE[0]}")")" && pwd -P)
source "$here/env.sh"

aria=${PT_ARIACODA_SRC:-}
rosaria=${PT_ROSARIA_SRC:-}
amrisim=${PT_AMRISIM_SRC:-}
sources=${PT_ARIA_SOURCES:-}
clone=0
scratch=${PT_INTEG_SCRATCH:-${TMPDIR:-/tmp}/pioneer_tracking_integ}
results=""
scenarios="circle eight line"
configs=()
sets=()
overlay=""
after=20
build=1
rebuild=0
build_only=0
junit=""
if_sources=0
jobs=2

usage() { sed -n '2,/^set -euo/p' "${BASH_SOURCE[0]}" | sed -e '$d' -e 's/^# \{0,1\}//'; }
while [ $# -gt 0 ]; do
  case "$1" in
    --aria) aria=$2; shift 2 ;;
    --rosaria) rosaria=$2; shift 2 ;;
    --amrisim) amrisim=$2; shift 2 ;;
    --sources) sources=$2; shift 2 ;;
    --clone) clone=1; shift ;;
    --scratch) scratch=$2; shift 2 ;;
    --results) results=$2; shift 2 ;;
    --scenarios) scenarios=$2; shift 2 ;;
    --config) configs+=("$2"); shift 2 ;;
    --set) sets+=("$2"); shift 2 ;;
    --overlay) overlay=$(readlink -f "$2"); shift 2 ;;
    --after) after=$2; shift 2 ;;
    --no-build) build=0; shift ;;
    --rebuild) rebuild=1; shift ;;
    --build-only) build_only=1; shift ;;
    --junit) junit=$2; shift 2 ;;
    --if-sources) if_sources=1; shift ;;
    -h | --help) usage; exit 0 ;;
    *) echo "integration_rosaria: unknown option $1 (--help)" >&2; exit 2 ;;
  esac
done
[ ${#configs[@]} -eq 0 ] && configs=("shipped" "kinematic_only:controller.kinematic_only=true")
if [ -n "$sources" ]; then
  [ -z "$aria" ] && [ -d "$sources/AriaCoda" ] && aria=$sources/AriaCoda
  [ -z "$rosaria" ] && [ -d "$sources/rosaria" ] && rosaria=$sources/rosaria
  [ -z "$amrisim" ] && [ -d "$sources/AMRISim" ] && amrisim=$sources/AMRISim
fi

py=(/usr/bin/python3 "$here/integration_rosaria.py")
scenario_names() { for s in $scenarios; do basename "$s" .yaml; done; }

# No sources: the test command records the check as skipped.
if [ -z "$aria$rosaria$amrisim" ] && [ $clone -eq 0 ] && [ $build -eq 1 ]; then
  msg="no AriaCoda/RosAria/AMRISim sources given (PT_ARIA_SOURCES, --aria/--rosaria/--amrisim or --clone)"
  [ -n "$junit" ] && "${py[@]}" junit-skipped "$junit" "$msg" $(scenario_names)
  if [ $if_sources -eq 1 ]; then
    echo "integration_rosaria: skipped: $msg"
    exit 0
  fi
  echo "integration_rosaria: $msg" >&2
  exit 2
fi

case "$(readlink -m "$scratch")/" in
  "$PT_ROOT"/*) echo "integration_rosaria: the scratch folder must be outside the repository" >&2; exit 2 ;;
esac
[ $rebuild -eq 1 ] && rm -rf "$scratch/src" "$scratch/ws" "$scratch/stamps"
mkdir -p "$scratch/src" "$scratch/stamps" "$scratch/logs"
scratch=$(cd "$scratch" && pwd -P)
src=$scratch/src
log=$scratch/logs

# A copy of each source in the scratch folder (patched there), once.
fetch_source() { # NAME GIVEN_DIR REPO_URL
  local name=$1 given=$2 url=$3
  [ -f "$scratch/stamps/$name.copied" ] && return 0
  rm -rf "${src:?}/$name"
  if [ -n "$given" ]; then
    [ -d "$given" ] || { echo "integration_rosaria: $name: no folder $given" >&2; exit 2; }
    if [ "$(git -C "$given" rev-parse --is-bare-repository 2>/dev/null)" = true ]; then
      git clone -q "$given" "$src/$name"  # a bare repository: its HEAD
    else
      cp -a "$given" "$src/$name"  # a checkout as it is, local changes included
    fi
  elif [ $clone -eq 1 ]; then
    git clone -q --depth 1 "$url" "$src/$name"
  else
    echo "integration_rosaria: $name: no source folder given (and no --clone)" >&2
    exit 2
  fi
  touch "$scratch/stamps/$name.copied"
}

step() { echo "integration_rosaria: $*"; }

if [ $build -eq 1 ]; then
  command -v Xvfb >/dev/null || { echo "integration_rosaria: Xvfb is missing (apt-get install xvfb)" >&2; exit 2; }
  fetch_source AriaCoda "$aria" https://github.com/reedhedges/AriaCoda.git
  fetch_source rosaria "$rosaria" https://github.com/amor-ros-pkg/rosaria.git
  fetch_source AMRISim "$amrisim" https://github.com/reedhedges/AMRISim.git

  # 1. AriaCoda: the shared library RosAria links and the static one AMRISim links (same objects).
  if [ ! -f "$scratch/stamps/aria.built" ]; then
    step "building AriaCoda (log: $log/aria.log)"
    make -C "$src/AriaCoda" -j$jobs lib/libAria.so lib/libAria.a EXTRA_CXXFLAGS= > "$log/aria.log" 2>&1 ||
      { tail -30 "$log/aria.log"; exit 1; }
    touch "$scratch/stamps/aria.built"
  fi

  # 2. AMRISim and its Stage fork; Stage's gui.c divides by an `i` that is not declared there.
  if [ ! -f "$scratch/stamps/amrisim.built" ]; then
    sed -i 's|( (s/i) \* 0.20 )|( (s/r) * 0.20 )|' "$src/AMRISim/stage/src/gui.c"
    step "building AMRISim with its Stage (log: $log/amrisim.log)"
    # Stage's configure first and alone: its rule names three targets, which make -j runs twice
    (cd "$src/AMRISim" && export ARIA="$src/AriaCoda" AMRISIM_INCLUDE_ROS1=no &&
      make -j1 stageconf && make -j$jobs AMRISim) \
      > "$log/amrisim.log" 2>&1 || { tail -30 "$log/amrisim.log"; exit 1; }
    touch "$scratch/stamps/amrisim.built"
  fi

  # 3. RosAria as a catkin package in a scratch workspace overlaying this package's workspace.
  if [ ! -f "$PT_WS/devel/setup.bash" ] || [ ! -x "$PT_WS/devel/lib/pioneer_tracking/tracker_node" ]; then
    step "building this package (scripts/build.sh)"
    bash "$here/build.sh" > "$log/pioneer_tracking.log" 2>&1 || { tail -30 "$log/pioneer_tracking.log"; exit 1; }
  fi
  if [ ! -f "$scratch/stamps/rosaria.built" ]; then
    mkdir -p "$scratch/ws/src"
    rm -rf "$scratch/ws/src/rosaria"
    cp -a "$src/rosaria" "$scratch/ws/src/rosaria"
    ra=$scratch/ws/src/rosaria
    # boost::bind's global placeholders are not declared by the headers Debian 12's ROS includes
    sed -i -e 's/\([(,] *\)_1\b/\1boost::placeholders::_1/g' -e 's/\([(,] *\)_2\b/\1boost::placeholders::_2/g' \
      "$ra/RosAria.cpp" "$ra/LaserPublisher.cpp"
    # the simulated LMS200 has no start/end angles of its own, only a degrees choice
    perl -0pi -e 's|(  laserscan.angle_max = ArMath::degToRad\(laser->getEndDegrees\(\)\);\n)|$1  if (laserscan.angle_min == laserscan.angle_max && laser->canChooseDegrees()) {\n    laserscan.angle_min = ArMath::degToRad(-laser->getDegreesChoiceDouble() / 2.0);\n    laserscan.angle_max = ArMath::degToRad(laser->getDegreesChoiceDouble() / 2.0);\n  }\n|' \
      "$ra/LaserPublisher.cpp"
    grep -q getDegreesChoiceDouble "$ra/LaserPublisher.cpp" ||
      echo "integration_rosaria: warning: the laser angle patch did not apply (RosAria changed?)" >&2
    step "building RosAria (log: $log/rosaria.log)"
    (
      pt_source "$PT_WS/devel/setup.bash"
      cd "$scratch/ws"
      ARIA="$src/AriaCoda" catkin_make -DPYTHON_EXECUTABLE=/usr/bin/python3 -DCMAKE_BUILD_TYPE=Release -j$jobs
    ) > "$log/rosaria.log" 2>&1 || { tail -30 "$log/rosaria.log"; exit 1; }
    touch "$scratch/stamps/rosaria.built"
  fi
fi
[ $build_only -eq 1 ] && { step "built in $scratch"; exit 0; }

for f in "$src/AMRISim/AMRISim" "$scratch/ws/devel/setup.bash" "$src/AriaCoda/lib/libAria.so"; do
  [ -e "$f" ] || { echo "integration_rosaria: $f missing: build first (without --no-build)" >&2; exit 2; }
done
[ -z "$results" ] && results=$scratch/results/$(date -u +%Y%m%d-%H%M%S)
mkdir -p "$results"
pt_source "$scratch/ws/devel/setup.bash"
export LD_LIBRARY_PATH="$src/AriaCoda/lib${LD_LIBRARY_PATH:+:$LD_LIBRARY_PATH}"
export ARIA="$src/AriaCoda"  # ARIA's robot parameter files (params/p3dx-sh.p: the LMS200's mount)
args=(run --amrisim "$src/AMRISim" --results "$results" --after "$after"
  --bag2run "$PT_WS/devel/lib/pioneer_tracking/pioneer_tracking_bag2run")
for c in "${configs[@]}"; do args+=(--config "$c"); done
for s in "${sets[@]}"; do args+=(--set "$s"); done
[ -n "$overlay" ] && args+=(--overlay "$overlay")
[ -n "$junit" ] && args+=(--junit "$junit")
for s in $scenarios; do
  if [ -f "$s" ]; then args+=(--scenario "$(readlink -f "$s")"); else args+=(--scenario "$PT_ROOT/config/scenarios/$s.yaml"); fi
done
exec "${py[@]}" "${args[@]}"
