#!/usr/bin/env python3
"""The soak test's helpers (scripts/soak.sh): scenario, monitor, report.

A thin entry point: pioneer_tracking_tools.soak does the work (the same as
`python3 -m pioneer_tracking_tools.soak` run from scripts/).
"""
import sys

from pioneer_tracking_tools.soak import main

if __name__ == "__main__":
    sys.exit(main())
