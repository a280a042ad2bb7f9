#!/usr/bin/env python3
"""Counts the JUnit results: the closing line `N passed, N failed`.

A thin entry point: pioneer_tracking_tools.count_results does the work (the same as
`python3 -m pioneer_tracking_tools.count_results` run from scripts/).
"""
import sys

from pioneer_tracking_tools.count_results import main

if __name__ == "__main__":
    sys.exit(main())
