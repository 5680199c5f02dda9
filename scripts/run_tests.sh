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
# run_tests keeps going past failures; catkin_test_results below decides.
make -C build --no-print-directory run_tests 2>&1 | tee test.log | grep -E '^\[ *(OK|FAILED|PASSED) |^(Ran|OK|FAILED)|passed|failed|Summary' || true
results=$(catkin_test_results build/test_results 2>&1 | tail -1 || true)
echo "$results"
# "Summary: 120 tests, 0 errors, 0 failures, 0 skipped"
total=$(echo "$results" | sed -n 's/.*Summary: \([0-9]*\) tests.*/\1/p')
errors=$(echo "$results" | sed -n 's/.* \([0-9]*\) errors.*/\1/p')
failures=$(echo "$results" | sed -n 's/.* \([0-9]*\) failures.*/\1/p')
skipped=$(echo "$results" | sed -n 's/.* \([0-9]*\) skipped.*/\1/p')
if [ -z "$total" ]; then
  echo "0 passed, 1 failed (no test results found)"
  exit 1
fi
failed=$((errors + failures))
echo "$((total - failed - skipped)) passed, $failed failed"
[ "$failed" -eq 0 ] && [ "$total" -gt 0 ]
