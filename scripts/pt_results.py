#!/usr/bin/env python3
"""Plots and a self-contained HTML report for one run.

A thin entry point: pioneer_tracking_tools.pt_results does the work (the same as
`python3 -m pioneer_tracking_tools.pt_results` run from scripts/).
"""
import sys

from pioneer_tracking_tools.pt_results import main

if __name__ == "__main__":
    sys.exit(main())
