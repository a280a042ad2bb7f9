"""Parameter faults of simulator_node: a bad value of any parameter of its table stops the node
with one FATAL line naming the parameter, the value given and what is allowed (a wrong type too:
nh.param would fall back silently). Each case starts the real node against a private roscore
(loopback), the URDF set as a launch file would."""
import os
import socket
import subprocess
import time

import pytest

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
    s = socket.socket()
    s.bind(("127.0.0.1", 0))
    port = s.getsockname()[1]
    s.close()
    env = dict(os.environ, ROS_MASTER_URI="http://localhost:%d" % port, ROS_HOSTNAME="localhost")
    env.pop("ROS_IP", None)
    core = subprocess.Popen(["roscore", "-p", str(port)], env=env, stdout=subprocess.DEVNULL,
                            stderr=subprocess.DEVNULL)
    for _ in range(100):
        if subprocess.run(["rosparam", "list"], env=env, stdout=subprocess.DEVNULL,
                          stderr=subprocess.DEVNULL).returncode == 0:
            break
        time.sleep(0.1)
    subprocess.run(["rosparam", "set", "-t", URDF, "/robot_description"], env=env, check=True)
    yield env
    core.terminate()
    core.wait(timeout=20)


@pytest.mark.skipif(not os.path.exists(NODE), reason="simulator_node is not built")
@pytest.mark.parametrize("case,params,words", CASES, ids=[c[0] for c in CASES])
def test_refuses_to_start_with_one_clear_line(master, case, params, words):
    subprocess.run(["rosparam", "delete", "/sim"], env=master, stdout=subprocess.DEVNULL,
                   stderr=subprocess.DEVNULL)
    for name, value in params.items():
        subprocess.run(["rosparam", "set", "/sim/" + name, value], env=master, check=True)
    p = subprocess.run([NODE, "__name:=sim"], env=master, stdout=subprocess.PIPE,
                       stderr=subprocess.STDOUT, universal_newlines=True, timeout=30)
    assert p.returncode != 0, "started despite %s:\n%s" % (params, p.stdout[-2000:])
    lines = [l for l in p.stdout.splitlines() if all(w in l for w in words)]
    assert lines, "no line naming %s in:\n%s" % (words, p.stdout[-2000:])
    fatal = [l for l in p.stdout.splitlines() if "FATAL" in l]
    assert len(fatal) == 1, "not one line: %s" % fatal
