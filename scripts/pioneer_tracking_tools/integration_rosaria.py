#!/usr/bin/env python3
"""Runs and metrics of the integration check (scripts/integration_rosaria.sh, docs/integration.md).

  integration_rosaria.py run --amrisim DIR --results DIR --bag2run EXE --scenario FILE...
                             [--config LABEL[:K=V,...]]... [--set K=V]... [--overlay FILE]
                             [--after S] [--junit FILE]
  integration_rosaria.py analyse BAG SCENARIO OUT_DIR --bag2run EXE [--after S]
  integration_rosaria.py junit-skipped FILE MESSAGE SCENARIO_NAME...
  integration_rosaria.py drive --until T      (inside a run: start the tracker, wait, stop it)

`run` needs the scratch workspace sourced (rosaria and this package on the ROS package path) and
AriaCoda's lib/ on LD_LIBRARY_PATH; the shell script does that. Per run (configuration x
scenario) it starts, each in its own process group: a ROS master on a free port, AMRISim under
Xvfb on a free port, `rosbag record`, and this package's robot.launch with RosAria
(with_rosaria:=true); it waits for the motors and the tracker, calls /tracker/start, records until
`after` seconds past the trajectory's end, stops everything it started, then analyses the bag.

The metrics (`analyse`): the tracking metrics come from pioneer_tracking_bag2run (the core's
TrackingMetrics, the same reach rule and maximum as the simulator's runner) with RosAria's
odometry as the ground truth; beside them the share of the trajectory's steps with a saturated
command, the motion after the trajectory's end (hunting), and the driver's behaviour: which
earlier command the odometry's twist equals (latency in samples), the set-point ramp rates, and
the quantisation of the reported velocities.
"""
import argparse
import bisect
import json
import math
import os
import signal
import socket
import subprocess
import sys
import time
from xml.sax.saxutils import escape, quoteattr

import yaml

from .runner import SCRIPTS
from .stats import median, percentile, rms

POSE = "/RosAria/pose"
CMD = "/RosAria/cmd_vel"
STATUS = "/tracker/status"
MOTORS = "/RosAria/motors_state"
SCAN = "/RosAria/sim_lms2xx_1_laserscan"
# After the trajectory's end: moving more than this (axle path) or faster than this, once the
# settle time has passed, is hunting the end point rather than stopping at it.
HUNT_SETTLE_S = 5.0
HUNT_PATH_M = 0.05
HUNT_SPEED = 0.05


# ----------------------------------------------------------------------------------------- utils
def free_port(start=None):
    """A TCP port nobody listens on (from `start` upwards, or one the kernel picks)."""
    if start is None:
        with socket.socket() as s:
            s.bind(("127.0.0.1", 0))
            return s.getsockname()[1]
    for port in range(start, start + 200):
        with socket.socket() as s:
            try:
                s.bind(("127.0.0.1", port))
                return port
            except OSError:
                continue
    raise RuntimeError("no free port from %d" % start)


def listening(port):
    """Whether something listens on TCP `port` (read from /proc: connecting would start an AMRISim
    session)."""
    for name in ("/proc/net/tcp", "/proc/net/tcp6"):
        try:
            with open(name) as f:
                next(f)
                for line in f:
                    fields = line.split()
                    if fields[3] == "0A" and int(fields[1].rsplit(":", 1)[1], 16) == port:
                        return True
        except OSError:
            pass
    return False


class Proc:
    """A process started in its own process group; stopped by that group's id only."""

    def __init__(self, name, cmd, log_dir, env=None, cwd=None):
        self.name = name
        self.log = open(os.path.join(log_dir, name + ".log"), "w")
        self.p = subprocess.Popen(cmd, stdout=self.log, stderr=subprocess.STDOUT, env=env, cwd=cwd,
                                  start_new_session=True)

    def alive(self):
        return self.p.poll() is None

    def stop(self, sig=signal.SIGINT, wait=15.0):
        if self.alive():
            for s in (sig, signal.SIGTERM, signal.SIGKILL):
                try:
                    os.killpg(self.p.pid, s)
                except ProcessLookupError:
                    break
                try:
                    self.p.wait(wait)
                    break
                except subprocess.TimeoutExpired:
                    continue
        self.log.close()


def wait_for(cond, timeout, what, procs=()):
    end = time.monotonic() + timeout
    while time.monotonic() < end:
        if cond():
            return
        for p in procs:
            if not p.alive():
                raise RuntimeError("%s exited while waiting for %s (see %s.log)" % (p.name, what, p.name))
        time.sleep(0.2)
    raise RuntimeError("timed out after %.0f s waiting for %s" % (timeout, what))


