#!/usr/bin/env python3
"""The paper's static-obstacle experiments with the modified force field.

A thin entry point: pioneer_tracking_tools.avoidance does the work (the same as
`python3 -m pioneer_tracking_tools.avoidance` run from scripts/).
"""
import sys

from pioneer_tracking_tools.avoidance import main

if __name__ == "__main__":
    sys.exit(main())
