#!/usr/bin/python3
"""Plots and a markdown summary for one free_azimuth_ins run.

    report.py <results.csv | run_dir | run.bag> --output <dir> [--scenario-yaml <file>]
              [--title ...]

The code is the fai_report package beside this file (its docstring says what is written).
"""

import os
import sys

# The package sits beside the script, whichever way it is started (a path from any cwd,
# rosrun, catkin's devel-space relay, which runs this file with its own __file__).
sys.path.insert(0, os.path.dirname(os.path.realpath(__file__)))

from fai_report.cli import main  # noqa: E402

if __name__ == "__main__":
    sys.exit(main())
