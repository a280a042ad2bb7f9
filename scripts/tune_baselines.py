#!/usr/bin/env python3
"""Tunes the tracking laws' gains on the tuning seeds.

A thin entry point: pioneer_tracking_tools.tune_baselines does the work (the same as
`python3 -m pioneer_tracking_tools.tune_baselines` run from scripts/).
"""
import sys

from pioneer_tracking_tools.tune_baselines import main

if __name__ == "__main__":
    sys.exit(main())
