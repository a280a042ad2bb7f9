"""The headless runner as the tools call it: the repository's paths, the runner's default path,
one runner call, and many of them in parallel with progress."""
import concurrent.futures as cf
import os
import subprocess
import sys

SCRIPTS = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))  # scripts/
ROOT = os.path.dirname(SCRIPTS)  # the repository (the package)
DEFAULT_RUNNER = os.path.join(os.environ.get("PT_WS", os.path.join(ROOT, ".ws")), "devel", "lib",
                              "pioneer_tracking", "pioneer_tracking_run")


def scenario_path(name):
    """config/scenarios/NAME.yaml"""
    return os.path.join(ROOT, "config", "scenarios", name + ".yaml")


class RunnerError(RuntimeError):
    """A runner call that failed: the message is the command and the runner's stderr; `line` is
    the runner's last line on stderr (its one-line refusal), or the exit status."""

    def __init__(self, cmd, returncode, stderr):
        super().__init__("%s: %s" % (" ".join(cmd), stderr.strip()))
        self.returncode = returncode
        self.line = (stderr.strip().splitlines() or ["exit %d" % returncode])[-1]


def run_runner(runner, scenario, out, args=()):
    """pioneer_tracking_run SCENARIO ARGS --out OUT --quiet; RunnerError (a RuntimeError) when it
    fails."""
    cmd = [runner, scenario] + list(args) + ["--out", out, "--quiet"]
    p = subprocess.run(cmd, stdout=subprocess.PIPE, stderr=subprocess.PIPE,
                       universal_newlines=True)
    if p.returncode != 0:
        raise RunnerError(cmd, p.returncode, p.stderr)


def run_parallel(calls, jobs=None, every=20, what="runs"):
    """Calls every callable of the dict `calls` (key -> zero-argument function) on a thread pool
    (the runs are processes), printing progress every `every`; returns (results by key, failures
    as (key, error) pairs — each also printed)."""
    results, failures = {}, []
    with cf.ThreadPoolExecutor(max_workers=jobs or os.cpu_count() or 2) as pool:
        futs = {pool.submit(fn): key for key, fn in calls.items()}
        for n, fut in enumerate(cf.as_completed(futs), 1):
            key = futs[fut]
            try:
                results[key] = fut.result()
            except Exception as e:  # a failed run is reported, the others go on
                failures.append((key, e))
                print("FAILED %s: %s" % (key, e), file=sys.stderr)
            if n % every == 0 or n == len(futs):
                print("%d/%d %s" % (n, len(futs), what), file=sys.stderr, flush=True)
    return results, failures