def load_scenario(path):
    with open(path) as f:
        return yaml.safe_load(f)


def trajectory_duration(sc):
    tr = sc.get("trajectory", {})
    if "duration" in tr:
        return float(tr["duration"])
    if tr.get("type") == "line":
        (x0, y0), (x1, y1) = tr["start"], tr["end"]
        return math.hypot(x1 - x0, y1 - y0) / float(tr["speed"])
    return float(sc.get("duration", 60.0))


def run_duration(sc):
    """How long the scenario runs in our simulator (its `duration`, else the trajectory's)."""
    return float(sc.get("duration", trajectory_duration(sc)))


def start_pose(sc):
    """AMRISim's --start (mm, mm, degrees): the axle pose whose controlled point is the scenario's
    robot.initial, so the map's obstacles lie where the scenario has them relative to the robot
    (the tracker anchors the trajectory at the robot's controlled point)."""
    robot = sc.get("robot") or {}
    ini = robot.get("initial") or {}
    a = float(robot.get("a", 0.2))
    psi = float(ini.get("psi", 0.0))
    x = float(ini.get("x", 0.0)) - a * math.cos(psi)
    y = float(ini.get("y", 0.0)) - a * math.sin(psi)
    return "%d,%d,%d" % (round(1000 * x), round(1000 * y), round(math.degrees(psi)))


def write_map(sc, path):
    """An ARIA map (mm) with the scenario's static obstacles as lines; moving ones are left out."""
    lines, skipped = [], []
    for ob in (sc.get("world") or {}).get("obstacles", []):
        if "path" in ob:
            skipped.append(ob.get("name", "?"))
            continue
        cx, cy = (1000.0 * v for v in ob["center"])
        if ob.get("type") == "box":
            hx, hy = (500.0 * v for v in ob["size"])
            yaw = float(ob.get("yaw", 0.0))
            c, s = math.cos(yaw), math.sin(yaw)
            pts = [(cx + c * x - s * y, cy + s * x + c * y)
                   for x, y in ((-hx, -hy), (hx, -hy), (hx, hy), (-hx, hy))]
        else:
            r = 1000.0 * float(ob["radius"])
            pts = [(cx + r * math.cos(2 * math.pi * i / 16), cy + r * math.sin(2 * math.pi * i / 16))
                   for i in range(16)]
        for i in range(len(pts)):
            (x0, y0), (x1, y1) = pts[i], pts[(i + 1) % len(pts)]
            lines.append((round(x0), round(y0), round(x1), round(y1)))
    if not lines:
        return None, skipped
    xs = [v for l in lines for v in (l[0], l[2])]
    ys = [v for l in lines for v in (l[1], l[3])]
    with open(path, "w") as f:
        f.write("2D-Map\n")
        f.write("MinPos: %d %d\nMaxPos: %d %d\n" % (min(xs) - 10000, min(ys) - 10000,
                                                     max(xs) + 5000, max(ys) + 5000))
        # AriaCoda refuses "NumPoints: 0" (not "one integer"): one point far behind the start,
        # outside the laser's field of view along the scenarios' paths
        far = (min(xs) - 10000, min(ys) - 10000)
        f.write("NumPoints: 1\n")
        f.write("LineMinPos: %d %d\nLineMaxPos: %d %d\n" % (min(xs), min(ys), max(xs), max(ys)))
        f.write("NumLines: %d\nLINES\n" % len(lines))
        for l in lines:
            f.write("%d %d %d %d\n" % l)
        f.write("DATA\n%d %d\n" % far)
    return path, skipped


# -------------------------------------------------------------------------------------- analysis
def read_bag(path):
    import rosbag
    pose, status, cmd, scans = [], [], [], []
    with rosbag.Bag(path) as bag:
        for topic, msg, t in bag.read_messages(topics=[POSE, STATUS, CMD, SCAN]):
            if topic == POSE:
                q = msg.pose.pose.orientation
                yaw = math.atan2(2 * (q.w * q.z + q.x * q.y), 1 - 2 * (q.y * q.y + q.z * q.z))
                pose.append((msg.header.stamp.to_nsec(), msg.pose.pose.position.x,
                             msg.pose.pose.position.y, yaw, msg.twist.twist.linear.x,
                             msg.twist.twist.angular.z))
            elif topic == STATUS:
                status.append(msg)
            elif topic == CMD:
                cmd.append((t.to_sec(), msg.linear.x, msg.angular.z))
            elif topic == SCAN and len(scans) < 3:
                scans.append(msg)
    return pose, status, cmd, scans


