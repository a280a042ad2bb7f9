"""The project's Python tools: benchmarks, table generators, reports and test helpers.

Every tool is a module with a main(); run one from the scripts/ folder with Debian's Python
(the ROS modules are there):

    cd scripts && /usr/bin/python3 -m pioneer_tracking_tools.bench_tracking --smoke

The entry points the README and the shell scripts name (scripts/bench_tracking.py,
scripts/results_table.py, ...) are thin wrappers that call the same main(), so
`python3 scripts/bench_tracking.py --smoke` does the same from anywhere.

Shared modules:
  runner  -- the repository's paths, the headless runner's default path, one runner call and
             many in parallel
  stats   -- the statistics of every published table (nearest-rank percentile, median, ...)
  blocks  -- publishing a generated table into its block of a documentation file
"""
