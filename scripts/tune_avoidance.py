#!/usr/bin/env python3
"""Tunes an avoidance method on the tuning seed.

A thin entry point: pioneer_tracking_tools.tune_avoidance does the work (the same as
`python3 -m pioneer_tracking_tools.tune_avoidance` run from scripts/).
"""
import sys

from pioneer_tracking_tools.tune_avoidance import main

if __name__ == "__main__":
    sys.exit(main())
