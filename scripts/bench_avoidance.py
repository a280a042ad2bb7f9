#!/usr/bin/env python3
"""The avoidance benchmark of docs/benchmarks.md.

A thin entry point: pioneer_tracking_tools.bench_avoidance does the work (the same as
`python3 -m pioneer_tracking_tools.bench_avoidance` run from scripts/).
"""
import sys

from pioneer_tracking_tools.bench_avoidance import main

if __name__ == "__main__":
    sys.exit(main())