def pose_index(pose_ns, stamp_ns, tol_ns=50000):
    """The index of the odometry with this stamp (within tol_ns), or None. The tracker's status
    carries the odometry's stamp through a double in seconds: on wall-clock stamps (~1.8e9 s) that
    keeps about 0.24 µs, so the nanoseconds differ and an exact match would miss them."""
    i = bisect.bisect_left(pose_ns, stamp_ns - tol_ns)
    if i < len(pose_ns) and abs(pose_ns[i] - stamp_ns) <= tol_ns:
        return i
    return None


def bag2run(bag_path, scenario, out_dir, exe):
    """The core's metrics on the bag: its odometry renamed to the ground-truth topic bag2run
    reads."""
    import rosbag
    truth_bag = os.path.join(out_dir, "truth.bag")
    with rosbag.Bag(bag_path) as inp:
        msgs = list(inp.read_messages(topics=[POSE, STATUS]))
    pose_ns = [m.header.stamp.to_nsec() for topic, m, _ in msgs if topic == POSE]
    poses = [m for topic, m, _ in msgs if topic == POSE]
    with rosbag.Bag(truth_bag, "w") as out:
        for topic, msg, t in msgs:
            if topic == STATUS:
                # bag2run joins by the exact stamp: give the odometry the status's one
                i = pose_index(pose_ns, msg.header.stamp.to_nsec())
                if i is not None:
                    poses[i].header.stamp = msg.header.stamp
                out.write(topic, msg, t)
        for m in poses:
            out.write("/base_pose_ground_truth", m, m.header.stamp)
    proc = subprocess.run([exe, truth_bag, os.path.join(out_dir, "run"), "--scenario", scenario],
                          stdout=subprocess.PIPE, stderr=subprocess.STDOUT, universal_newlines=True)
    os.remove(truth_bag)
    if proc.returncode != 0:
        raise RuntimeError("bag2run failed: " + proc.stdout.strip())
    with open(os.path.join(out_dir, "run", "summary.json")) as f:
        return json.load(f), proc.stdout.strip()


def rate_stats(values):
    values = sorted(values)
    if not values:
        return None
    return {"n": len(values), "median": median(values), "p90": percentile(values, 0.9),
            "max": values[-1]}


