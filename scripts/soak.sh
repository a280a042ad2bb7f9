#!/usr/bin/env bash
# The soak test: simulator_node + tracker_node (sim.launch) in the office world with
# its three walking people, lockstep pace on sim time, for SIM_SECONDS (default 7200 = 2 h):
#   bash scripts/soak.sh [--asan] [SIM_SECONDS]
# The office loop (config/trajectories/office.csv, 69.6 s, closed) is repeated end to end for the
# whole run (scripts/soak.py scenario: a generated copy of config/scenarios/office.yaml), so the
# robot keeps tracking and meets the people at ever other phases; the run ends when the
# simulator's `duration` does. Measured (scripts/soak.py monitor, report): collisions (robot at
# fault by the simulator's rule, closing speed > 0.05 m/s), VmRSS of both nodes every 10 sim s
# (start / after warm-up / end / max, and the slope after 10 min), the tracker's status messages
# per sim second against 10 Hz (min / median per minute), wall time. Figures: .soak/LABEL/
# report.json, and the block `soak:LABEL` in docs/soak.md.
# --asan: a separate workspace (PT_WS=.ws-asan) with -fsanitize=address -fno-omit-frame-pointer
# (RelWithDebInfo); ASAN_OPTIONS make any report (leaks at exit too) end the node and write
# .soak/asan/asan.PID, which fails the soak. Lockstep waits for every command, so the slowdown
# changes the wall time only, not what is simulated.
# Exit status: 0 when the run covered SIM_SECONDS with no robot-at-fault collision, no sanitizer
# report and a control rate of 10 Hz in every full minute; 1 otherwise.
set -euo pipefail
here=$(cd "$(dirname "$(readlink -f "${BASH_SOURCE[0]}")")" && pwd -P)
asan=0
if [ "${1:-}" = "--asan" ]; then asan=1; shift; fi
sim_seconds=${1:-7200}
case "$sim_seconds" in '' | *[!0-9]*) echo "usage: soak.sh [--asan] [SIM_SECONDS]" >&2; exit 2 ;; esac
root=$(cd "$here/.." && pwd -P)
label=normal
if [ $asan -eq 1 ]; then
  label=asan
  export PT_WS=${PT_WS:-$root/.ws-asan}
fi
source "$here/env.sh"
out=$root/.soak/$label
rm -rf "$out"
mkdir -p "$out/ros"

# Build (only what the soak runs).
targets=(simulator_node tracker_node pioneer_tracking_generate_messages)
if [ $asan -eq 1 ]; then
  bash "$here/build.sh" -DCMAKE_BUILD_TYPE=RelWithDebInfo \
    "-DCMAKE_CXX_FLAGS=-fsanitize=address -fno-omit-frame-pointer" \
    -DCMAKE_EXE_LINKER_FLAGS=-fsanitize=address -DCMAKE_SHARED_LINKER_FLAGS=-fsanitize=address \
    -DCATKIN_ENABLE_TESTING=OFF "${targets[@]}" > "$out/build.log" 2>&1 ||
    { tail -30 "$out/build.log"; exit 1; }
  # halt_on_error: the first report ends the node (the simulator is required: the run ends);
  # leaks are checked when the nodes exit.
  export ASAN_OPTIONS="halt_on_error=1:abort_on_error=1:detect_leaks=1:log_path=$out/asan:strict_string_checks=1:detect_stack_use_after_return=1"
  export LSAN_OPTIONS="suppressions=$here/soak_lsan.supp:print_suppressions=0"
else
  bash "$here/build.sh" "${targets[@]}" > "$out/build.log" 2>&1 || { tail -30 "$out/build.log"; exit 1; }
fi
pt_source "$PT_WS/devel/setup.bash"

