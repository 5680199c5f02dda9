#!/usr/bin/python3
"""Rostest: bad input and faults.

- a bad or unknown private parameter, a bad scenario key or no scenario: the node exits at
  start-up with a message naming the key, the value and the accepted range;
- a message with a NaN, a repeated step and a lost one (a gap), sent to a lone
  navigation_computer: the NaN and the repeat are rejected, counted on /diagnostics and not
  used; the gap stops the node with its reason;
- a node of the loop killed mid-run: the others report which input stopped within seconds,
  the run ends and results.csv and summary.yaml keep what was computed.
"""
import os
import signal
import subprocess
import sys
import tempfile
import time
import unittest

import rospy
import rostest
from diagnostic_msgs.msg import DiagnosticArray

from free_azimuth_ins.msg import CorrectionMoments, NavigationSolution, StepPolynomial

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import suite_test_utils as util  # noqa: E402

SHORT = util.package_path("test", "fixtures", "short_ship.yaml")
LONG = util.package_path("test", "fixtures", "long_ship.yaml")
BAD_KEY = util.package_path("test", "fixtures", "bad_key.yaml")


def run_node(node, name, args=(), timeout=30):
    """Starts a node executable and returns (exit code, output) once it has stopped."""
    cmd = [util.library_binary(node), "__name:=" + name] + list(args)
    p = subprocess.run(cmd, stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True,
                       timeout=timeout)
    return p.returncode, p.stdout


class StartupErrors(unittest.TestCase):
    def setUp(self):
        rospy.set_param("/free_azimuth_ins/scenario", SHORT)

    def test_bad_private_parameter(self):
        code, out = run_node("vehicle_motion", "vm_bad", ["_window:=-5"])
        self.assertEqual(code, 2, out)
        for part in ("/vm_bad/window", "-5", "must be in [1, 100000]"):
            self.assertIn(part, out)

    def test_unknown_private_parameter(self):
        code, out = run_node("gyro_platform", "gp_unknown", ["_progres_every:=5"])
        self.assertEqual(code, 2, out)
        self.assertIn("unknown parameter 'progres_every'", out)
        self.assertIn("progress_every", out)  # the known ones are listed

    def test_bad_scenario_key(self):
        rospy.set_param("/free_azimuth_ins/scenario", BAD_KEY)
        code, out = run_node("pendulum_sensors", "ps_bad")
        self.assertEqual(code, 2, out)
        for part in ("bad_key.yaml:5", "ouput_interval", "unknown key"):
            self.assertIn(part, out)

    def test_no_scenario(self):
        rospy.delete_param("/free_azimuth_ins/scenario")
        code, out = run_node("correction_integrators", "ci_none")
        self.assertEqual(code, 2, out)
        self.assertIn("/free_azimuth_ins/scenario", out)
        self.assertIn("is required", out)


def moments(step, n12=0.0):
    m = CorrectionMoments()
    m.header.stamp = rospy.Time(step * 0.01)
    m.step, m.t, m.h = step, step * 0.01, 0.01
    m.N12, m.N34 = n12, 0.0
    m.moments = StepPolynomial(h=0.01, dim=2, c=[0.0] * 15)
    m.moments.c[0] = n12
    m.N3, m.N4, m.N56 = -1.36e-6, -5.23e-5, 0.0
    return m


