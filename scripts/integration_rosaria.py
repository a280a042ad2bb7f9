#!/usr/bin/env python3
"""Runs and metrics of the integration check on RosAria (integration_rosaria.sh).

A thin entry point: pioneer_tracking_tools.integration_rosaria does the work (the same as
`python3 -m pioneer_tracking_tools.integration_rosaria` run from scripts/).
"""
import sys

from pioneer_tracking_tools.integration_rosaria import main

if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