scenario=$(/usr/bin/python3 "$here/soak.py" scenario "$out" "$sim_seconds")
# A master of its own (other runs may use 11311), logs in the run's directory.
port=$((11400 + RANDOM % 500))
export ROS_MASTER_URI=http://localhost:$port ROS_HOME=$out/ros ROS_LOG_DIR=$out/ros
echo "soak.sh: $label, $sim_seconds sim s, master $ROS_MASTER_URI, output $out"
start=$(date +%s.%N)
set +e
# No results_dir: the simulator would keep the ground truth of the whole run in memory for
# truth.csv (about 80 B per step), which is growth by design, not what the soak looks for.
roslaunch -p "$port" pioneer_tracking sim.launch scenario_file:="$scenario" duration:="$sim_seconds" \
  "wait_for:=[collisions]" > "$out/roslaunch.log" 2>&1 &
launch_pid=$!
until rosnode list > /dev/null 2>&1; do
  kill -0 $launch_pid 2> /dev/null || break
  sleep 0.2
done
# The recorder subscribes to collisions, for which the simulator holds t = 0.
rosbag record -O "$out/soak.bag" /tracker/status /diagnostics /collisions __name:=soak_recorder \
  > "$out/record.log" 2>&1 &
record_pid=$!
/usr/bin/python3 "$here/soak.py" monitor "$out" __name:=soak_monitor > "$out/monitor.log" 2>&1 &
monitor_pid=$!
wait $launch_pid
launch_rc=$?
end=$(date +%s.%N)
kill -INT $monitor_pid $record_pid 2> /dev/null
wait $monitor_pid $record_pid
set -e
# rosbag renames soak.bag.active only once its writer has flushed, after the wrapper exited
for _ in $(seq 100); do [ -f "$out/soak.bag" ] && break; sleep 0.1; done
[ -f "$out/soak.bag" ] || { echo "soak.sh: no bag (see $out/record.log)" >&2; exit 1; }
lockstep_warnings=$(grep -c "lockstep: no command" "$out/roslaunch.log" || true)

reports=$(find "$out" -maxdepth 1 -name 'asan.*' | wc -l)
/usr/bin/python3 - "$out" "$start" "$end" "$asan" "$reports" "$launch_rc" "$sim_seconds" \
  "$lockstep_warnings" << 'EOF'
import json, sys
out, start, end, asan, reports, rc, want, lw = sys.argv[1:]
json.dump({"wall_seconds": float(end) - float(start), "asan": asan == "1",
           "asan_reports": int(reports), "roslaunch_status": int(rc),
           "sim_seconds_asked": float(want), "lockstep_warnings": int(lw)},
          open(out + "/meta.json", "w"))
EOF
/usr/bin/python3 "$here/soak.py" report "$out" --label "$label" --md "$root/docs/soak.md"
if [ "$reports" -ne 0 ]; then
  echo "soak.sh: AddressSanitizer reports:" >&2
  head -40 "$out"/asan.* >&2
fi
/usr/bin/python3 - "$out/report.json" "$sim_seconds" "$reports" << 'EOF'
import json, sys
r = json.load(open(sys.argv[1]))
problems = []
if r["sim_seconds"] < float(sys.argv[2]) - 1:
    problems.append("ran %d of %s sim s" % (r["sim_seconds"], sys.argv[2]))
if r["collisions_at_fault"]:
    problems.append("%d robot-at-fault collisions" % r["collisions_at_fault"])
if int(sys.argv[3]):
    problems.append("%s sanitizer reports" % sys.argv[3])
for key in ("cmd_rate", "odom_rate"):
    rt = r[key + "_hz_per_minute"]
    # windows between 1 Hz counter samples: +-1 message in 60 s is +-0.017 Hz
    if not rt["minutes"] or rt["min"] < 9.95 or rt["max"] > 10.05 or \
            abs(r[key + "_overall_hz"] - 10.0) > 0.01:
        problems.append("%s per minute %s..%s Hz" % (key, rt["min"], rt["max"]))
if r["lockstep_timeouts_logged"]:
    problems.append("%d lockstep timeouts" % r["lockstep_timeouts_logged"])
print("soak.sh: " + ("FAILED: " + "; ".join(problems) if problems else "passed"))
sys.exit(1 if problems else 0)
EOF
