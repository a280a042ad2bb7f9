#!/usr/bin/env python3
"""The results table from the headless runner's output.

A thin entry point: pioneer_tracking_tools.results_table does the work (the same as
`python3 -m pioneer_tracking_tools.results_table` run from scripts/).
"""
import sys

from pioneer_tracking_tools.results_table import main

if __name__ == "__main__":
    sys.exit(main())
