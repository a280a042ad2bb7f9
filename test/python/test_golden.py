"""Golden runs: the headless runner's outputs, byte for byte.

Every scenario file under config/scenarios, under the `ideal` and `lab` profiles, at seeds 1 and 2,
is run and the sha256 of its log.csv and summary.json compared with test/data/golden_runs.sha256.
A refactoring must leave every hash as it is; a change of behaviour changes the file in a commit
that says why:

    /usr/bin/python3 test/python/test_golden.py --update

(timing.json holds wall-clock times and is not compared.)"""
import argparse
import hashlib
import os
import subprocess
import sys
import tempfile

ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
RUNNER = os.path.join(os.environ.get("PT_WS", os.path.join(ROOT, ".ws")), "devel", "lib",
                      "pioneer_tracking", "pioneer_tracking_run")
GOLDEN = os.path.join(ROOT, "test", "data", "golden_runs.sha256")
PROFILES = ("ideal", "lab")
SEEDS = (1, 2)
FILES = ("log.csv", "summary.json")


def scenarios():
    """Every scenario file, as a path relative to the repository (the runner writes it into the
    summary as given)."""
    found = []
    base = os.path.join(ROOT, "config", "scenarios")
    for d, _, names in os.walk(base):
        for n in names:
            if n.endswith(".yaml"):
                found.append(os.path.relpath(os.path.join(d, n), ROOT))
    return sorted(found)


def cases():
    return [(s, p, seed) for s in scenarios() for p in PROFILES for seed in SEEDS]


def case_key(scenario, profile, seed, name):
    return "%s/%s/%d/%s" % (scenario, profile, seed, name)


def run_all(runner=RUNNER):
    """key -> sha256 for every case and file; raises with the runner's message on a failed run."""
    hashes = {}
    with tempfile.TemporaryDirectory() as tmp:
        for i, (scenario, profile, seed) in enumerate(cases()):
            out = os.path.join(tmp, str(i))
            cmd = [runner, scenario, "--profile", profile, "--seed", str(seed), "--out", out,
                   "--quiet"]
            p = subprocess.run(cmd, cwd=ROOT, stdout=subprocess.PIPE, stderr=subprocess.PIPE,
                               universal_newlines=True)
            if p.returncode != 0:
                raise RuntimeError("%s: %s" % (" ".join(cmd), p.stderr.strip()))
            for name in FILES:
                with open(os.path.join(out, name), "rb") as f:
                    hashes[case_key(scenario, profile, seed, name)] = hashlib.sha256(
                        f.read()).hexdigest()
    return hashes


def read_golden(path=GOLDEN):
    golden = {}
    with open(path) as f:
        for line in f:
            line = line.strip()
            if line and not line.startswith("#"):
                digest, key = line.split(None, 1)
                golden[key] = digest
    return golden


def write_golden(hashes, path=GOLDEN):
    with open(path, "w") as f:
        f.write("# sha256 of the runner's outputs (test/python/test_golden.py --update)\n")
        for key in sorted(hashes):
            f.write("%s  %s\n" % (hashes[key], key))


def test_golden_file_covers_every_scenario():
    """A new scenario file (or a removed one) changes the golden file too."""
    expected = {case_key(s, p, seed, n) for s, p, seed in cases() for n in FILES}
    assert set(read_golden()) == expected


def test_runner_outputs_are_byte_identical():
    assert os.access(RUNNER, os.X_OK), "the runner is not built: " + RUNNER
    golden = read_golden()
    hashes = run_all()
    changed = sorted(k for k in hashes if golden.get(k) != hashes[k])
    assert not changed, "%d of %d outputs changed, first: %s" % (len(changed), len(hashes),
                                                                  ", ".join(changed[:8]))


if __name__ == "__main__":
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--update", action="store_true", help="rewrite test/data/golden_runs.sha256")
    ap.add_argument("--runner", default=RUNNER)
    args = ap.parse_args()
    result = run_all(args.runner)
    if args.update:
        write_golden(result)
        print("%d hashes written to %s" % (len(result), os.path.relpath(GOLDEN, ROOT)))
    else:
        old = read_golden()
        diff = sorted(k for k in set(result) | set(old) if old.get(k) != result.get(k))
        print("\n".join(diff) or "all %d outputs as in the golden file" % len(result))
        sys.exit(1 if diff else 0)
