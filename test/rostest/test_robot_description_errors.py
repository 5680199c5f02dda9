#!/usr/bin/python3
"""Rostest: the platform_visualizer's start-up checks of robot_description.

Each case starts the node alone with a robot description derived from the package's URDF and
requires exit code 2 (a configuration error) and a message that names the parameter and the
joint, link or reason. The control case (the URDF as shipped) must start: the node is then
stopped by the test, so the checks are shown to pass a good description and not just to fail
everything.
"""
import os
import re
import signal
import subprocess
import sys
import time
import unittest

import rospy
import rostest
from visualization_msgs.msg import MarkerArray

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import suite_test_utils as util  # noqa: E402

URDF = util.package_path("urdf", "free_azimuth_platform.urdf")
SCENARIO = util.package_path("test", "fixtures", "watch_aircraft.yaml")


def node_cmd(name, args=()):
    return [util.library_binary("platform_visualizer"), "__name:=" + name] + list(args)


def run(name, args=(), timeout=30):
    """(exit code, output) of a node that must stop by itself."""
    p = subprocess.run(node_cmd(name, args), stdout=subprocess.PIPE, stderr=subprocess.STDOUT,
                       text=True, timeout=timeout)
    return p.returncode, p.stdout


class RobotDescriptionErrors(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        with open(URDF) as f:
            cls.urdf = f.read()

    def setUp(self):
        rospy.set_param("/free_azimuth_ins/scenario", SCENARIO)
        rospy.set_param("/robot_description", self.urdf)

    def expect_error(self, name, parts, args=()):
        code, out = run(name, args)
        self.assertEqual(code, 2, out)
        for part in parts:
            self.assertIn(part, out)

    def test_good_description_starts(self):
        p = subprocess.Popen(node_cmd("viz_good"), stdout=subprocess.DEVNULL,
                             stderr=subprocess.STDOUT)
        try:
            # Up once it advertises its markers (the last step of its set-up), unless it exits.
            end = time.time() + 30
            up = False
            while time.time() < end and p.poll() is None and not up:
                up = any(t == "/viz_good/globe" for t, _ in rospy.get_published_topics())
                time.sleep(0.1)
            self.assertTrue(up, "the node did not start on a good description (exit code %s)"
                            % p.poll())
        finally:
            p.send_signal(signal.SIGINT)
            p.wait(timeout=20)

    def test_without_the_suite_the_views_say_what_is_missing(self):
        # rviz shows the status text; here it is read from the markers themselves.
        texts = []
        subs = [rospy.Subscriber("/viz_wait/" + t, MarkerArray,
                                 lambda a: texts.extend(m.text for m in a.markers if m.text))
                for t in ("close_up", "globe")]
        p = subprocess.Popen(node_cmd("viz_wait"), stdout=subprocess.DEVNULL,
                             stderr=subprocess.STDOUT)
        try:
            want = "waiting for vehicle/truth (nothing publishes it)"
            end = time.time() + 30
            while time.time() < end and p.poll() is None and \
                    sum(want in t for t in texts) < 2:
                time.sleep(0.1)
            self.assertGreaterEqual(sum(want in t for t in texts), 2, texts[-3:])
        finally:
            for sub in subs:
                sub.unregister()
            p.send_signal(signal.SIGINT)
            p.wait(timeout=20)

    def test_missing(self):
        rospy.delete_param("/robot_description")
        self.expect_error("viz_missing", ["/robot_description", "(missing)", "is required"])

    def test_not_text(self):
        rospy.set_param("/robot_description", 42)
        self.expect_error("viz_number", ["/robot_description", "must be the URDF's XML"])

    def test_malformed_xml(self):
        rospy.set_param("/robot_description", self.urdf[: len(self.urdf) // 2])
        self.expect_error("viz_cut", ["/robot_description", "not a valid URDF",
                                      "the URDF parser says"])

    def test_not_a_robot(self):
        rospy.set_param("/robot_description", "<robot_x name='p'/>")
        self.expect_error("viz_notrobot", ["/robot_description", "not a valid URDF"])

    def test_joint_the_suite_does_not_publish(self):
        # housing_5 renamed: the suite's housing_5_joint is missing and the new movable
        # joint is driven by nobody.
        bad = self.urdf.replace('name="housing_5_joint"', 'name="housing_five_joint"')
        self.assertNotEqual(bad, self.urdf)
        rospy.set_param("/robot_description", bad)
        self.expect_error("viz_rename", ["/robot_description", "joint 'housing_five_joint'",
                                         "does not publish"])

    def test_published_joint_is_a_mimic(self):
        # A mimic instead of a driven joint: published by the suite, but not movable here.
        bad = re.sub(r'(<joint name="pendulum_8_joint" type="revolute">)',
                     r'\1<mimic joint="pendulum_7_joint"/>', self.urdf)
        self.assertNotEqual(bad, self.urdf)
        rospy.set_param("/robot_description", bad)
        self.expect_error("viz_mimic", ["joint 'pendulum_8_joint'", "fixed or a mimic"])

    def test_wrong_prefix(self):
        self.expect_error("viz_prefix", ["joint 'housing_1_joint'", "~joint_prefix 'ins_'",
                                         "ins_outer_gimbal_joint"], ["_joint_prefix:=ins_",
                                                     "_base_frame:=base_link",
                                                     "_platform_frame:=platform"])

    def test_wrong_root(self):
        self.expect_error("viz_root", ["root link 'base_link'", "~base_frame 'vehicle'"],
                          ["_base_frame:=vehicle"])

    def test_bad_frame_parameter(self):
        self.expect_error("viz_frame", ["/viz_frame/globe_frame", "'/globe'",
                                        "must be a tf2 frame name"], ["_globe_frame:=/globe"])


if __name__ == "__main__":
    rospy.init_node("test_robot_description_errors")
    rostest.rosrun(util.PKG, "robot_description_errors", RobotDescriptionErrors)
