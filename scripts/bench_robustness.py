#!/usr/bin/env python3
"""The robustness benchmark of docs/benchmarks.md (plants unlike the model).

A thin entry point: pioneer_tracking_tools.bench_robustness does the work (the same as
`python3 -m pioneer_tracking_tools.bench_robustness` run from scripts/).
"""
import sys

from pioneer_tracking_tools.bench_robustness import main

if __name__ == "__main__":
    sys.exit(main())
