"""pioneer_tracking_bag2run joins each /tracker/status to the ground truth nearest in stamp
within half a control period: a bag whose truth and status stamps differ (a wall-time recording,
a driver that stamps on arrival) gives the same run as one stamped alike by the simulator."""
import os
import random
import subprocess

import pytest

ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
BAG2RUN = os.path.join(os.environ.get("PT_WS", os.path.join(ROOT, ".ws")), "devel", "lib",
                       "pioneer_tracking", "pioneer_tracking_bag2run")
BAG = os.path.join(ROOT, "test", "data", "circle_run.bag")  # sim.launch record:=true, 12 s
SCENARIO = os.path.join(ROOT, "config", "scenarios", "circle.yaml")

rosbag = pytest.importorskip("rosbag")
rospy = pytest.importorskip("rospy")


def shifted_bag(path, offset, shifted="/base_pose_ground_truth"):
    """A copy of BAG with every stamp of topic `shifted` moved by offset(k) >= 0 seconds (k: its
    index)."""
    with rosbag.Bag(BAG) as src, rosbag.Bag(path, "w") as dst:
        k = 0
        for topic, msg, t in src.read_messages(topics=["/base_pose_ground_truth",
                                                       "/tracker/status", "/collisions"]):
            if topic == shifted:
                msg.header.stamp = msg.header.stamp + rospy.Duration.from_sec(offset(k))
                k += 1
            dst.write(topic, msg, t)


def bag2run(bag, out):
    return subprocess.run([BAG2RUN, bag, str(out), "--scenario", SCENARIO],
                          stdout=subprocess.PIPE, stderr=subprocess.PIPE,
                          universal_newlines=True, timeout=60)


def read(path):
    with open(path) as f:
        return f.read()


@pytest.mark.skipif(not os.access(BAG2RUN, os.X_OK), reason="bag2run is not built")
def test_stamps_apart_by_less_than_half_a_period_join_as_if_equal(tmp_path):
    exact = tmp_path / "exact"
    p = bag2run(BAG, exact)
    assert p.returncode == 0, p.stderr
    rows = read(exact / "log.csv").count("\n")
    assert rows > 100  # 12 s at 10 Hz, from the tracker's start
    rng = random.Random(1)
    for name, offset, shifted in (
            ("truth_late", lambda k: 0.03, "/base_pose_ground_truth"),
            ("truth_early", lambda k: 0.045, "/tracker/status"),
            ("truth_jitter", lambda k: rng.uniform(0.0, 0.045), "/base_pose_ground_truth"),
            ("status_jitter", lambda k: rng.uniform(0.0, 0.045), "/tracker/status")):
        bag = str(tmp_path / (name + ".bag"))
        shifted_bag(bag, offset, shifted)
        out = tmp_path / name
        p = bag2run(bag, out)
        assert p.returncode == 0, name + ": " + p.stderr
        # the same samples with the same truth: the log is the exact join's, byte for byte
        assert read(out / "log.csv") == read(exact / "log.csv"), name


@pytest.mark.skipif(not os.access(BAG2RUN, os.X_OK), reason="bag2run is not built")
def test_the_nearest_truth_is_joined_not_the_first_within_reach(tmp_path):
    exact = tmp_path / "exact"
    assert bag2run(BAG, exact).returncode == 0
    # 60 ms late: each status is nearer (40 ms) to the truth recorded one period before it
    bag = str(tmp_path / "late.bag")
    shifted_bag(bag, lambda k: 0.06)
    out = tmp_path / "late"
    p = bag2run(bag, out)
    assert p.returncode == 0, p.stderr
    a, b = read(exact / "log.csv").splitlines(), read(out / "log.csv").splitlines()
    # the first status (t = 0) has no truth within 50 ms: one row fewer
    assert a[0] == b[0] and len(b) == len(a) - 1
    # each later status met the truth recorded one period before it (40 ms from it): row k has
    # row k's truth (x, y: columns 2, 3) of the exact join, and row k + 1's time
    col = lambda row, c: row.split(",")[c]
    for k in range(1, len(b)):
        assert col(b[k], 1) == col(a[k], 1) and col(b[k], 2) == col(a[k], 2), k
        assert col(b[k], 0) == col(a[k + 1], 0), k
