#!/usr/bin/env python3
"""Rewrites a bag's receipt times to its messages' header stamps.

A thin entry point: pioneer_tracking_tools.bag_restamp does the work (the same as
`python3 -m pioneer_tracking_tools.bag_restamp` run from scripts/).
"""
import sys

from pioneer_tracking_tools.bag_restamp import main

if __name__ == "__main__":
    sys.exit(main(sys.argv))
