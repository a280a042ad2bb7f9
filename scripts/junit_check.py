#!/usr/bin/env python3
"""Runs one check command and records it as a JUnit result file.

A thin entry point: pioneer_tracking_tools.junit_check does the work (the same as
`python3 -m pioneer_tracking_tools.junit_check` run from scripts/).
"""
import sys

from pioneer_tracking_tools.junit_check import main

if __name__ == "__main__":
    sys.exit(main(sys.argv))
