#!/usr/bin/env python3
"""config/nodes.yaml documents every private parameter the nodes read, and nothing else.

Reads the parameter names from the sources (params_.number/integer/boolean/text("name", ...)
in src/ros/<node>_node.cpp, the common ones in suite_node.cpp, the visualizer's frame names
from its frame("name", ...) calls) and compares them with the YAML's sections; also checks the
documented default against the source's literal default where the source has one. Standard
library and PyYAML only; no ROS.

    python3 test/test_node_params.py [--junit-xml RESULT.xml]
"""
import os
import re
import sys
import unittest

import yaml

HERE = os.path.dirname(os.path.abspath(__file__))
PKG = os.path.dirname(HERE)
CALL = re.compile(r'params_\.(number|integer|boolean|text)\(\s*"([a-z_]+)"\s*,\s*([^,)]+)')
FRAME = re.compile(r'\bframe\(\s*"([a-z_]+)"\s*,')
NODES = ["vehicle_motion", "gyro_platform", "pendulum_sensors", "correction_integrators",
         "navigation_computer", "nav_error_monitor", "platform_visualizer"]


def source_params(name):
    with open(os.path.join(PKG, "src", "ros", name + ".cpp")) as f:
        text = f.read()
    found = {m.group(2): (m.group(1), m.group(3).strip()) for m in CALL.finditer(text)}
    for m in FRAME.finditer(text):
        found[m.group(1)] = ("text", None)
    return found


def literal(kind, text):
    """The source's default as a Python value, or None when it is computed."""
    if text is None:
        return None
    if kind == "boolean" and text in ("true", "false"):
        return text == "true"
    if kind == "text" and re.fullmatch(r'"[^"]*"', text):
        return text[1:-1]
    if kind in ("number", "integer"):
        try:
            return float(text)
        except ValueError:
            return None
    return None


class NodeParams(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        with open(os.path.join(PKG, "config", "nodes.yaml")) as f:
            cls.doc = yaml.safe_load(f)

    def check(self, section, found):
        documented = self.doc[section]
        self.assertEqual(sorted(documented), sorted(found), section)
        for name, (kind, default) in found.items():
            want = literal(kind, default)
            if want is None:
                continue
            got = documented[name]
            if kind in ("number", "integer"):
                got = float(got)
            self.assertEqual(got, want, "%s.%s: documented %r, source %r" % (
                section, name, documented[name], default))

    def test_common(self):
        self.check("common", {**source_params("suite_node"),
                              "queue_size": ("integer", "100000")})

    def test_each_node(self):
        for node in NODES:
            found = source_params(node + "_node")
            if node != "platform_visualizer":
                found.pop("queue_size", None)  # common (each loop node reads its own)
            with self.subTest(node=node):
                self.check(node, found)

    def test_check_can_fail(self):
        with self.assertRaises(AssertionError):
            self.check("gyro_platform", {"progress_every": ("integer", "51")})


if __name__ == "__main__":
    sys.path.insert(0, HERE)
    import junit_unittest  # noqa: E402
    sys.exit(junit_unittest.main(sys.argv, "test_node_params"))