def driver_facts(pose, status):
    """What RosAria + the robot do to the commands, from the odometry's twist and the commands
    (each status carries the stamp of the odometry it answered and the command sent)."""
    pose_ns = [p[0] for p in pose]
    cmd_at = {}  # pose index -> (u, omega) commanded in answer to that odometry
    for s in status:
        i = pose_index(pose_ns, s.header.stamp.to_nsec())
        if i is not None and s.mode == "tracking":  # (a stopped robot's zeros match any n)
            cmd_at[i] = (s.u_cmd, s.omega_cmd)
    facts = {"samples": len(pose), "commanded_samples": len(cmd_at)}
    if len(cmd_at) < 20:
        return facts
    dts = [(pose[i][0] - pose[i - 1][0]) * 1e-9 for i in range(1, len(pose))]
    facts["odometry_period_s"] = rate_stats(dts)
    # missed cycles of ARIA's 100 ms loop while tracking (a loaded machine): each one shows
    # as an error spike of the run
    facts["odometry_gaps_over_150ms_while_tracking"] = sum(
        1 for i in range(1, len(pose)) if i - 1 in cmd_at and dts[i - 1] > 0.15)
    lat = {}
    for n in range(0, 7):
        for axis, k, tol in (("u", 0, 0.0015), ("omega", 1, math.radians(1.5))):
            diffs = [pose[i][4 + k] - cmd_at[i - n][k] for i in range(n, len(pose)) if i - n in cmd_at]
            if not diffs:
                continue
            rms_d = rms(diffs)
            equal = sum(abs(d) <= tol for d in diffs) / len(diffs)
            # only where that command differed from the one before it: a command held for
            # several samples (a stop, a saturation) equals the twist at every n
            moved = [abs(pose[i][4 + k] - cmd_at[i - n][k]) <= tol for i in range(n + 1, len(pose))
                     if i - n in cmd_at and i - n - 1 in cmd_at
                     and abs(cmd_at[i - n][k] - cmd_at[i - n - 1][k]) > tol]
            lat.setdefault(str(n), {})[axis] = {
                "rms": rms_d, "equal_share": equal,
                "equal_share_where_changed": sum(moved) / len(moved) if moved else 0.0}
    facts["twist_vs_command_n_samples_earlier"] = lat
    # the n at which the twist most often equals a new command exactly (to the protocol's units):
    # where the ramp limits it, no n makes them equal, so the RMS alone would favour a longer n
    best = max(lat, key=lambda n: (lat[n]["u"]["equal_share_where_changed"]
                                   + lat[n]["omega"]["equal_share_where_changed"],
                                   -lat[n]["u"]["rms"]))
    facts["latency_samples"] = int(best)
    n = int(best)
    # Set-point ramps: the change of the twist from one odometry to the next where the twist did
    # not reach the command of n samples earlier (the ramp limited it), per second.
    ramps = {"u_up": [], "u_down": [], "omega": []}
    for i in range(1, len(pose)):
        if i - n not in cmd_at:
            continue
        dt = (pose[i][0] - pose[i - 1][0]) * 1e-9
        if dt <= 0.05 or dt > 0.2:
            continue
        du, dw = pose[i][4] - pose[i - 1][4], pose[i][5] - pose[i - 1][5]
        if abs(pose[i][4] - cmd_at[i - n][0]) > 0.003:
            ramps["u_up" if abs(pose[i][4]) > abs(pose[i - 1][4]) else "u_down"].append(abs(du) / dt)
        if abs(pose[i][5] - cmd_at[i - n][1]) > math.radians(2):
            ramps["omega"].append(abs(dw) / dt)
    facts["ramp_rate_when_limited"] = {k: rate_stats(v) for k, v in ramps.items()}
    # Is the delay in the actuation or a stale twist? The speed from the odometry's own position
    # change over each interval against the twist m samples later (m = 0: the twist is as current
    # as the pose, and the delay lies between the command and the motion).
    vpos = {}
    for k in range(1, len(pose)):
        dt = (pose[k][0] - pose[k - 1][0]) * 1e-9
        if k in cmd_at and dt > 0:
            th = 0.5 * (pose[k][3] + pose[k - 1][3])
            vpos[k] = ((pose[k][1] - pose[k - 1][1]) * math.cos(th)
                       + (pose[k][2] - pose[k - 1][2]) * math.sin(th)) / dt
    pos_twist = {}
    for mm in range(-3, 4):
        d = sorted(abs(v - pose[k + mm][4]) for k, v in vpos.items() if 0 <= k + mm < len(pose))
        if d:
            pos_twist[str(mm)] = {"median_abs": median(d),
                                  "within_10mm_s": sum(x < 0.01 for x in d) / len(d)}
    facts["position_speed_vs_twist_m_samples_later"] = pos_twist
    if pos_twist:
        facts["twist_lags_pose_samples"] = int(min(pos_twist, key=lambda m: pos_twist[m]["median_abs"]))
    # Quantisation of the reported velocities: mm/s and degrees per second.
    us = [p[4] * 1000.0 for p in pose]
    ws = [math.degrees(p[5]) for p in pose]
    facts["twist_u_whole_mm_per_s_share"] = sum(abs(v - round(v)) < 1e-6 for v in us) / len(us)
    facts["twist_u_half_mm_per_s_share"] = sum(abs(2 * v - round(2 * v)) < 1e-6 for v in us) / len(us)
    facts["twist_omega_whole_deg_per_s_share"] = sum(abs(v - round(v)) < 1e-4 for v in ws) / len(ws)
    nz = sorted({round(abs(v), 6) for v in ws if abs(v) > 1e-9})
    facts["twist_omega_smallest_nonzero_deg_per_s"] = nz[0] if nz else None
    steps = sorted({round(abs(b - a), 6) for a, b in zip(ws, ws[1:]) if abs(b - a) > 1e-9})
    facts["twist_omega_smallest_step_deg_per_s"] = steps[0] if steps else None
    # Does the robot follow the command rounded to the protocol's units (mm/s, deg/s)?
    rounded = {"raw": [0.0, 0.0], "rounded": [0.0, 0.0]}
    cnt = 0
    for i in range(n, len(pose)):
        if i - n not in cmd_at:
            continue
        u, w = cmd_at[i - n]
        if abs(pose[i][4] - u) > 0.01 or abs(pose[i][5] - w) > math.radians(3):
            continue  # ramp-limited: says nothing about rounding
        cnt += 1
        rounded["raw"][0] += (pose[i][4] - u) ** 2
        rounded["raw"][1] += (math.degrees(pose[i][5] - w)) ** 2
        rounded["rounded"][0] += (pose[i][4] - round(u * 1000.0) / 1000.0) ** 2
        rounded["rounded"][1] += (math.degrees(pose[i][5]) - round(math.degrees(w))) ** 2
    if cnt:
        facts["follows_command_rms"] = {
            k: {"u_mm_s": 1000.0 * math.sqrt(v[0] / cnt), "omega_deg_s": math.sqrt(v[1] / cnt)}
            for k, v in rounded.items()}
    return facts


