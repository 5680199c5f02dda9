#!/usr/bin/python3
"""Rostest: the nodes' parameters on the parameter server.

The six nodes of the loop and the platform_visualizer are started as separate processes on a
short scenario, one parameter set on the command line and one on the server. After start-up
each has written every parameter of its table (config/nodes.yaml, which test_node_param_tables
checks is generated from the tables) back with the value it uses: the documented default where
nothing was set (same value and type), a setting unchanged, and for "auto" the value derived
from the suite's layout, known here independently (separate processes, no recorder, the
scenario's output_interval, as fast as possible). Then vehicle_motion is restarted with a
recorder: its derived subscriber counts follow (the previous start's written defaults are not
taken as settings), while a value set on the server before a start is kept. Last, each node's
--print-params prints its part of config/nodes.yaml.
"""
import os
import signal
import subprocess
import sys
import time
import unittest

import rospy
import rostest
import yaml
from diagnostic_msgs.msg import DiagnosticArray

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import suite_test_utils as util  # noqa: E402

SHORT = util.package_path("test", "fixtures", "short_ship.yaml")
URDF = util.package_path("urdf", "free_azimuth_platform.urdf")
LOOP = ["nav_error_monitor", "navigation_computer", "correction_integrators",
        "pendulum_sensors", "gyro_platform", "vehicle_motion"]
WRITTEN = "/free_azimuth_ins/defaults_written"


def output_interval():
    with open(SHORT) as f:
        return float(yaml.safe_load(f)["output_interval"])


# The "auto" defaults as the suite's layout gives them in separate processes without a
# recorder (README's node table: who subscribes to what).
DERIVED = {
    "vehicle_motion": {"clock_period": 1.0,  # as fast as possible: 1 s of simulated time
                       "truth_subscribers": 2,  # gyro_platform, pendulum_sensors
                       "sample_subscribers": 1,  # nav_error_monitor
                       "tf_interval": output_interval()},  # the sample steps
    "gyro_platform": {"joint_state_interval": output_interval(),
                      "state_subscribers": 1,  # pendulum_sensors
                      "sample_subscribers": 1,
                      "tf_interval": output_interval()},
    "pendulum_sensors": {"joint_state_interval": output_interval(),
                         "angles_subscribers": 1,  # correction_integrators
                         "sample_subscribers": 1},
    "correction_integrators": {"moments_subscribers": 2,  # plant, navigation computer
                               "sample_subscribers": 1},
    "navigation_computer": {"solution_subscribers": 0, "sample_subscribers": 1,
                            "tf_interval": output_interval()},
    "nav_error_monitor": {},
    "platform_visualizer": {"base_frame": "base_link", "platform_frame": "platform"},
}
# Settings: one on the command line, one on the server before start-up.
ARGS = {"vehicle_motion": ["_window:=150"]}
SET = {("vehicle_motion", "window"): 150, ("nav_error_monitor", "linger"): 0.5}


