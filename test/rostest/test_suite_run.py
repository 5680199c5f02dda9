#!/usr/bin/python3
"""Rostest: the suite runs a scenario end to end.

Checks that the graph comes up, that every loop topic carries one message per step (per output
sample for the *_sample topics) with consecutive sequence numbers and simulated time stamps
t = k h, that the standard messages (JointState, NavSatFix) come at the output rate, and that
the run's results.csv is byte-identical to the library's batch run of the same scenario.
Parameters (~): scenario, output_dir, mode (composed | separate), timeout.
"""
import os
import sys
import threading
import time
import unittest

import rosgraph
import rospy
import rostest
from diagnostic_msgs.msg import DiagnosticArray
from sensor_msgs.msg import JointState, NavSatFix

from free_azimuth_ins.msg import (CorrectionMoments, LoopProgress, NavigationErrors,
                                  NavigationSolution, PendulumAngles, PlatformState,
                                  VehicleTruth)

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import suite_test_utils as util  # noqa: E402


class Topic:
    def __init__(self, name, cls):
        self.name, self.steps, self.stamps = name, [], []
        self.lock = threading.Lock()
        rospy.Subscriber(name, cls, self.cb, queue_size=1000000, tcp_nodelay=True)

    def cb(self, m):
        with self.lock:
            self.steps.append(m.step)
            self.stamps.append(m.header.stamp.to_sec())


