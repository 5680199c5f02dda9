#!/usr/bin/env bash
# Every test: set up (packages, build), build the tests, run the gtests, Python tests and
# rostests through catkin, and print one line "N passed, N failed". Exits non-zero on any
# failure. Usage: scripts/run_tests.sh
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/setup.sh
# The ROS environment scripts read unset variables: not under set -u.
set +u
# shellcheck disable=SC1091
source build/devel/setup.bash
set -u
rm -rf build/test_results
make -C build -j"$(nproc)" --no-print-directory tests > build_tests.log 2>&1 \
  || { tail -50 build_tests.log; echo "run_tests: building the tests failed" >&2; exit 1; }
# run_tests keeps going past failures; the JUnit results decide (catkin_test_results would
# count every gtest twice).
make -C build --no-print-directory run_tests 2>&1 | tee test.log | grep -E '^\[ *(OK|FAILED|PASSED) |^(Ran|OK|FAILED)|passed|failed|Summary' || true
exec scripts/summarize_test_results.py build/test_results
