#!/usr/bin/env python3
"""Run one check command and record it as a JUnit test result file.

Usage: junit_check.py RESULT_XML SUITE NAME -- COMMAND [ARGS...]

catkin counts test result files (`catkin_test_results`, scripts/test.sh), so checks that are not
gtests (catkin_lint, clang-format, the ROS-free check of the core) become one test case each:
passed when COMMAND exits 0, failed otherwise, with its output in the failure message.
"""
import os
import subprocess
import sys
import time
from xml.sax.saxutils import escape, quoteattr


def main(argv):
    if len(argv) < 5 or argv[4] != "--":
        sys.stderr.write(__doc__)
        return 2
    result, suite, name, cmd = argv[1], argv[2], argv[3], argv[5:]
    start = time.monotonic()
    try:
        proc = subprocess.run(cmd, stdout=subprocess.PIPE, stderr=subprocess.STDOUT,
                              universal_newlines=True)
        code, output = proc.returncode, proc.stdout
    except OSError as exc:
        code, output = 127, "cannot run %s: %s" % (cmd[0], exc)
    elapsed = time.monotonic() - start
    sys.stdout.write(output)
    failures = 0 if code == 0 else 1
    body = ""
    if failures:
        body = '<failure message=%s>%s</failure>' % (
            quoteattr("exit code %d" % code), escape(output[-20000:]))
    os.makedirs(os.path.dirname(os.path.abspath(result)), exist_ok=True)
    with open(result, "w") as f:
        f.write('<?xml version="1.0" encoding="UTF-8"?>\n')
        f.write('<testsuite name=%s tests="1" failures="%d" errors="0" time="%.3f">\n'
                % (quoteattr(suite), failures, elapsed))
        f.write('  <testcase classname=%s name=%s time="%.3f">%s</testcase>\n'
                % (quoteattr(suite), quoteattr(name), elapsed, body))
        f.write('</testsuite>\n')
    print("%s.%s: %s" % (suite, name, "passed" if code == 0 else "FAILED (exit %d)" % code))
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