class MessageFaults(unittest.TestCase):
    def test_nan_repeat_and_gap(self):
        rospy.set_param("/free_azimuth_ins/scenario", SHORT)
        solutions, diag = [], []
        rospy.Subscriber("/nav/solution", NavigationSolution, solutions.append)
        rospy.Subscriber("/diagnostics", DiagnosticArray, diag.append)
        pub = rospy.Publisher("/integrators/moments", CorrectionMoments, queue_size=10)
        node = subprocess.Popen([util.library_binary("navigation_computer"),
                                 "__name:=navigation_computer", "_sample_subscribers:=0",
                                 "_stall_timeout:=100.0"], stdout=subprocess.PIPE,
                                stderr=subprocess.STDOUT, text=True)
        try:
            end = time.time() + 20
            while pub.get_num_connections() < 1 and time.time() < end:
                time.sleep(0.05)
            self.assertGreaterEqual(pub.get_num_connections(), 1, "navigation_computer not up")
            time.sleep(0.5)

            def last_status():
                for a in reversed(diag):
                    for s in a.status:
                        if s.name == "free_azimuth_ins: navigation_computer":
                            return s, {kv.key: kv.value for kv in s.values}
                return None, {}

            def wait(cond, t=5.0):
                end = time.time() + t
                while time.time() < end and not cond():
                    time.sleep(0.05)
                return cond()

            pub.publish(moments(0, n12=float("nan")))
            self.assertTrue(wait(lambda: last_status()[1].get("rejected messages") == "1"),
                            "the NaN was not reported on /diagnostics")
            s, kv = last_status()
            self.assertEqual(s.level, s.WARN)
            self.assertIn("N12", kv["last rejection"])
            self.assertIn("step 0", kv["last rejection"])
            self.assertFalse([m for m in solutions if m.step == 1], "a NaN was used")

            pub.publish(moments(0))  # the valid message for the same step is taken
            self.assertTrue(wait(lambda: [m for m in solutions if m.step == 1]))
            self.assertTrue(all(abs(m.lat) < 1.6 for m in solutions if m.step == 1))

            pub.publish(moments(0))  # again: a repeated step, time going backwards
            self.assertTrue(wait(lambda: last_status()[1].get("rejected messages") == "2"))
            self.assertIn("repeated step", last_status()[1]["last rejection"])

            pub.publish(moments(5))  # steps 1..4 lost: a gap stops the node
            node.wait(timeout=10)
            out = node.stdout.read()
            self.assertEqual(node.returncode, 1, out)
            self.assertIn("message gap on integrators/moments: expected step 1, got step 5",
                          out)
        finally:
            if node.poll() is None:
                node.kill()


class NodeDisappears(unittest.TestCase):
    def test_a_killed_node_is_named_and_results_stay(self):
        out = tempfile.mkdtemp(prefix="fai_disappear_")
        launch = subprocess.Popen(
            ["roslaunch", "free_azimuth_ins", "simulate.launch", "scenario:=" + LONG,
             "composed:=false", "output_dir:=" + out],
            stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True,
            start_new_session=True)
        try:
            csv = os.path.join(out, "results.csv")
            end = time.time() + 60
            while time.time() < end and (not os.path.exists(csv) or
                                         sum(1 for _ in open(csv)) < 5):
                time.sleep(0.2)
            self.assertTrue(os.path.exists(csv), "the run did not start")
            subprocess.run(["rosnode", "kill", "/pendulum_sensors"], check=True,
                           stdout=subprocess.DEVNULL)
            killed = time.time()
            summary = os.path.join(out, "summary.yaml")
            self.assertTrue(util.wait_for_file(summary, 40, newer_than=killed),
                            "no summary after the node was killed")
            reported_after = time.time() - killed
            s = util.read_summary(summary)
            self.assertEqual(s["interrupted"], "true")
            self.assertIn("stalled", s["note"])
            self.assertIn("pendulum", s["note"])  # names the missing input and its node
            self.assertIn("nothing publishes", s["note"])
            self.assertLess(reported_after, 30.0)
            rows = sum(1 for _ in open(csv)) - 1
            self.assertGreater(rows, 3)
            self.assertEqual(int(s["samples"]), rows)  # the summary matches what is on disk
            launch.wait(timeout=30)
            log = launch.stdout.read()
            self.assertIn("nothing publishes /pendulums/angles", log)  # the integrators say so
        finally:
            if launch.poll() is None:
                os.killpg(launch.pid, signal.SIGINT)
                launch.wait(timeout=30)


class NodeFaults(StartupErrors, MessageFaults, NodeDisappears):
    """All of the above (rostest runs one class)."""


if __name__ == "__main__":
    rospy.init_node("node_faults_test")
    rostest.rosrun(util.PKG, "node_faults", NodeFaults, sys.argv)
