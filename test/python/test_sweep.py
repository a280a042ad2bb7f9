"""pytest for scripts/sweep.py: a small grid with one invalid value — the failing run is
reported with its one-line error, the others go on, the summary table is written."""
import csv
import os
import subprocess
import sys

import pytest

ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
RUNNER = os.path.join(os.environ.get("PT_WS", os.path.join(ROOT, ".ws")), "devel", "lib",
                      "pioneer_tracking", "pioneer_tracking_run")


@pytest.mark.skipif(not os.access(RUNNER, os.X_OK), reason="the runner is not built")
def test_failing_run_reported_and_others_go_on(tmp_path):
    p = subprocess.run([sys.executable, os.path.join(ROOT, "scripts", "sweep.py"),
                        "--scenario", os.path.join(ROOT, "config", "scenarios", "circle.yaml"),
                        "--grid", "controller.k_x=0.8,1.5", "--seeds", "2", "--jobs", "2",
                        "--out", str(tmp_path)],
                       stdout=subprocess.PIPE, stderr=subprocess.PIPE, universal_newlines=True)
    assert p.returncode == 1  # a run failed
    assert "FAILED" in p.stderr and "controller.k_x: 1.5 is out of range" in p.stderr
    assert "ETA" in p.stderr  # progress
    with open(tmp_path / "sweep.csv") as f:
        rows = list(csv.DictReader(f))
    assert len(rows) == 4
    good = [r for r in rows if not r["error"]]
    assert len(good) == 2 and all(r["reached"] == "True" for r in good)
    table = (tmp_path / "sweep.md").read_text()
    assert "controller.k_x=0.8" in table and "controller.k_x=1.5" in table
