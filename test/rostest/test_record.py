#!/usr/bin/python3
"""Rostest: what simulate --record (simulate.launch record:=true) writes.

1. The short ship fixture's bag holds, on every per-step topic, one message per step with the
   steps 0..N in order (N + 1 = 12001 messages); on every *_sample topic and on the monitor's
   errors and the fixes one per output sample (N / stride + 1); joint states of both
   publishers every output sample; and the scenario beside it.
2. Two recordings of the same scenario are byte-identical files.
3. Ctrl-C (SIGINT to the process group, as a terminal sends it) during a 1 h recording leaves
   a bag that opens without reindexing, whose per-step topics hold consecutive steps from 0
   with nothing missing, and a summary that says the run was interrupted.
Each run starts its own master (scripts/simulate).
"""
import os
import signal
import subprocess
import sys
import tempfile
import time
import unittest

import rosbag
import rospy
import rostest

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import suite_test_utils as util  # noqa: E402

SHORT = util.package_path("test", "fixtures", "short_ship.yaml")
LONG = util.package_path("test", "fixtures", "long_ship.yaml")
STEP_TOPICS = ["/vehicle/truth", "/platform/state", "/pendulums/angles",
               "/integrators/moments", "/nav/solution"]
SAMPLE_TOPICS = ["/vehicle/truth_sample", "/platform/state_sample", "/pendulums/angles_sample",
                 "/integrators/moments_sample", "/nav/solution_sample", "/monitor/errors",
                 "/vehicle/fix", "/nav/fix"]


def record(scenario, out):
    subprocess.run([util.package_path("scripts", "simulate"), scenario, "--output", out,
                    "--record", "--quiet"], check=True, stdout=subprocess.DEVNULL)
    return os.path.join(out, "run.bag")


def steps_by_topic(bag_path, topics):
    out = {t: [] for t in topics}
    with rosbag.Bag(bag_path) as bag:
        for topic, m, _ in bag.read_messages(topics=topics):
            out[topic].append(m.step if hasattr(m, "step") else round(m.header.stamp.to_sec(), 6))
    return out


class Record(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        cls.dir = tempfile.mkdtemp(prefix="fai_record_")
        cls.bag = record(SHORT, os.path.join(cls.dir, "a"))
        cls.last, cls.stride, cls.h = util.scenario_steps(SHORT)

    def test_counts_per_topic(self):
        with rosbag.Bag(self.bag) as bag:
            info = bag.get_type_and_topic_info().topics
        samples = self.last // self.stride + 1
        for t in STEP_TOPICS:
            self.assertEqual(info[t].message_count, self.last + 1, t)
        for t in SAMPLE_TOPICS:
            self.assertEqual(info[t].message_count, samples, t)
        self.assertEqual(info["/joint_states"].message_count, 2 * samples)  # plant, pendulums
        steps = steps_by_topic(self.bag, STEP_TOPICS)
        for t in STEP_TOPICS:
            self.assertEqual(steps[t], list(range(self.last + 1)), t)
        self.assertTrue(os.path.exists(self.bag + ".scenario.yaml"))

    def test_two_recordings_are_identical(self):
        again = record(SHORT, os.path.join(self.dir, "b"))
        self.assertTrue(util.same_file(self.bag, again), "the bags differ")

    def test_ctrl_c_leaves_a_valid_bag(self):
        out = os.path.join(self.dir, "interrupted")
        bag = os.path.join(out, "run.bag")
        p = subprocess.Popen([util.package_path("scripts", "simulate"), LONG, "--output", out,
                              "--record", "--quiet"], stdout=subprocess.DEVNULL,
                             stderr=subprocess.STDOUT, start_new_session=True)
        try:
            end = time.time() + 120
            while time.time() < end and not (os.path.exists(bag + ".active") and
                                              os.path.getsize(bag + ".active") > 2e6) and \
                    not (os.path.exists(bag) and os.path.getsize(bag) > 2e6):
                time.sleep(0.2)
            self.assertIsNone(p.poll(), "the run ended before it could be interrupted")
            os.killpg(p.pid, signal.SIGINT)
            p.wait(timeout=60)
        finally:
            if p.poll() is None:
                os.killpg(p.pid, signal.SIGKILL)
        self.assertTrue(os.path.exists(bag), "no bag after Ctrl-C")
        steps = steps_by_topic(bag, STEP_TOPICS)  # opens without reindexing, or raises
        last, _, _ = util.scenario_steps(LONG)
        for t in STEP_TOPICS:
            s = steps[t]
            self.assertGreater(len(s), 100, t)
            self.assertLess(len(s), last + 1, "%s: the run was not interrupted" % t)
            self.assertEqual(s, list(range(len(s))), "%s: steps missing or out of order" % t)
        summary = util.read_summary(os.path.join(out, "summary.yaml"))
        self.assertEqual(summary.get("interrupted"), "true", summary)


if __name__ == "__main__":
    rospy.init_node("test_record", anonymous=True)
    rostest.rosrun(util.PKG, "record", Record)
