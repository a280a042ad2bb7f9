"""Parameter faults of simulator_node: a bad value of any parameter of its table stops the node
with one FATAL line naming the parameter, the value given and what is allowed (a wrong type too:
nh.param would fall back silently). Each case starts the real node against a private roscore
(loopback), the URDF set as a launch file would."""
import os
import subprocess

import pytest

import ros_refusal

ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
WS = os.environ.get("PT_WS", os.path.join(ROOT, ".ws"))
NODE = os.path.join(WS, "devel", "lib", "pioneer_tracking", "simulator_node")
URDF = os.path.join(ROOT, "urdf", "pioneer3dx.urdf")

CASES = [  # (id, {private parameter: YAML value}, words the one line must contain)
    ("pace", {"pace": "slow"}, ["/sim/pace", "'slow'", "realtime, factor, fast, lockstep"]),
    ("zero_rate_factor", {"rate_factor": "0.0"}, ["/sim/rate_factor", "= 0", "> 0"]),
    ("nan_lockstep_timeout", {"lockstep_timeout": ".nan"}, ["/sim/lockstep_timeout", "nan", "> 0"]),
    ("duration", {"duration": "-2.0"}, ["/sim/duration", "-2", ">= 0, or -1"]),
    ("profile", {"profile": "noisy"}, ["/sim/profile", "'noisy'", "ideal, lab"]),
    ("plant", {"plant": "heavy"}, ["/sim/plant", "'heavy'", "nominal, laser, loaded"]),
    ("preset", {"scenario_preset": "fast"}, ["/sim/scenario_preset", "'fast'", "paper, default"]),
    ("wrong_type", {"rate_factor": "fast"}, ["/sim/rate_factor", "fast", "wrong type"]),
    ("wait_for", {"wait_for": "[scna]"}, ["/sim/wait_for", "'scna'", "RosAria/pose"]),
    ("robots_not_a_list", {"robots": "robot_0"}, ["/sim/robots", "list of robot namespaces"]),
    ("robot_name", {"robots": "['0robot']"}, ["/sim/robots", "'0robot'", "one segment"]),
    ("initial_pose", {"initial_pose": "[1.0, 2.0]"}, ["/sim/initial_pose", "3 numbers"]),
    ("missing_scenario_file", {"scenario": "/nonexistent/scenario.yaml"},
     ["/nonexistent/scenario.yaml", "cannot open"]),
]


@pytest.fixture(scope="module")
def master():
    env, core = ros_refusal.private_master()
    subprocess.run(["rosparam", "set", "-t", URDF, "/robot_description"], env=env, check=True)
    yield env
    ros_refusal.stop_master(core)


@pytest.mark.skipif(not os.path.exists(NODE), reason="simulator_node is not built")
@pytest.mark.parametrize("case,params,words", CASES, ids=[c[0] for c in CASES])
def test_refuses_to_start_with_one_clear_line(master, case, params, words):
    ros_refusal.assert_refuses_with_one_line(master, NODE, "sim", params, words)
