"""The seeded episode generator (scripts/episodes.py): a small run works end to end, is
deterministic for a seed, and its episodes respect the avoidability rules it promises."""
import csv
import os
import subprocess

import pytest
import yaml

ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
WS = os.environ.get("PT_WS", os.path.join(ROOT, ".ws"))
RUNNER = os.path.join(WS, "devel", "lib", "pioneer_tracking", "pioneer_tracking_run")


def run(out, n=6, seed=5):
    return subprocess.run(["/usr/bin/python3", os.path.join(ROOT, "scripts", "episodes.py"),
                           "--episodes", str(n), "--seed", str(seed), "--out", str(out),
                           "--no-readme", "--runner", RUNNER],
                          stdout=subprocess.PIPE, stderr=subprocess.PIPE,
                          universal_newlines=True, timeout=300)


@pytest.mark.skipif(not os.access(RUNNER, os.X_OK), reason="the runner is not built")
def test_small_run_is_complete_and_deterministic(tmp_path):
    p = run(tmp_path / "a")
    assert p.returncode == 0, p.stderr
    with open(tmp_path / "a" / "episodes.csv") as f:
        rows = list(csv.DictReader(f))
    assert len(rows) == 6
    for r in rows:
        assert int(r["collisions"]) == int(r["at_fault"]) + int(r["hit_not_at_fault"])
        assert r["world"] in ("line", "corridor")
    assert "| all | 6 |" in (tmp_path / "a" / "episodes.md").read_text()
    p = run(tmp_path / "b")
    assert p.returncode == 0, p.stderr
    assert (tmp_path / "a" / "episodes.csv").read_text() == \
        (tmp_path / "b" / "episodes.csv").read_text()


@pytest.mark.skipif(not os.access(RUNNER, os.X_OK), reason="the runner is not built")
def test_episodes_are_avoidable_by_construction(tmp_path):
    p = run(tmp_path, n=20, seed=9)
    assert p.returncode == 0, p.stderr
    for i in range(20):
        with open(tmp_path / "scenarios" / ("episode_%03d.yaml" % i)) as f:
            sc = yaml.safe_load(f)
        mover = [o for o in sc["world"]["obstacles"] if "path" in o][0]
        # A3: at most 80 % of u_max
        assert mover["path"]["speed"] <= 0.8 * sc["robot"]["u_max"] + 1e-9


def test_bad_count_is_refused():
    p = run("/tmp/never", n=0)
    assert p.returncode == 2 and "must be >= 1" in p.stderr


def test_oncoming_and_doorway_episodes_are_as_promised():
    """The families of people walking at the robot and of doorways: their parameters lie in the
    documented ranges, and the scenario text says what the parameters say."""
    from pioneer_tracking_tools import episodes
    for i in range(40):
        name, world, text, prm = episodes.oncoming_episode(i, 4)
        sc = yaml.safe_load(text)
        person = [o for o in sc["world"]["obstacles"] if o["name"] == "person"][0]
        assert 0.3 <= person["path"]["speed"] <= 0.6
        assert 0.2 <= person["radius"] <= 0.25
        (x0, y0), (x1, y1) = person["path"]["points"]
        assert y0 == y1 and abs(y0) <= 0.25 and x1 < x0  # along the corridor, at the robot
        assert x0 - person["path"]["speed"] * prm["meet_x"] / prm["u_ref"] == \
            pytest.approx(prm["meet_x"], abs=0.02)  # meets the robot at its nominal arrival
        walls = sorted(o["points"][0][1] for o in sc["world"]["obstacles"] if o["type"] == "segment")
        assert 1.8 - 1e-3 <= walls[1] - walls[0] <= 2.6 + 1e-3
        assert abs(0.5 * (walls[0] + walls[1])) <= 0.2 + 1e-3
        room = max(walls[1] - (y0 + person["radius"]), (y0 - person["radius"]) - walls[0])
        assert prm["room"] == int(room >= episodes.ONCOMING_ROOM - 1e-3)
        name, world, text, prm = episodes.doorway_episode(i, 4)
        sc = yaml.safe_load(text)
        right, left = [o["points"] for o in sc["world"]["obstacles"]]
        lo, hi = right[1][1], left[0][1]
        assert 0.9 - 1e-3 <= hi - lo <= 1.2 + 1e-3
        mid = 0.5 * (lo + hi)
        assert 0.1 - 1e-3 <= abs(mid) <= 0.35 + 1e-3  # not centred on the reference (y = 0) ...
        assert lo < 0.0 < hi  # ... which still passes through the gap