class SuiteRunTest(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        rospy.init_node("suite_run_test")
        cls.scenario = rospy.get_param("~scenario")
        cls.out = rospy.get_param("~output_dir")
        cls.mode = rospy.get_param("~mode")
        cls.timeout = rospy.get_param("~timeout", 120.0)
        cls.started = time.time()
        # The graph, before we subscribe: until then the suite's gated publishers hold every
        # message, so the composed suite cannot have finished (and left) yet.
        cls.publishers = cls.wait_for_graph()
        # This node subscribes to every gated topic: the suite is told it is "recorded"
        # (/free_azimuth_ins/recording), so no message goes out before we are connected.
        cls.topics = {
            "truth": Topic("/vehicle/truth", VehicleTruth),
            "truth_sample": Topic("/vehicle/truth_sample", VehicleTruth),
            "platform": Topic("/platform/state", PlatformState),
            "platform_sample": Topic("/platform/state_sample", PlatformState),
            "angles": Topic("/pendulums/angles", PendulumAngles),
            "angles_sample": Topic("/pendulums/angles_sample", PendulumAngles),
            "moments": Topic("/integrators/moments", CorrectionMoments),
            "moments_sample": Topic("/integrators/moments_sample", CorrectionMoments),
            "nav": Topic("/nav/solution", NavigationSolution),
            "nav_sample": Topic("/nav/solution_sample", NavigationSolution),
            "errors": Topic("/monitor/errors", NavigationErrors),
        }
        import yaml
        if yaml.safe_load(open(cls.scenario)).get("navigation", {}).get("form") == \
                "known_course":
            from free_azimuth_ins.msg import PlatformCourse
            cls.topics["course"] = Topic("/monitor/course", PlatformCourse)
        cls.joints, cls.fixes, cls.diag = [], [], []
        rospy.Subscriber("/joint_states", JointState, lambda m: cls.joints.append(m))
        rospy.Subscriber("/nav/fix", NavSatFix, lambda m: cls.fixes.append(m))
        cls.truth_fixes, cls.progress = [], []
        rospy.Subscriber("/vehicle/fix", NavSatFix, lambda m: cls.truth_fixes.append(m))
        rospy.Subscriber("/platform/progress", LoopProgress, lambda m: cls.progress.append(m))
        rospy.Subscriber("/diagnostics", DiagnosticArray, lambda m: cls.diag.append(m))
        cls.last_step, cls.stride, cls.h = util.scenario_steps(cls.scenario)
        # Acknowledge what has arrived, as a recorder does, so that the suite neither runs
        # ahead of this (slow, Python) consumer nor ends while messages are still on the way.
        cls.ack = rospy.Publisher("/free_azimuth_ins/consumer_progress", LoopProgress,
                                  queue_size=10, tcp_nodelay=True)
        # Wall time: with /use_sim_time a rospy.Timer would wait for /clock, which waits for us.
        def ack_loop():
            while not rospy.is_shutdown():
                cls.acknowledge()
                time.sleep(0.02)
        threading.Thread(target=ack_loop, daemon=True).start()
        summary = os.path.join(cls.out, "summary.yaml")
        cls.finished = util.wait_for_file(summary, cls.timeout, newer_than=cls.started)
        time.sleep(1.0)  # the last messages on their way
        cls.summary = util.read_summary(summary) if cls.finished else {}

    @classmethod
    def acknowledge(cls):
        done = cls.last_step
        for key, t in cls.topics.items():
            with t.lock:
                last = t.steps[-1] if t.steps else -1
            if key.endswith("_sample") or key == "errors":
                # Up to the next sample due, or the end once the last sample is in.
                last = cls.last_step if last == cls.last_step else last + cls.stride - 1
            done = min(done, last)
        if done >= 0:
            cls.ack.publish(LoopProgress(step=done, node="suite_run_test"))

    LOOP_TOPICS = ("/vehicle/truth", "/platform/state", "/pendulums/angles",
                   "/integrators/moments", "/nav/solution", "/monitor/errors")

    @classmethod
    def wait_for_graph(cls):
        master = rosgraph.Master("/suite_run_test")
        end = time.time() + 60.0
        while time.time() < end:
            pubs = {t: n for t, n in master.getSystemState()[0]}
            if all(t in pubs for t in cls.LOOP_TOPICS):
                return pubs
            time.sleep(0.1)
        return pubs

    def test_graph_came_up(self):
        pubs = self.publishers
        for topic in self.LOOP_TOPICS:
            self.assertIn(topic, pubs, "no publisher of %s" % topic)
        if self.mode == "separate":
            self.assertEqual(pubs["/platform/state"], ["/gyro_platform"])
            self.assertEqual(pubs["/integrators/moments"], ["/correction_integrators"])
        else:
            self.assertEqual(pubs["/platform/state"], ["/free_azimuth_ins_suite"])

    def test_run_finished(self):
        self.assertTrue(self.finished, "no summary.yaml within %.0f s" % self.timeout)
        self.assertEqual(self.summary.get("interrupted"), "false", self.summary)
        self.assertEqual(int(self.summary["steps"]), self.last_step + 1)

    def check_sequence(self, key, steps, first=0):
        t = self.topics[key]
        with t.lock:
            got = list(t.steps)
            stamps = list(t.stamps)
        self.assertEqual(got, steps, "%s: %d messages, expected %d (first differences: %s)" % (
            t.name, len(got), len(steps),
            [(a, b) for a, b in zip(got, steps) if a != b][:3]))
        for k, s in zip(got, stamps):
            self.assertAlmostEqual(s, k * self.h, delta=1e-6, msg="%s step %d" % (t.name, k))

    def sample_steps(self):
        s = list(range(0, self.last_step + 1, self.stride))
        if s[-1] != self.last_step:
            s.append(self.last_step)
        return s

    def test_every_step_topics(self):
        every = list(range(self.last_step + 1))
        for key in ("truth", "platform", "angles", "moments", "nav", "course"):
            if key in self.topics:
                self.check_sequence(key, every)

    def test_sample_topics(self):
        for key in ("truth_sample", "platform_sample", "angles_sample", "moments_sample",
                    "nav_sample", "errors"):
            self.check_sequence(key, self.sample_steps())

    def test_standard_messages(self):
        n = len(self.sample_steps())
        self.assertEqual(len(self.fixes), n)
        self.assertEqual(len(self.truth_fixes), n)
        self.assertEqual(self.progress[-1].step, self.last_step)
        names = set()
        for j in self.joints:
            names.update(j.name)
        self.assertEqual(names, {"outer_gimbal_joint", "middle_gimbal_joint",
                                 "inner_gimbal_joint", "housing_1_joint", "housing_3_joint",
                                 "housing_5_joint", "pendulum_7_joint", "pendulum_8_joint"})
        self.assertTrue(any(s.name.startswith("free_azimuth_ins: ") for a in self.diag
                            for s in a.status), "nothing on /diagnostics")

    def test_results_equal_the_library_batch_run(self):
        self.assertTrue(self.finished)
        lib = util.run_library(self.scenario)
        self.assertTrue(util.same_file(os.path.join(lib, "results.csv"),
                                       os.path.join(self.out, "results.csv")),
                        "results.csv of the %s suite differs from the library's" % self.mode)
        ours, theirs = self.summary, util.read_summary(os.path.join(lib, "summary.yaml"))
        for k in ("steps", "samples", "max_position_error_m", "final_position_error_m",
                  "max_tilt_rad", "max_azimuth_error_rad", "nav_invalid_samples"):
            self.assertEqual(ours[k], theirs[k], "summary.yaml %s" % k)


if __name__ == "__main__":
    rostest.rosrun(util.PKG, "test_suite_run", SuiteRunTest, sys.argv)