def write_identify_log(pose, run, path):
    """Per tracking step the odometry's twist and the command sent in answer to it: the input of
    `pioneer_tracking_identify identify.csv --latency 3` (the driver's latency in samples)."""
    pose_ns = [p[0] for p in pose]
    with open(path, "w") as f:
        f.write("t,u,omega,u_c,omega_c\n")
        for s in run:
            i = pose_index(pose_ns, s.header.stamp.to_nsec())
            if s.mode == "tracking" and i is not None:
                f.write("%.4f,%.6g,%.6g,%.6g,%.6g\n" % (s.t_trajectory, pose[i][4], pose[i][5],
                                                       s.u_cmd, s.omega_cmd))


def analyse(bag_path, scenario_path, out_dir, exe, after):
    os.makedirs(out_dir, exist_ok=True)
    sc = load_scenario(scenario_path)
    t_end = trajectory_duration(sc)
    # hunting is judged from HUNT_SETTLE_S after the scenario's own run time (a line with a box
    # gives the detour time beyond the trajectory's end) to the end of the recording
    t_hunt = run_duration(sc) + HUNT_SETTLE_S
    pose, status, cmd, scans = read_bag(bag_path)
    summary, line = bag2run(bag_path, scenario_path, out_dir, exe)
    run = [s for s in status if s.mode != "waiting"]
    write_identify_log(pose, run, os.path.join(out_dir, "identify.csv"))
    during = [s for s in run if s.t_trajectory <= t_end]
    sat = sum(s.saturated for s in during) / len(during) if during else None
    # After the end: the axle's path and speed from the odometry, on the trajectory's clock (the
    # statuses' t_trajectory stops at the finish; the odometry goes on).
    t0 = run[0].header.stamp.to_nsec() - int(run[0].t_trajectory * 1e9) if run else 0
    post = [p for p in pose if (p[0] - t0) * 1e-9 >= t_hunt]
    post_path = sum(math.hypot(b[1] - a[1], b[2] - a[2]) for a, b in zip(post, post[1:]))
    post_speed = max((abs(p[4]) for p in post), default=0.0)
    post_cmd = max((abs(s.u_cmd) for s in run
                    if (s.header.stamp.to_nsec() - t0) * 1e-9 >= t_hunt), default=0.0)
    last_t = (pose[-1][0] - t0) * 1e-9 if pose and run else 0.0
    modes = {}
    for s in run:
        modes[s.mode] = modes.get(s.mode, 0) + 1
    finished_at = next((s.t_trajectory for s in run if s.mode == "finished"), None)
    faults = sorted({s.fault for s in run if s.fault})
    # Where the robot ended, from the trajectory's end point as the tracker had it (anchored at
    # the robot: the scenario's own coordinates are not the odometry's).
    a = float((sc.get("robot") or {}).get("a", 0.2))
    tracking = [s for s in run if s.mode == "tracking"]
    to_end = None
    if tracking and pose:
        ref = tracking[-1].reference
        x, y, yaw = pose[-1][1:4]
        to_end = math.hypot(x + a * math.cos(yaw) - ref.x, y + a * math.sin(yaw) - ref.y)
    m = {
        "scenario": sc.get("name"),
        "bag": os.path.abspath(bag_path),
        "truth": "RosAria odometry of AMRISim with --no-error (the simulated robot's true motion)",
        "reached": summary.get("reached"),
        "reach_time_s": summary.get("reach_time_s"),
        "max_error_m": summary.get("max_error_m"),
        "rms_error_m": summary.get("rms_error_m"),
        "final_error_m": summary.get("final_error_m"),
        "final_distance_to_end_m": to_end,
        "cover_distance_m": summary.get("cover_distance_m"),
        "avoidances": summary.get("avoidances"),
        "saturated_share": sat,
        "trajectory_end_s": t_end,
        "recorded_until_s": last_t,
        "after_end_window_s": [t_hunt, last_t],
        "after_end_path_m": post_path,
        "after_end_max_speed": post_speed,
        "after_end_max_u_cmd": post_cmd,
        "finished_at_s": finished_at,
        "modes": modes,
        "faults": faults,
        "theta_in_use": list(tracking[0].theta) if tracking else None,
        "hunts": bool(post) and (post_path > HUNT_PATH_M or post_speed > HUNT_SPEED),
        "after_end_observed": len(post) >= 20,
        "bag2run": line,
        "driver": driver_facts(pose, status),
    }
    if scans:
        s0 = scans[0]
        m["laser"] = {"angle_min": s0.angle_min, "angle_max": s0.angle_max,
                      "angle_increment": s0.angle_increment, "ranges": len(s0.ranges),
                      "frame_id": s0.header.frame_id, "range_max": s0.range_max}
    with open(os.path.join(out_dir, "metrics.json"), "w") as f:
        json.dump(m, f, indent=2, sort_keys=True)
    return m


