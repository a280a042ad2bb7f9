"""What the parameter-fault tests share: a private roscore on loopback, and the check that a node
given bad private parameters refuses to start with exactly one FATAL line naming the problem."""
import os
import socket
import subprocess
import time


def private_master():
    """Starts roscore on a free loopback port; yields the environment that reaches it (a pytest
    fixture body), then stops it."""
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
    return env, core


def stop_master(core):
    core.terminate()
    core.wait(timeout=20)


def assert_refuses_with_one_line(env, node, name, params, words):
    """Sets `params` (YAML values, as a launch file would: .nan is a float) under /NAME, starts
    NODE as NAME, and asserts it exits non-zero with one FATAL line and a line holding `words`."""
    subprocess.run(["rosparam", "delete", "/" + name], env=env, stdout=subprocess.DEVNULL,
                   stderr=subprocess.DEVNULL)
    for key, value in params.items():
        subprocess.run(["rosparam", "set", "/%s/%s" % (name, key), value], env=env, check=True)
    p = subprocess.run([node, "__name:=" + name], env=env, stdout=subprocess.PIPE,
                       stderr=subprocess.STDOUT, universal_newlines=True, timeout=30)
    assert p.returncode != 0, "started despite %s:\n%s" % (params, p.stdout[-2000:])
    lines = [l for l in p.stdout.splitlines() if all(w in l for w in words)]
    assert lines, "no line naming %s in:\n%s" % (words, p.stdout[-2000:])
    fatal = [l for l in p.stdout.splitlines() if "FATAL" in l]
    assert len(fatal) == 1, "not one line: %s" % fatal
