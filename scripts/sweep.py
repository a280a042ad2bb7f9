#!/usr/bin/env python3
"""Sweeps: scenarios x a parameter grid x seeds.

A thin entry point: pioneer_tracking_tools.sweep does the work (the same as
`python3 -m pioneer_tracking_tools.sweep` run from scripts/).
"""
import sys

from pioneer_tracking_tools.sweep import main

if __name__ == "__main__":
    sys.exit(main())
