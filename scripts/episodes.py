#!/usr/bin/env python3
"""Seeded avoidable episodes with moving obstacles, run and tabled.

A thin entry point: pioneer_tracking_tools.episodes does the work (the same as
`python3 -m pioneer_tracking_tools.episodes` run from scripts/).
"""
import sys

from pioneer_tracking_tools.episodes import main

if __name__ == "__main__":
    sys.exit(main())
