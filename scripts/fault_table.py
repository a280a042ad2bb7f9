#!/usr/bin/env python3
"""The fault table from the fault rostests' result files.

A thin entry point: pioneer_tracking_tools.fault_table does the work (the same as
`python3 -m pioneer_tracking_tools.fault_table` run from scripts/).
"""
import sys

from pioneer_tracking_tools.fault_table import main

if __name__ == "__main__":
    sys.exit(main())
