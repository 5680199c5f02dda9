#!/usr/bin/python3
"""Rostest: the tf2 tree that view.launch publishes (robot_state_publisher_test style).

Frames (REP 105 names): earth (ECEF) -> base_link (the vehicle body, from the truth) -> the
gimbal rings -> platform -> housings, rotors, pendulums, ... (robot_state_publisher, from the
plant's and the pendulums' joint states); earth -> enu (local level at the true position);
earth -> platform_nav (the platform as the navigation computer believes it).

At every step the platform_visualizer drew (stamps of earth -> platform_nav), checks:
1. every link of the URDF has a transform from earth at that stamp;
2. the true platform reached through the gimbals agrees with platform_nav. Two independent
   paths: one composes C_BtoE of the truth with the plant's gimbal angles through the URDF's
   joint axes; the other is the computer's C_PtoE from the moments. In the ideal scheme of
   this fixture they differ by the scheme's own error (measured 8e-13 rad; 1e-6 m of
   position); the tolerance 1e-9 rad leaves room for the quaternion round trips and a less
   ideal fixture, while a wrong gimbal order, sign or axis would show the aircraft's roll and
   pitch (degrees);
3. platform_nav sits at the vehicle (within 1 mm: the position error is micrometres);
4. the platform is level: its z axis is enu's z within 1e-9 rad, and enu's z is the radial
   direction of base_link's origin (REP 103: East-North-Up).
"""
import math
import os
import sys
import time
import unittest
import xml.etree.ElementTree as ET

import numpy as np
import rospy
import rostest
import tf2_ros
from tf2_msgs.msg import TFMessage

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import suite_test_utils as util  # noqa: E402

ANGLE_TOL = 1e-9  # rad; see the docstring
POSITION_TOL = 1e-3  # m


def rotation(tf):
    q = tf.transform.rotation
    x, y, z, w = q.x, q.y, q.z, q.w
    return np.array([[1 - 2 * (y * y + z * z), 2 * (x * y - z * w), 2 * (x * z + y * w)],
                     [2 * (x * y + z * w), 1 - 2 * (x * x + z * z), 2 * (y * z - x * w)],
                     [2 * (x * z - y * w), 2 * (y * z + x * w), 1 - 2 * (x * x + y * y)]])


def translation(tf):
    t = tf.transform.translation
    return np.array([t.x, t.y, t.z])


def angle_of(C):
    """Rotation angle of C, accurate near 0 (acos of the trace alone resolves only ~1e-8)."""
    s = 0.5 * np.linalg.norm([C[2, 1] - C[1, 2], C[0, 2] - C[2, 0], C[1, 0] - C[0, 1]])
    return math.atan2(s, (np.trace(C) - 1.0) / 2.0)


def angle_between(a, b):
    return math.atan2(np.linalg.norm(np.cross(a, b)), a @ b)


class ViewTf(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        cls.buffer = tf2_ros.Buffer(cache_time=rospy.Duration(3600))
        cls.listener = tf2_ros.TransformListener(cls.buffer)
        cls.stamps = []
        cls.sub = rospy.Subscriber("/tf", TFMessage, cls.on_tf, queue_size=1000)
        links = ET.fromstring(rospy.get_param("/robot_description")).findall("link")
        cls.links = [l.get("name") for l in links]
        # Until the run has ended: the visualizer's last picture is at the last step (600 s),
        # or it says the suite has stopped (stamps stop coming).
        end = time.time() + 120
        last_count, quiet_since = 0, time.time()
        while time.time() < end:
            if cls.stamps and cls.stamps[-1].to_sec() >= 600.0 - 1e-6:
                break
            if len(cls.stamps) != last_count:
                last_count, quiet_since = len(cls.stamps), time.time()
            elif cls.stamps and time.time() - quiet_since > 10.0:
                break
            time.sleep(0.1)

    @classmethod
    def on_tf(cls, msg):
        for t in msg.transforms:
            if t.child_frame_id == "platform_nav":
                cls.stamps.append(t.header.stamp)

    def checked_stamps(self):
        self.assertGreaterEqual(len(self.stamps), 10, "too few pictures drawn")
        # The run is over (setUpClass): what is not in the buffer now will not come. (No
        # waiting lookups: they wait in simulated time, which stopped with the run.)
        return [s for s in self.stamps
                if self.buffer.can_transform("earth", "pendulum_8", s)
                and self.buffer.can_transform("earth", "housing_5", s)]

    def test_every_link_in_the_tree(self):
        stamps = self.checked_stamps()
        self.assertGreaterEqual(len(stamps), 10)
        self.assertGreaterEqual(len(self.links), 20)
        for s in stamps[:: max(1, len(stamps) // 5)]:
            for link in self.links:
                self.assertTrue(self.buffer.can_transform("earth", link, s),
                                "no transform earth -> %s at t = %.2f" % (link, s.to_sec()))

    def test_true_platform_matches_the_computers(self):
        stamps = self.checked_stamps()
        self.assertGreaterEqual(len(stamps), 10)
        worst_angle, worst_pos, worst_tilt, max_roll = 0.0, 0.0, 0.0, 0.0
        for s in stamps:
            platform = self.buffer.lookup_transform("earth", "platform", s)
            nav = self.buffer.lookup_transform("earth", "platform_nav", s)
            body = self.buffer.lookup_transform("earth", "base_link", s)
            enu = self.buffer.lookup_transform("earth", "enu", s)
            C_PtoE, C_PnavToE = rotation(platform), rotation(nav)
            worst_angle = max(worst_angle, angle_of(C_PtoE.T @ C_PnavToE))
            worst_pos = max(worst_pos, np.linalg.norm(translation(nav) - translation(body)))
            # The body does roll and pitch away from the level (the check has teeth).
            C_BtoE, C_GtoE = rotation(body), rotation(enu)
            max_roll = max(max_roll, angle_between(C_BtoE[:, 2], C_GtoE[:, 2]))
            # Level: platform z = enu z = radial direction of the vehicle.
            worst_tilt = max(worst_tilt, angle_between(C_PtoE[:, 2], C_GtoE[:, 2]))
            r = translation(body)
            self.assertLess(np.linalg.norm(C_GtoE[:, 2] - r / np.linalg.norm(r)), ANGLE_TOL)
            self.assertLess(np.linalg.norm(translation(enu) - r), POSITION_TOL)
        print("view_tf: %d stamps, platform vs platform_nav %.3g rad, position %.3g m, platform "
              "tilt %.3g rad, body tilt up to %.3g deg" % (len(stamps), worst_angle, worst_pos,
                                                           worst_tilt, math.degrees(max_roll)))
        self.assertLess(worst_tilt, ANGLE_TOL)
        self.assertLess(worst_angle, ANGLE_TOL)
        self.assertLess(worst_pos, POSITION_TOL)
        self.assertGreater(math.degrees(max_roll), 3.0)


if __name__ == "__main__":
    rospy.init_node("test_view_tf")
    rostest.rosrun(util.PKG, "view_tf", ViewTf)