def fmt_mm(v):
    return "—" if v is None else "%.1f" % (1000.0 * v)


def one_line(label, m):
    d = m["driver"]
    if m["reached"]:
        track = "reached at %.1f s, max %s mm, RMS %s mm" % (m["reach_time_s"], fmt_mm(m["max_error_m"]),
                                                          fmt_mm(m["rms_error_m"]))
    else:
        track = "never reached (final error %s mm)" % fmt_mm(m["final_error_m"])
    sat = "—" if m["saturated_share"] is None else "%.0f %%" % (100 * m["saturated_share"])
    return ("%s / %s: %s; saturated %s; after the end %.2f m, max %.2f m/s%s; latency %s samples"
            % (label, m["scenario"], track, sat, m["after_end_path_m"], m["after_end_max_speed"],
               " (HUNTS)" if m["hunts"] else "", d.get("latency_samples", "?")))


# ------------------------------------------------------------------------------------------ runs
def one_run(args, label, overrides, scenario_path, out_dir):
    os.makedirs(out_dir, exist_ok=True)
    sc = load_scenario(scenario_path)
    t_end = trajectory_duration(sc)
    until = max(t_end, run_duration(sc)) + args.after
    env = dict(os.environ)
    env["ROS_HOSTNAME"] = "localhost"
    env.pop("ROS_IP", None)
    master = free_port()
    env["ROS_MASTER_URI"] = "http://localhost:%d" % master
    env["AMRISIM"] = args.amrisim
    robot_port = free_port(8101)
    mapfile, skipped = write_map(sc, os.path.join(out_dir, "world.map"))
    procs = []
    info = {"label": label, "overrides": overrides, "overlay": args.overlay, "scenario": scenario_path,
            "amrisim_port": robot_port, "ros_master": env["ROS_MASTER_URI"],
            "map": mapfile, "obstacles_left_out": skipped}
    try:
        core = Proc("roscore", ["roscore", "-p", str(master)], out_dir, env)
        procs.append(core)
        import rosgraph
        wait_for(lambda: rosgraph.is_master_online(env["ROS_MASTER_URI"]), 30, "the ROS master", [core])
        amr = ["xvfb-run", "-a", "-s", "-screen 0 640x480x24 -nolisten tcp",
               os.path.join(args.amrisim, "AMRISim"), "--no-gui", "-r", "p3dx:robot1", "--no-error",
               "-p", str(robot_port), "--bind-to-address", "127.0.0.1", "--no-network-discovery",
               "--no-crash-debug", "--no-crash-restart", "--start", start_pose(sc)]
        amr += ["--map", mapfile] if mapfile else ["--nomap"]
        sim = Proc("amrisim", amr, out_dir, env, cwd=out_dir)
        procs.append(sim)
        wait_for(lambda: listening(robot_port), 60, "AMRISim on port %d" % robot_port, [sim])
        subprocess.run(["rosparam", "set", "/RosAria/publish_aria_lasers", "true"], env=env, check=True)
        bag = os.path.join(out_dir, "run.bag")
        rec = Proc("rosbag", ["rosbag", "record", "-O", bag, POSE, CMD, STATUS, MOTORS, SCAN, "/rosout"],
                   out_dir, env)
        procs.append(rec)
        ov = "[%s]" % ",".join("'%s'" % o for o in overrides)
        launch = ["roslaunch", "--wait", "pioneer_tracking", "robot.launch", "with_rosaria:=true",
                  "port:=localhost:%d" % robot_port, "scenario_file:=" + scenario_path,
                  "scan_topic:=RosAria/sim_lms2xx_1_laserscan", "laser_frame:=laser_frame",
                  "overrides:=" + ov, "auto_start:=false"]
        if args.overlay:
            launch.append("overlay:=" + args.overlay)
        info["roslaunch"] = launch
        rl = Proc("roslaunch", launch, out_dir, env)
        procs.append(rl)
        drive = [sys.executable, os.path.join(SCRIPTS, "integration_rosaria.py"), "drive", "--until",
                 str(until)]
        info["drive"] = drive
        dr = Proc("drive", drive, out_dir, env)
        procs.append(dr)
        start = time.monotonic()
        wait_for(lambda: not dr.alive(), until + 240, "the run", [rl, sim])
        info["wall_s"] = time.monotonic() - start
        if dr.p.returncode != 0:
            with open(os.path.join(out_dir, "drive.log")) as f:
                raise RuntimeError("the run did not complete: " + f.read().strip()[-500:])
    finally:
        # the recorder first (its bag is closed before the rest stops), the master last
        for name in ("drive", "rosbag", "roslaunch", "amrisim", "roscore"):
            for p in procs:
                if p.name == name:
                    p.stop()
        with open(os.path.join(out_dir, "run.json"), "w") as f:
            json.dump(info, f, indent=2)
    m = analyse(os.path.join(out_dir, "run.bag"), scenario_path, out_dir, args.bag2run, args.after)
    m["label"] = label
    m["overrides"] = overrides
    m["overlay"] = args.overlay
    with open(os.path.join(out_dir, "metrics.json"), "w") as f:
        json.dump(m, f, indent=2, sort_keys=True)
    return m


