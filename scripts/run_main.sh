#!/usr/bin/env bash
# The main job: set up (packages, build), then run the default scenario headless and write its
# results. Usage: scripts/run_main.sh [scenario.yaml] [output dir]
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
build/devel/lib/free_azimuth_ins/simulate "$scenario" --output "$out"
echo "main job: results in $out (results.csv, summary.yaml)"
