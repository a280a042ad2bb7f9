"""The offline identifier (pioneer_tracking_identify): recovers the loaded robot's theta from the
committed synthetic excitation log, writes a tracker overlay, refuses to trust a log that does not
excite the model, and fails bad input with one line."""
import os
import subprocess

import pytest
import yaml

ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
WS = os.environ.get("PT_WS", os.path.join(ROOT, ".ws"))
BIN = os.path.join(WS, "devel", "lib", "pioneer_tracking", "pioneer_tracking_identify")
LOADED = {"theta1": 0.5338, "theta2": 0.2168, "theta4": 0.9560, "theta6": 1.0590}

pytestmark = pytest.mark.skipif(not os.access(BIN, os.X_OK), reason="not built")


def run(*args):
    return subprocess.run([BIN] + list(args), stdout=subprocess.PIPE, stderr=subprocess.PIPE,
                          universal_newlines=True, timeout=60)


def test_recovers_the_loaded_theta(tmp_path):
    out = tmp_path / "theta.yaml"
    p = run(os.path.join(ROOT, "test", "data", "identify_loaded.csv"), "--out", str(out))
    assert p.returncode == 0, p.stderr
    assert "trusted" in p.stdout
    theta = yaml.safe_load(out.read_text())["controller"]["model"]
    for k, v in LOADED.items():
        assert abs(theta[k] - v) <= 0.10 * abs(v), (k, theta[k], v)
    assert set(theta) == {"theta%d" % i for i in range(1, 7)}


def test_constant_speed_is_not_trusted(tmp_path):
    log = tmp_path / "straight.csv"
    rows = ["t,u_meas,omega_meas,u_applied,omega_applied"]
    for k in range(300):
        rows.append("%.1f,0.3,0,0.3,0" % (0.1 * k))
    log.write_text("\n".join(rows) + "\n")
    out = tmp_path / "t.yaml"
    p = run(str(log), "--out", str(out))
    assert p.returncode == 3, p.stdout + p.stderr
    assert "NOT trusted" in p.stdout
    # No estimate passed off as one: the prior is neither printed as theta nor written.
    assert "theta1" not in p.stdout and "+-" not in p.stdout
    assert not out.exists()


def test_latency_with_applied_columns_is_an_error(tmp_path):
    log = os.path.join(ROOT, "test", "data", "identify_loaded.csv")
    with open(log) as f:
        assert "u_applied" in next(line for line in f if not line.startswith("#"))
    out = tmp_path / "theta.yaml"
    p = run(log, "--latency", "2", "--out", str(out))
    assert p.returncode == 2 and "--latency" in p.stderr and p.stderr.count("\n") <= 2, p.stderr
    assert not out.exists()


def test_bad_input_is_one_line(tmp_path):
    p = run(str(tmp_path / "missing.csv"))
    assert p.returncode == 2 and p.stderr.startswith("pioneer_tracking_identify: ")
    bad = tmp_path / "bad.csv"
    bad.write_text("t,x\n0,1\n")
    p = run(str(bad))
    assert p.returncode == 2 and "needs columns" in p.stderr


def test_latency_auto_reads_theta_and_latency(tmp_path):
    # calibrate_node's log of the simulated plant of config/scenarios/calibrate_fast.yaml (theta1 =
    # theta2 = 0.1 s, 3 samples of latency, lab noise; the commands sent, u_c / omega_c): the
    # latency and theta come out as the plant's, in the calibration file's form.
    out = tmp_path / "calibration.yaml"
    p = run(os.path.join(ROOT, "test", "data", "calibrate_fast.csv"), "--latency", "auto",
            "--out", str(out))
    assert p.returncode == 0, p.stdout + p.stderr
    assert "latency 3 samples (clear" in p.stdout and "trusted" in p.stdout, p.stdout
    cal = yaml.safe_load(out.read_text())
    assert abs(cal["controller"]["latency"] - 0.3) < 1e-9
    assert cal["calibration"]["latency_samples"] == 3 and cal["calibration"]["trusted"]
    for k in ("theta1", "theta2"):
        assert abs(cal["controller"]["model"][k] - 0.1) <= 0.08 * 0.1, cal["controller"]["model"]
    # Told a wrong latency, the identification says what it found with it (not the truth).
    p = run(os.path.join(ROOT, "test", "data", "calibrate_fast.csv"), "--latency", "0",
            "--out", str(tmp_path / "wrong.yaml"))
    assert "shifted by 0 samples" in p.stdout or "NOT trusted" in p.stdout, p.stdout


def test_latency_auto_without_excitation_is_not_trusted(tmp_path):
    log = tmp_path / "straight.csv"
    rows = ["t,u_meas,omega_meas,u_c,omega_c"]
    for k in range(600):
        rows.append("%.1f,0.3,0,0.3,0" % (0.1 * k))
    log.write_text("\n".join(rows) + "\n")
    out = tmp_path / "c.yaml"
    p = run(str(log), "--latency", "auto", "--out", str(out))
    assert p.returncode == 3, p.stdout + p.stderr
    assert "NOT trusted" in p.stdout and "excitation too small" in p.stdout, p.stdout
    assert not out.exists()