def cmd_drive(args):
    """Wait for RosAria's motors, the tracker and a scan; start the tracker; wait until the
    trajectory's time reaches `until`; stop the tracker. Runs in the run's ROS environment."""
    import rospy
    from pioneer_tracking.msg import TrackerStatus
    from sensor_msgs.msg import LaserScan
    from std_msgs.msg import Bool
    from std_srvs.srv import Empty
    rospy.init_node("integration_drive", anonymous=True, disable_signals=True)
    st = {"motors": False, "status": False, "scan": False, "t": -1.0}

    def on_status(s):
        st["status"] = True
        if s.mode != "waiting":
            # the trajectory's time stops at the finish: from then on the odometry's stamps
            t = s.header.stamp.to_sec()
            st.setdefault("t0", t - s.t_trajectory)
            st["t"] = max(s.t_trajectory, t - st["t0"])

    subs = [rospy.Subscriber(MOTORS, Bool, lambda m: st.update(motors=m.data)),
            rospy.Subscriber(STATUS, TrackerStatus, on_status),
            rospy.Subscriber(SCAN, LaserScan, lambda m: st.update(scan=st["scan"] or len(m.ranges) > 0))]
    wait_for(lambda: st["motors"], 90, "RosAria's motors to be enabled")
    wait_for(lambda: st["status"], 60, "the tracker's status")
    wait_for(lambda: st["scan"], 30, "a laser scan")
    rospy.wait_for_service("/tracker/start", 30)
    rospy.ServiceProxy("/tracker/start", Empty)()
    print("started", flush=True)
    wait_for(lambda: st["t"] >= 0.0, 30, "the trajectory to start")
    wait_for(lambda: st["t"] >= args.until, args.until + 120, "trajectory time %.1f s" % args.until)
    rospy.ServiceProxy("/tracker/stop", Empty)()
    print("done at trajectory time %.1f s" % st["t"], flush=True)
    for s in subs:
        s.unregister()
    return 0


def parse_config(text, sets):
    label, _, kv = text.partition(":")
    overrides = [o for o in kv.split(",") if o] + list(sets)
    return label, overrides


