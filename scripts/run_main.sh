#!/usr/bin/env bash
# The main job: set up (packages, build), run the default scenario headless through the ROS
# node suite (composed: one process, its own master) and write its results and a report.
# Usage: scripts/run_main.sh [scenario.yaml] [output dir]
#   default: config/scenarios/ship_45N_turns.yaml into out/ship_45N_turns/
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/setup.sh
scenario="${1:-config/scenarios/ship_45N_turns.yaml}"
name="$(basename "$scenario" .yaml)"
out="${2:-out/$name}"
# The ROS environment scripts read unset variables: not under set -u.
set +u
# shellcheck disable=SC1091
source build/devel/setup.bash
set -u
scripts/simulate "$scenario" --output "$out"
/usr/bin/python3 scripts/report.py "$out" --output "$out/report" --scenario-yaml "$scenario"
echo "main job: results in $out (results.csv, summary.yaml) and $out/report (summary.md, plots)"
