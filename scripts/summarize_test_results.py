#!/usr/bin/python3
"""Counts test cases in JUnit XML results (gtest, rostest, Python): "N passed, N failed".

catkin_test_results adds the <testsuites> and <testsuite> totals of gtest files together and so
counts every gtest twice; this counts <testcase> elements once. Exits 1 on any failure, error,
unreadable result file, or when there are no results at all.
usage: summarize_test_results.py <results dir>
"""
import glob
import os
import sys
import xml.etree.ElementTree as ET


def main(argv):
    if len(argv) != 2:
        print(__doc__.strip().splitlines()[-1], file=sys.stderr)
        return 2
    files = sorted(glob.glob(os.path.join(argv[1], "**", "*.xml"), recursive=True))
    passed, failed, skipped = 0, [], 0
    for path in files:
        try:
            root = ET.parse(path).getroot()
        except ET.ParseError as e:
            failed.append("%s: unreadable result file (%s)" % (path, e))
            continue
        cases = root.iter("testcase")
        n = 0
        for case in cases:
            n += 1
            name = "%s.%s" % (case.get("classname", "?"), case.get("name", "?"))
            if case.find("failure") is not None or case.find("error") is not None:
                failed.append("%s: %s" % (os.path.basename(path), name))
            elif case.find("skipped") is not None:
                skipped += 1
            else:
                passed += 1
        if n == 0:  # a test binary that crashed before writing cases leaves an empty suite
            failed.append("%s: no test cases recorded" % path)
    for f in failed:
        print("FAILED: " + f)
    if not files:
        print("0 passed, 1 failed (no test results in %s)" % argv[1])
        return 1
    extra = (", %d skipped" % skipped) if skipped else ""
    print("%d passed, %d failed%s" % (passed, len(failed), extra))
    return 1 if failed else 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
