#!/usr/bin/env python3
"""The tracking suite of docs/benchmarks.md.

A thin entry point: pioneer_tracking_tools.bench_tracking does the work (the same as
`python3 -m pioneer_tracking_tools.bench_tracking` run from scripts/).
"""
import sys

from pioneer_tracking_tools.bench_tracking import main

if __name__ == "__main__":
    sys.exit(main())
