"""pytest for scripts/pt_results.py (pioneer_tracking_tools.pt_results) on small committed run logs (test/data/run_*)."""
import json
import os
import re
import shutil
import subprocess
import sys

import pytest

from pioneer_tracking_tools import pt_results

ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
SCRIPT = os.path.join(ROOT, "scripts", "pt_results.py")


def run(args):
    return subprocess.run([sys.executable, SCRIPT] + args, stdout=subprocess.PIPE,
                          stderr=subprocess.PIPE, universal_newlines=True)


@pytest.fixture
def run_copy(tmp_path):
    def copy(name):
        dst = tmp_path / name
        shutil.copytree(os.path.join(ROOT, "test", "data", name), dst)
        return str(dst)
    return copy


def test_files_appear_and_are_pictures(run_copy):
    d = run_copy("run_small")
    p = run([d])
    assert p.returncode == 0, p.stderr
    for name in ("path.png", "velocities.png", "error.png", "report.html"):
        path = os.path.join(d, name)
        assert os.path.getsize(path) > 5000, name
    with open(os.path.join(d, "path.png"), "rb") as f:
        assert f.read(8) == b"\x89PNG\r\n\x1a\n"
    assert p.stdout.strip().endswith("report.html")


def test_report_metrics_equal_the_summary(run_copy):
    d = run_copy("run_small")
    assert run([d]).returncode == 0
    with open(os.path.join(d, "summary.json")) as f:
        s = json.load(f)
    with open(os.path.join(d, "report.html")) as f:
        page = f.read()
    row = lambda label: re.search(r"<th>%s</th><td>([^<]*)</td>" % re.escape(label), page).group(1)
    assert row("max error after reaching").startswith("%.1f mm" % (1000 * s["max_error_m"]))
    assert row("RMS error after reaching") == "%.1f mm" % (1000 * s["rms_error_m"])
    assert row("reached the path") == "yes, at %.1f s" % s["reach_time_s"]
    assert row("path length") == "%.2f m" % s["path_length_m"]
    assert row("collisions").startswith("%d " % s["collisions"])
    assert "data:image/png;base64," in page  # self-contained


def test_never_reached_says_so_instead_of_a_bogus_max(run_copy):
    d = run_copy("run_never")
    assert run([d]).returncode == 0
    with open(os.path.join(d, "report.html")) as f:
        page = f.read()
    assert "never reached the path" in page
    assert "max error after reaching" not in page


def test_missing_and_truncated_inputs_give_one_line(tmp_path, run_copy):
    p = run([str(tmp_path / "nothing")])
    assert p.returncode == 2
    assert p.stderr.count("\n") == 1 and "Traceback" not in p.stderr
    d = run_copy("run_small")
    with open(os.path.join(d, "log.csv")) as f:
        lines = f.readlines()
    with open(os.path.join(d, "log.csv"), "w") as f:
        f.writelines(lines[:20])
        f.write(lines[20][:15])  # a row cut in the middle
    p = run([d])
    assert p.returncode == 2
    assert "truncated row" in p.stderr and p.stderr.count("\n") == 1
    os.remove(os.path.join(d, "summary.json"))
    p = run([d])
    assert p.returncode == 2 and "missing summary.json" in p.stderr


def test_metrics_rows_without_reaching():
    rows = dict(pt_results.metrics_rows({"reached": False, "final_error_m": 0.1}))
    assert rows["reached the path"].startswith("NO")
    assert "max error after reaching" not in rows


def test_rviz_dump_goes_into_the_report(run_copy):
    d = run_copy("run_small")
    png = os.path.join(ROOT, "docs", "images", "eight_rviz.png")
    assert run([d, "--rviz", png]).returncode == 0
    with open(os.path.join(d, "report.html")) as f:
        page = f.read()
    assert "<h2>RViz (headless)</h2>" in page
    assert page.count("data:image/png;base64,") == 4
    p = run([d, "--rviz", "/nonexistent.png"])
    assert p.returncode == 2 and "no such RViz snapshot" in p.stderr


BAG2RUN = os.path.join(os.environ.get("PT_WS", os.path.join(ROOT, ".ws")), "devel", "lib",
                       "pioneer_tracking", "pioneer_tracking_bag2run")


@pytest.mark.skipif(not os.access(BAG2RUN, os.X_OK), reason="bag2run is not built")
def test_plots_and_report_from_a_bag(tmp_path):
    bag = os.path.join(ROOT, "test", "data", "circle_run.bag")  # sim.launch record:=true, 12 s
    out = tmp_path / "from_bag"
    p = run([bag, "--scenario", os.path.join(ROOT, "config", "scenarios", "circle.yaml"),
             "--out", str(out)])
    assert p.returncode == 0, p.stderr
    with open(out / "summary.json") as f:
        s = json.load(f)
    assert s["reached"] and s["max_error_m"] < 0.015  # the paper's circle, ideal: ≈ 11.8 mm
    for name in ("path.png", "velocities.png", "error.png", "report.html"):
        assert (out / name).stat().st_size > 5000
    p = run([str(tmp_path / "missing.bag")])
    assert p.returncode == 2 and p.stderr.count("\n") == 1
