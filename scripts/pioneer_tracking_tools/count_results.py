#!/usr/bin/env python3
"""Count test cases in JUnit result files and print the closing line `N passed, N failed`.

Usage: count_results.py RESULTS_DIR [--expect-file LIST]

Reads every *.xml below RESULTS_DIR (gtest, rostest and scripts/junit_check.py all write JUnit
XML). A test case counts as failed when it has a <failure> or <error> child, skipped when it has
<skipped> (or gtest's status="notrun"), passed otherwise. A result file that cannot be parsed
counts as one failure, named. With --expect-file, every name listed there (one `Suite.test` per
line) must appear among the test cases, or it counts as a failure too: a test that silently
stopped running is a failure, not a smaller total.

--write-expected LIST rewrites LIST with every test case found (after adding tests, run the
test command once, check the new names, then regenerate the list with this).

Exit status: 0 when nothing failed and at least one test passed; 1 otherwise.
"""
import argparse
import glob
import os
import sys
import xml.etree.ElementTree as ET


def cases(path):
    root = ET.parse(path).getroot()
    suites = [root] if root.tag == "testsuite" else root.iter("testsuite")
    for suite in suites:
        for case in suite.iter("testcase"):
            cls = case.get("classname") or suite.get("name") or "?"
            name = "%s.%s" % (cls, case.get("name"))
            if case.find("failure") is not None or case.find("error") is not None:
                yield name, "failed"
            elif case.find("skipped") is not None or case.get("status") == "notrun":
                yield name, "skipped"
            else:
                yield name, "passed"


def main():
    ap = argparse.ArgumentParser(description="count JUnit test results")
    ap.add_argument("results_dir")
    ap.add_argument("--expect-file")
    ap.add_argument("--write-expected")
    args = ap.parse_args()
    counts = {"passed": 0, "failed": 0, "skipped": 0}
    seen = set()  # names of the test cases found
    files = sorted(glob.glob(os.path.join(args.results_dir, "**", "*.xml"), recursive=True))
    for f in files:
        try:
            for name, status in cases(f):
                counts[status] += 1
                seen.add(name)
                if status == "failed":
                    print("FAILED: %s (%s)" % (name, os.path.relpath(f, args.results_dir)))
        except (ET.ParseError, OSError) as exc:
            counts["failed"] += 1
            print("FAILED: unreadable result file %s: %s" % (f, exc))
    if args.write_expected:
        with open(args.write_expected, "w") as fh:
            fh.write("# Every test that must appear in the result files (scripts/count_results.py"
                     " --expect-file).\n# A listed test that does not run counts as a failure."
                     " Regenerate with --write-expected.\n")
            for name in sorted(seen):
                fh.write(name + "\n")
    if args.expect_file:
        with open(args.expect_file) as fh:
            expected = [l.strip() for l in fh if l.strip() and not l.startswith("#")]
        for name in expected:
            if name not in seen:
                counts["failed"] += 1
                print("FAILED: expected test %s did not run" % name)
    line = "%d passed, %d failed" % (counts["passed"], counts["failed"])
    if counts["skipped"]:
        line += ", %d skipped" % counts["skipped"]
    print(line)
    return 0 if counts["failed"] == 0 and counts["passed"] > 0 else 1


if __name__ == "__main__":
    sys.exit(main())
