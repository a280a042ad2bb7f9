"""simulator_node's results (results_dir) are the runner's files: truth.csv has the columns and
number formatting of pioneer_tracking_run's log.csv and summary.json its keys, written by the same
code. In lockstep the ROS loop (simulator_node + tracker_node, sim.launch) and the runner on the
same scenario, profile and seed give the same samples at the same instants, the same path within
what the messages' float conversions leave (micrometres), and the same summary."""
import csv
import json
import math
import os
import socket
import subprocess

import pytest

ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
WS = os.environ.get("PT_WS", os.path.join(ROOT, ".ws"))
LIB = os.path.join(WS, "devel", "lib", "pioneer_tracking")
RUNNER = os.path.join(LIB, "pioneer_tracking_run")
NEEDED = [os.path.join(LIB, n) for n in ("simulator_node", "tracker_node", "pioneer_tracking_run")]
SCENARIO = os.path.join(ROOT, "config", "scenarios", "circle.yaml")


def free_port():
    s = socket.socket()
    s.bind(("127.0.0.1", 0))
    port = s.getsockname()[1]
    s.close()
    return port


def rows(path):
    with open(path, newline="") as f:
        return list(csv.DictReader(f))


@pytest.mark.skipif(not all(os.access(n, os.X_OK) for n in NEEDED), reason="nodes not built")
def test_the_ros_loops_results_are_the_runners_files(tmp_path):
    port = free_port()
    env = dict(os.environ, ROS_MASTER_URI="http://localhost:%d" % port, ROS_HOSTNAME="localhost")
    env.pop("ROS_IP", None)
    setup = os.path.join(WS, "devel", "setup.bash")
    ros = tmp_path / "ros"
    cmd = ("set +u; source '%s'; exec roslaunch -p %d pioneer_tracking sim.launch scenario:=circle "
           "profile:=lab seed:=1 results_dir:='%s'" % (setup, port, ros))
    p = subprocess.run(["bash", "-c", cmd], env=env, stdout=subprocess.PIPE,
                       stderr=subprocess.STDOUT, universal_newlines=True, timeout=240)
    assert (ros / "summary.json").exists(), p.stdout[-3000:]
    runner = tmp_path / "runner"
    subprocess.run([RUNNER, SCENARIO, "--profile", "lab", "--seed", "1", "--out", str(runner),
                    "--quiet"], check=True, timeout=120)

    with open(ros / "truth.csv") as a, open(runner / "log.csv") as b:
        assert a.readline() == b.readline()  # the runner's header
    got, want = rows(ros / "truth.csv"), rows(runner / "log.csv")
    assert len(got) == len(want)
    worst = 0.0
    for g, w in zip(got, want):
        assert g["t"] == w["t"] and g["x_ref"][:8] == w["x_ref"][:8]
        assert g["valid"] == "1" and g["counted"] == w["counted"], g["t"]
        worst = max(worst, math.hypot(float(g["x"]) - float(w["x"]), float(g["y"]) - float(w["y"])))
    assert worst < 1e-4, worst

    with open(ros / "summary.json") as a, open(runner / "summary.json") as b:
        s, r = json.load(a), json.load(b)
    assert list(s) == list(r)  # the same keys in the same order
    for key in ("scenario", "profile", "seed", "reached", "reach_time_s", "samples"):
        assert s[key] == r[key], key
    for key in ("max_error_m", "rms_error_m", "cover_distance_m"):
        assert abs(s[key] - r[key]) < 1e-4, key