def write_junit(path, cases):
    os.makedirs(os.path.dirname(os.path.abspath(path)), exist_ok=True)
    with open(path, "w") as f:
        f.write('<?xml version="1.0" encoding="UTF-8"?>\n')
        f.write('<testsuite name="IntegrationRosAria" tests="%d" failures="%d" skipped="%d">\n'
                % (len(cases), sum(c[1] == "failed" for c in cases), sum(c[1] == "skipped" for c in cases)))
        for name, st, msg in cases:
            body = ""
            if st == "failed":
                body = "<failure message=%s>%s</failure>" % (quoteattr(msg[:200]), escape(msg))
            elif st == "skipped":
                body = "<skipped message=%s/>" % quoteattr(msg)
            f.write('  <testcase classname="IntegrationRosAria" name=%s>%s</testcase>\n'
                    % (quoteattr(name), body))
        f.write("</testsuite>\n")


def cmd_run(args):
    results = os.path.abspath(args.results)
    os.makedirs(results, exist_ok=True)
    configs = [parse_config(c, args.set) for c in (args.config or ["shipped"])]
    rows, cases = [], []
    for ci, (label, overrides) in enumerate(configs):
        for scenario in args.scenario:
            name = os.path.splitext(os.path.basename(scenario))[0]
            out = os.path.join(results, label, name)
            try:
                m = one_run(args, label, overrides, scenario, out)
                print(one_line(label, m), flush=True)
                rows.append(m)
                ok = m["reached"] and not m["hunts"] and m["after_end_observed"]
                msg = one_line(label, m)
            except Exception as exc:  # one run failing does not stop the others
                print("%s / %s: FAILED: %s" % (label, name, exc), flush=True)
                rows.append({"label": label, "scenario": name, "error": str(exc)})
                ok, msg = False, "run failed: %s (logs in %s)" % (exc, out)
            if ci == 0:
                cases.append((name, "passed" if ok else "failed", msg))
    with open(os.path.join(results, "summary.json"), "w") as f:
        json.dump(rows, f, indent=2, sort_keys=True)
    with open(os.path.join(results, "summary.md"), "w") as f:
        f.write("| configuration | scenario | reached | max [mm] | RMS [mm] | saturated | after the end: path [m] / max speed [m/s] | hunts | latency [samples] |\n")
        f.write("|---|---|---|---|---|---|---|---|---|\n")
        for m in rows:
            if "error" in m:
                f.write("| %s | %s | run failed: %s |||||||\n" % (m["label"], m["scenario"], m["error"]))
                continue
            sat = "—" if m["saturated_share"] is None else "%.0f %%" % (100 * m["saturated_share"])
            f.write("| %s | %s | %s | %s | %s | %s | %.2f / %.2f | %s | %s |\n" % (
                m["label"], m["scenario"], "yes" if m["reached"] else "no", fmt_mm(m["max_error_m"]),
                fmt_mm(m["rms_error_m"]), sat, m["after_end_path_m"], m["after_end_max_speed"],
                "yes" if m["hunts"] else "no", m["driver"].get("latency_samples", "?")))
    print("integration_rosaria: results in %s (summary.md, summary.json)" % results)
    if args.junit:
        write_junit(args.junit, cases)
    return 0 if all(c[1] == "passed" for c in cases) else 1


def main(argv):
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    sub = ap.add_subparsers(dest="cmd", required=True)
    r = sub.add_parser("run")
    r.add_argument("--amrisim", required=True)
    r.add_argument("--results", required=True)
    r.add_argument("--bag2run", required=True)
    r.add_argument("--scenario", action="append", required=True)
    r.add_argument("--config", action="append")
    r.add_argument("--set", action="append", default=[])
    r.add_argument("--overlay", default="")
    r.add_argument("--after", type=float, default=20.0)
    r.add_argument("--junit")
    a = sub.add_parser("analyse")
    a.add_argument("bag")
    a.add_argument("scenario")
    a.add_argument("out")
    a.add_argument("--bag2run", required=True)
    a.add_argument("--after", type=float, default=20.0)
    d = sub.add_parser("drive")
    d.add_argument("--until", type=float, required=True)
    j = sub.add_parser("junit-skipped")
    j.add_argument("file")
    j.add_argument("message")
    j.add_argument("names", nargs="+")
    args = ap.parse_args(argv)
    if args.cmd == "run":
        return cmd_run(args)
    if args.cmd == "drive":
        try:
            return cmd_drive(args)
        except Exception as exc:
            print("drive: %s" % exc, flush=True)
            return 1
    if args.cmd == "analyse":
        m = analyse(args.bag, args.scenario, args.out, args.bag2run, args.after)
        print(one_line("bag", m))
        print(json.dumps(m["driver"], indent=2))
        return 0
    write_junit(args.file, [(n, "skipped", args.message) for n in args.names])
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