class NodeParams(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        with open(util.package_path("config", "nodes.yaml")) as f:
            cls.doc = yaml.safe_load(f)
        rospy.set_param("/free_azimuth_ins/scenario", SHORT)
        with open(URDF) as f:
            rospy.set_param("/robot_description", f.read())
        rospy.set_param("/nav_error_monitor/linger", 0.5)
        cls.diag = []  # (wall time received, status name)
        rospy.Subscriber("/diagnostics", DiagnosticArray, cls.on_diag, queue_size=100)
        cls.procs = {}
        start = time.time()
        for n in LOOP + ["platform_visualizer"]:
            cls.procs[n] = cls.start(n, ARGS.get(n, []))
        for n in LOOP:
            cls.wait_up(n, start)
        cls.wait_visualizer()

    @classmethod
    def tearDownClass(cls):
        for p in cls.procs.values():
            if p.poll() is None:
                p.send_signal(signal.SIGINT)
        for p in cls.procs.values():
            try:
                p.wait(timeout=15)
            except subprocess.TimeoutExpired:
                p.kill()

    @classmethod
    def on_diag(cls, a):
        cls.diag.extend((time.time(), s.name) for s in a.status)

    @classmethod
    def start(cls, node, args):
        return subprocess.Popen([util.library_binary(node), "__name:=" + node] + list(args),
                                stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)

    @classmethod
    def wait_up(cls, node, since, timeout=30.0):
        """Until the node reports on /diagnostics (its health timer starts after the write-back)."""
        end = time.time() + timeout
        name = "free_azimuth_ins: " + node
        while time.time() < end:
            if any(t >= since and s == name for t, s in list(cls.diag)):
                return
            if cls.procs[node].poll() is not None:
                raise AssertionError("%s exited with %d at start-up" %
                                     (node, cls.procs[node].returncode))
            time.sleep(0.05)
        raise AssertionError("%s did not come up within %.0f s" % (node, timeout))

    @classmethod
    def wait_visualizer(cls, timeout=30.0):
        """Until the visualizer advertises its markers (after its parameters are written)."""
        end = time.time() + timeout
        while time.time() < end:
            if any(t == "/platform_visualizer/close_up" for t, _ in rospy.get_published_topics()):
                return
            if cls.procs["platform_visualizer"].poll() is not None:
                raise AssertionError("platform_visualizer exited at start-up")
            time.sleep(0.1)
        raise AssertionError("platform_visualizer did not come up")

    def expected(self, node):
        """{name: value} every parameter of the node should show on the server."""
        sections = (["common"] if node in LOOP else []) + [node]
        want = {}
        for s in sections:
            for name, default in self.doc[s].items():
                if (node, name) in SET:
                    want[name] = SET[(node, name)]
                elif default == "auto":
                    self.assertIn(name, DERIVED[node], "%s.%s: no expected value" % (node, name))
                    want[name] = DERIVED[node][name]
                else:
                    want[name] = default
        self.assertEqual(set(DERIVED[node]) - set(want), set(), node)
        return want

    def test_a_every_parameter_with_its_effective_value(self):
        for node in LOOP + ["platform_visualizer"]:
            want = self.expected(node)
            got = rospy.get_param("/" + node)
            for name, value in want.items():
                with self.subTest(node=node, name=name):
                    self.assertIn(name, got)
                    self.assertEqual(got[name], value)
                    self.assertIs(type(got[name]), type(value))
            self.assertEqual(sorted(got), sorted(want), node)  # nothing else
        # The written defaults are recorded, the settings are not.
        vm = rospy.get_param(WRITTEN + "/vehicle_motion")
        self.assertEqual(vm["truth_subscribers"], 2)
        self.assertNotIn("window", vm)
        self.assertNotIn("linger", rospy.get_param(WRITTEN + "/nav_error_monitor"))

    def restart_vehicle(self):
        p = self.procs["vehicle_motion"]
        if p.poll() is None:
            p.send_signal(signal.SIGINT)
            p.wait(timeout=15)
        since = time.time()
        self.procs["vehicle_motion"] = self.start("vehicle_motion", [])
        self.wait_up("vehicle_motion", since)

    def test_b_derived_defaults_are_not_settings(self):
        rospy.set_param("/free_azimuth_ins/recording", 1)  # one recorder: one more subscriber
        try:
            self.restart_vehicle()
            # The previous start wrote 2 and 1: a setting would have kept them.
            self.assertEqual(rospy.get_param("/vehicle_motion/truth_subscribers"), 3)
            self.assertEqual(rospy.get_param("/vehicle_motion/sample_subscribers"), 2)
            self.assertEqual(rospy.get_param("/vehicle_motion/window"), 150)  # still set
            # A value set on the server is a setting, kept and not recorded as a default.
            rospy.set_param("/vehicle_motion/truth_subscribers", 4)
            self.restart_vehicle()
            self.assertEqual(rospy.get_param("/vehicle_motion/truth_subscribers"), 4)
            self.assertNotIn("truth_subscribers", rospy.get_param(WRITTEN + "/vehicle_motion"))
        finally:
            rospy.delete_param("/free_azimuth_ins/recording")

    def test_c_print_params(self):
        for node in LOOP + ["platform_visualizer"]:
            with self.subTest(node=node):
                out = subprocess.run([util.library_binary(node), "--print-params"],
                                     stdout=subprocess.PIPE, stderr=subprocess.STDOUT,
                                     text=True, timeout=10, check=True).stdout
                sections = (["common"] if node in LOOP else []) + [node]
                self.assertEqual(yaml.safe_load(out), {s: self.doc[s] for s in sections})


if __name__ == "__main__":
    rospy.init_node("node_params_test")
    rostest.rosrun(util.PKG, "node_params", NodeParams, sys.argv)
