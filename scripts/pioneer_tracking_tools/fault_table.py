#!/usr/bin/env python3
"""The fault table of docs/faults.md from the fault rostests' result files: each row's fault,
its test, what it promises and what it measured (the stop distance against its bound, the time to
rest), as recorded by test/ros/test_fault_rows.cpp.

Usage: fault_table.py [RESULTS_DIR] [--no-readme]
RESULTS_DIR: where the test command left the rostest results (default
.ws/build/test_results/pioneer_tracking). Replaces the block between `<!-- faults:begin -->` and
`<!-- faults:end -->` of docs/faults.md (not with --no-readme). Run after `bash scripts/test.sh`.
"""
import argparse
import glob
import os
import re
import sys
import xml.etree.ElementTree as ET

from .blocks import replace_block
from .runner import ROOT

WHAT = {  # fault_injector's kinds, in words
    "pose:drop": "odometry stops", "pose:nan": "odometry position NaN",
    "pose:inf": "odometry twist +Inf", "pose:zero_quaternion": "quaternion all zero",
    "pose:tilted_quaternion": "quaternion axis not vertical",
    "pose:jump": "odometry jumps 1 m (one message)", "pose:stamp_zero": "odometry stamp 0",
    "pose:stamp_future": "odometry stamp +100 s", "pose:stamp_max": "odometry sec = 4294967295",
    "pose:stamp_repeat": "odometry stamp repeated (dt = 0)", "scan:drop": "scans stop",
    "scan:slow": "scan rate 10 -> 1 Hz", "scan:nan_beams": "every other beam NaN",
    "scan:empty": "empty ranges", "scan:huge": "20 000 beams",
    "scan:bad_increment": "angle_increment NaN",
    "scan:count_mismatch": "beam count disagrees with the angles",
    "scan:wrong_frame": "unknown frame", "scan:stamp_max": "scan sec = 4294967295",
    "clock:back": "/clock jumps back 5 s", "clock:forward": "/clock jumps forward 100 s",
}
PROMISE = {"stop": "zero command after the timeout, at rest, resumes",
           "ride_through": "ignored, keeps tracking",
           "recover": "finite commands, tracks again within 3 s",
           "watchdog": "the simulator's 0.6 s watchdog stops the robot"}


def rows(results):
    for f in sorted(glob.glob(os.path.join(ROOT, "test", "ros", "fault_*.test"))):
        s = open(f).read()
        arg = lambda k: re.search(r'name="%s" value="([^"]*)"' % k, s).group(1)  # noqa: E731
        name, faults, expect = arg("row"), arg("faults"), arg("expect")
        kinds = re.findall(r"'(\w+):(\w+):([\d.]+):([\d.]+)'", faults)
        what = ", ".join("%s (%s-%s s)" % (WHAT.get(t + ":" + k, t + ":" + k), a, b)
                         for t, k, a, b in kinds) or "tracker killed at %s s" % arg("start")
        xml = os.path.join(results, "rosunit-fault_%s.xml" % name)
        measured = "not run"
        if os.path.exists(xml):
            root = ET.parse(xml).getroot()
            failed = any(c.tag in ("failure", "error") for tc in root.iter("testcase") for c in tc)
            props = {p.get("name"): p.get("value") for p in root.iter("property")}
            measured = "FAILED" if failed else "passed"
            if not failed and "stop_distance_m" in props:
                rest = props.get("at_rest_s_after_start", props.get("at_rest_s_after_kill"))
                measured = "stopped in %.2f m (bound %.2f m), at rest %.1f s after" % (
                    float(props["stop_distance_m"]), float(props["stop_distance_bound_m"]),
                    float(rest))
        yield what, name, PROMISE[expect], measured


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("results", nargs="?",
                    default=os.path.join(ROOT, ".ws", "build", "test_results", "pioneer_tracking"))
    ap.add_argument("--no-readme", action="store_true",
                    help="do not rewrite the block of the docs page (blocks.BLOCK_FILES)")
    args = ap.parse_args(argv)
    md = ["| fault | test | promise | measured (lab, the circle at ~0.36 m/s) |", "|---|---|---|---|"]
    md += ["| %s | `fault_%s` | %s | %s |" % r for r in rows(args.results)]
    text = "\n".join(md) + "\n"
    print(text)
    if not args.no_readme:
        replace_block("faults", text)
    return 0


if __name__ == "__main__":
    sys.exit(main())
