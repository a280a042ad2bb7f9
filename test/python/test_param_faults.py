"""Parameter faults (docs/faults.md): tracker_node refuses to start, with one clear
line naming the parameter, its value and what is allowed — for a wrong type (nh.param would fall
back silently), NaN, zero or negative where a positive is needed, a value out of its range, min >
max, a zero rate, a scenario file that is not there, a trajectory without its type, a calibration file that cannot
be used (a missing one is no error: the tracker starts and says so). Each case starts
the real node against a private roscore (loopback)."""
import os
import subprocess
import time

import pytest

import ros_refusal

ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
WS = os.environ.get("PT_WS", os.path.join(ROOT, ".ws"))
NODE = os.path.join(WS, "devel", "lib", "pioneer_tracking", "tracker_node")

CASES = [  # (id, {private parameter: YAML value}, words the one line must contain)
    ("wrong_type", {"controller/k_x": "fast"}, ["/tracker/controller/k_x", "fast", "wrong type"]),
    ("nan", {"controller/k_x": ".nan"}, ["/tracker/controller/k_x", "nan", "(0, 1)"]),
    ("zero_period", {"controller/period": "0.0"}, ["/tracker/controller/period", "0", "(0, 1]"]),
    ("negative_u_max", {"controller/u_max": "-0.5"}, ["/tracker/controller/u_max", "-0.5"]),
    ("out_of_range", {"controller/k_x": "1.5"}, ["/tracker/controller/k_x", "1.5", "(0, 1)"]),
    ("zero_rate", {"timer_rate": "0.0"}, ["/tracker/timer_rate", "0", "> 0"]),
    ("min_greater_than_max", {"avoidance/d": "1.5", "avoidance/D": "1.0"},
     ["/tracker/avoidance/D", "1", "d = 1.5"]),
    # No parameter is required (each has a default; the trajectory too): what can be missing is a
    # file a parameter names, or a required key of a map parameter.
    ("missing_scenario_file", {"scenario": "/nonexistent/scenario.yaml"},
     ["/tracker/scenario", "/nonexistent/scenario.yaml", "cannot open"]),
    ("trajectory_without_type", {"trajectory": "{radius: 1.0}"},
     ["/tracker/trajectory", "trajectory.type: missing", "circle, eight"]),
    # A calibration file that exists but cannot be used (a missing one is no error, below).
    ("bad_calibration_file",
     {"calibration": os.path.join(ROOT, "test", "data", "calibration_bad.yaml")},
     ["/tracker/calibration", "calibration_bad.yaml", "controller.model.theta1", "-0.1"]),
]


@pytest.fixture(scope="module")
def master():
    env, core = ros_refusal.private_master()
    yield env
    ros_refusal.stop_master(core)


@pytest.mark.skipif(not os.path.exists(NODE), reason="tracker_node is not built")
@pytest.mark.parametrize("case,params,words", CASES, ids=[c[0] for c in CASES])
def test_refuses_to_start_with_one_clear_line(master, case, params, words):
    ros_refusal.assert_refuses_with_one_line(master, NODE, "tracker", params, words)


def start_and_read(master, params, wanted, limit=30):
    """Starts tracker_node with `params`, reads its output until a line holds `wanted`."""
    subprocess.run(["rosparam", "delete", "/tracker"], env=master, stdout=subprocess.DEVNULL,
                   stderr=subprocess.DEVNULL)
    for name, value in params.items():
        subprocess.run(["rosparam", "set", "/tracker/" + name, value], env=master, check=True)
    p = subprocess.Popen([NODE, "__name:=tracker"], env=master, stdout=subprocess.PIPE,
                         stderr=subprocess.STDOUT, universal_newlines=True)
    seen = []
    try:
        deadline = time.time() + limit
        while time.time() < deadline:
            line = p.stdout.readline()
            if not line:
                break
            seen.append(line)
            if wanted in line:
                break
    finally:
        p.terminate()
        p.wait(timeout=20)
    return seen


@pytest.mark.skipif(not os.path.exists(NODE), reason="tracker_node is not built")
def test_a_missing_calibration_file_is_no_error(master):
    wanted = "no calibration file at /nonexistent/calibration.yaml"
    seen = start_and_read(master, {"calibration": "/nonexistent/calibration.yaml"}, wanted)
    assert any(wanted in l for l in seen), seen
    assert not any("FATAL" in l for l in seen), seen


@pytest.mark.skipif(not os.path.exists(NODE), reason="tracker_node is not built")
def test_a_calibration_file_applies_without_a_scenario(master):
    # No scenario: the ~controller/* parameters' theta (nominal) and latency (0) are replaced by
    # the file's, and the start-up lines say so.
    path = os.path.join(ROOT, "test", "data", "calibration_good.yaml")
    seen = start_and_read(master, {"calibration": path}, "tracker: calibration from")
    line = [l for l in seen if "tracker: calibration from " + path in l]
    assert line and "theta1 0.09912" in line[0] and "latency 0.3 s (3 samples)" in line[0], seen
    assert any("theta 0.09912 0.09973" in l and "(the calibration's)" in l for l in seen), seen
