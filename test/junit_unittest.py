"""Runs a unittest module with an optional JUnit XML report (--junit-xml FILE), so that
catkin_test_results counts Python tests beside the gtests and rostests."""
import os
import sys
import time
import unittest
import xml.etree.ElementTree as ET


class _RecordingResult(unittest.TextTestResult):
    def __init__(self, *a, **k):
        super().__init__(*a, **k)
        self.records = []
        self._t0 = {}

    def startTest(self, test):
        self._t0[test.id()] = time.time()
        super().startTest(test)

    def _record(self, test, kind, text=""):
        self.records.append((test.id(), time.time() - self._t0.get(test.id(), time.time()),
                             kind, text))

    def addSuccess(self, test):
        super().addSuccess(test)
        self._record(test, "ok")

    def addFailure(self, test, err):
        super().addFailure(test, err)
        self._record(test, "failure", self._exc_info_to_string(err, test))

    def addError(self, test, err):
        super().addError(test, err)
        self._record(test, "error", self._exc_info_to_string(err, test))

    def addSkip(self, test, reason):
        super().addSkip(test, reason)
        self._record(test, "skipped", reason)


def _write_junit(path, result, elapsed, suite_name):
    suite = ET.Element("testsuite", {
        "name": suite_name, "tests": str(result.testsRun),
        "failures": str(len(result.failures)), "errors": str(len(result.errors)),
        "skipped": str(len(result.skipped)), "time": "%.3f" % elapsed})
    for tid, dt, kind, text in result.records:
        cls, _, name = tid.rpartition(".")
        if cls.startswith("__main__."):
            cls = suite_name + "." + cls[len("__main__."):]
        case = ET.SubElement(suite, "testcase", {"classname": cls, "name": name,
                                                 "time": "%.3f" % dt, "status": "run"})
        if kind in ("failure", "error", "skipped"):
            e = ET.SubElement(case, kind, {"message": text.strip().splitlines()[-1][:200]
                                           if text.strip() else kind})
            e.text = text
    d = os.path.dirname(os.path.abspath(path))
    os.makedirs(d, exist_ok=True)
    ET.ElementTree(suite).write(path, encoding="utf-8", xml_declaration=True)


def main(argv, suite_name):
    junit = None
    rest = [argv[0]]
    i = 1
    while i < len(argv):
        if argv[i] == "--junit-xml" and i + 1 < len(argv):
            junit = argv[i + 1]
            i += 2
            continue
        if argv[i].startswith("--junit-xml="):
            junit = argv[i].split("=", 1)[1]
        else:
            rest.append(argv[i])
        i += 1
    verbosity = 2 if ("-v" in rest or "--verbose" in rest) else 1
    names = [a for a in rest[1:] if not a.startswith("-")]
    loader = unittest.TestLoader()
    module = sys.modules["__main__"]
    suite = (loader.loadTestsFromNames(names, module) if names
             else loader.loadTestsFromModule(module))
    runner = unittest.TextTestRunner(verbosity=verbosity, resultclass=_RecordingResult)
    t0 = time.time()
    result = runner.run(suite)
    if junit:
        _write_junit(junit, result, time.time() - t0, suite_name)
    return 0 if result.wasSuccessful() else 1


