#!/usr/bin/python3
"""Rostest: the suite's outputs in standard ROS messages (composed, the short rolling ship).

Frames (REP 103/105): earth (ECEF) -> base_link (the body from the truth: x forward, y left,
z up), earth -> enu (East-North-Up at the true position), both from vehicle_motion; earth ->
platform_true (the plant's attitude, gyro_platform); earth -> platform_nav (the platform as
the navigation computer believes it). nav/attitude (sensor_msgs/Imu: orientation of base_link
relative to ENU at the computed position, REP 145) and nav/odom (nav_msgs/Odometry: pose of
base_link in earth), from nav_error_monitor, at the sample steps.

The truth to compare with is independent of the code under test: vehicle/truth_sample's C_BtoE
and n_E, vehicle/fix and nav/fix (degrees), ENU built here from latitude and longitude.
Tolerances: positions 1e-6 m (the fixes' degrees round trip: 1e-16 of R = 6.4e-10 m); angles
1e-9 rad: in this ideal scheme the platform's error is ~1e-12 rad and the computed position's
~1e-6 m / R = 2e-13 rad, while a wrong frame, sign or gimbal order would show the ship's roll
(3 deg) or heading. Then the suite runs again with publish_tf false: no /tf at all while the
fixes and the attitude still come.
"""
import math
import os
import subprocess
import sys
import threading
import time
import unittest

import numpy as np
import rospy
import rostest
import tf2_ros
from free_azimuth_ins.msg import LoopProgress, VehicleTruth
from nav_msgs.msg import Odometry
from sensor_msgs.msg import Imu, NavSatFix
from tf2_msgs.msg import TFMessage

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import suite_test_utils as util  # noqa: E402

ANGLE_TOL = 1e-9  # rad; see the docstring
POSITION_TOL = 1e-6  # m
R = 6371000.0  # the fixture's sphere (earth.R default; checked against n_E below)


def quat_matrix(q):
    x, y, z, w = q.x, q.y, q.z, q.w
    return np.array([[1 - 2 * (y * y + z * z), 2 * (x * y - z * w), 2 * (x * z + y * w)],
                     [2 * (x * y + z * w), 1 - 2 * (x * x + z * z), 2 * (y * z - x * w)],
                     [2 * (x * z - y * w), 2 * (y * z + x * w), 1 - 2 * (x * x + y * y)]])


def angle_of(C):
    """Rotation angle of C, accurate near 0."""
    s = 0.5 * np.linalg.norm([C[2, 1] - C[1, 2], C[0, 2] - C[2, 0], C[1, 0] - C[0, 1]])
    return math.atan2(s, (np.trace(C) - 1.0) / 2.0)


def up(lat, lon):
    return np.array([math.cos(lat) * math.cos(lon), math.cos(lat) * math.sin(lon), math.sin(lat)])


def enu_to_earth(lat, lon):
    """Columns East, North, Up in ECEF."""
    e = np.array([-math.sin(lon), math.cos(lon), 0.0])
    n = np.array([-math.sin(lat) * math.cos(lon), -math.sin(lat) * math.sin(lon), math.cos(lat)])
    return np.column_stack([e, n, up(lat, lon)])


def fix_latlon(m):
    return math.radians(m.latitude), math.radians(m.longitude)


class Run:
    """What one run of the suite published, by stamp (s)."""

    def __init__(self):
        self.lock = threading.Lock()
        self.truth, self.fix, self.nav_fix, self.imu, self.odom = {}, {}, {}, {}, {}
        self.tf_messages = 0
        self.last_truth_step = -1


class RosOutputs(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        rospy.init_node("ros_outputs_test")
        cls.scenario = rospy.get_param("~scenario")
        cls.last_step, cls.stride, cls.h = util.scenario_steps(cls.scenario)
        cls.buffer = tf2_ros.Buffer(cache_time=rospy.Duration(3600))
        cls.cur = Run()
        by_stamp = lambda store: lambda m: cls.store(store, m)  # noqa: E731
        subs = [rospy.Subscriber("/tf", TFMessage, cls.on_tf, queue_size=1000),
                rospy.Subscriber("/vehicle/fix", NavSatFix, by_stamp("fix"), queue_size=1000),
                rospy.Subscriber("/nav/fix", NavSatFix, by_stamp("nav_fix"), queue_size=1000),
                rospy.Subscriber("/nav/attitude", Imu, by_stamp("imu"), queue_size=1000),
                rospy.Subscriber("/nav/odom", Odometry, by_stamp("odom"), queue_size=1000)]
        # Connected to all of these before the gate topic: the suite sends nothing before the
        # gate (vehicle/truth_sample, "recorded") has this node, so nothing is missed.
        cls.wait(lambda: all(s.get_num_connections() > 0 for s in subs), 60, "the suite's topics")
        cls.truth_sub = rospy.Subscriber("/vehicle/truth_sample", VehicleTruth, cls.on_truth,
                                         queue_size=1000)
        cls.ack = rospy.Publisher("/free_azimuth_ins/consumer_progress", LoopProgress,
                                  queue_size=10, tcp_nodelay=True)

        def ack_loop():  # wall time: rospy timers would wait for /clock
            while not rospy.is_shutdown():
                with cls.cur.lock:
                    s = cls.cur.last_truth_step
                if s >= 0:
                    done = cls.last_step if s == cls.last_step else s + cls.stride - 1
                    try:
                        cls.ack.publish(LoopProgress(step=done, node="ros_outputs_test"))
                    except rospy.ROSException:
                        return  # shutting down
                time.sleep(0.02)
        threading.Thread(target=ack_loop, daemon=True).start()
        cls.samples = cls.last_step // cls.stride + (1 if cls.last_step % cls.stride else 0) + 1
        cls.wait(cls.run_complete, 120, "the first run's samples")
        cls.first = cls.cur

    @classmethod
    def run_complete(cls):
        with cls.cur.lock:
            return (len(cls.cur.fix) >= cls.samples and len(cls.cur.odom) >= cls.samples and
                    len(cls.cur.imu) >= cls.samples and len(cls.cur.truth) >= cls.samples)

    @classmethod
    def wait(cls, condition, timeout, what):
        end = time.time() + timeout
        while time.time() < end and not rospy.is_shutdown():
            if condition():
                return
            time.sleep(0.05)
        raise AssertionError("timed out waiting for " + what)

    @classmethod
    def store(cls, name, m):
        with cls.cur.lock:
            getattr(cls.cur, name)[m.header.stamp.to_sec()] = m

    @classmethod
    def on_truth(cls, m):
        with cls.cur.lock:
            cls.cur.truth[m.header.stamp.to_sec()] = m
            cls.cur.last_truth_step = max(cls.cur.last_truth_step, m.step)

    @classmethod
    def on_tf(cls, m):
        with cls.cur.lock:
            cls.cur.tf_messages += 1
        for t in m.transforms:
            cls.buffer.set_transform(t, "suite")

    def lookup(self, child, stamp):
        return self.buffer.lookup_transform("earth", child, rospy.Time.from_sec(stamp))

    def sample_stamps(self):
        # t = 0 is tf2's "latest": the samples after it.
        return sorted(s for s in self.first.truth if s > 0)

    def test_1_tf_truth(self):
        stamps = self.sample_stamps()
        self.assertGreaterEqual(len(stamps), self.samples - 1)
        max_roll = 0.0
        for s in stamps:
            truth, fix = self.first.truth[s], self.first.fix[s]
            lat, lon = fix_latlon(fix)
            n_E = np.array([truth.n_E.x, truth.n_E.y, truth.n_E.z])
            self.assertLess(np.linalg.norm(n_E - up(lat, lon)), 1e-12)  # the fix is the truth
            C_BtoE = np.array(truth.C_BtoE).reshape(3, 3)
            base = self.lookup("base_link", s)
            r = base.transform.translation
            self.assertLess(np.linalg.norm(np.array([r.x, r.y, r.z]) - R * up(lat, lon)),
                            POSITION_TOL, "earth -> base_link at t = %g" % s)
            self.assertLess(angle_of(quat_matrix(base.transform.rotation).T @ C_BtoE), ANGLE_TOL)
            enu = self.lookup("enu", s)
            r = enu.transform.translation
            self.assertLess(np.linalg.norm(np.array([r.x, r.y, r.z]) - R * up(lat, lon)),
                            POSITION_TOL)
            self.assertLess(angle_of(quat_matrix(enu.transform.rotation).T @ enu_to_earth(lat, lon)),
                            ANGLE_TOL, "earth -> enu at t = %g" % s)
            C_BtoG = enu_to_earth(lat, lon).T @ C_BtoE
            max_roll = max(max_roll, abs(math.atan2(C_BtoG[2, 1], C_BtoG[2, 2])))
        # The comparison is not trivial: the ship rolls (3 deg amplitude, sampled every 5 s).
        self.assertGreater(max_roll, math.radians(0.5))

    def test_2_platforms(self):
        """platform_true (the plant) and platform_nav (the computer) agree and are level."""
        for s in self.sample_stamps():
            lat, lon = fix_latlon(self.first.fix[s])
            true = self.lookup("platform_true", s)
            nav = self.lookup("platform_nav", s)
            C_true, C_nav = quat_matrix(true.transform.rotation), quat_matrix(nav.transform.rotation)
            self.assertLess(angle_of(C_true.T @ C_nav), ANGLE_TOL, "t = %g" % s)
            z = C_true[:, 2]
            self.assertLess(math.atan2(np.linalg.norm(np.cross(z, up(lat, lon))), z @ up(lat, lon)),
                            ANGLE_TOL)
            r = true.transform.translation
            self.assertLess(np.linalg.norm(np.array([r.x, r.y, r.z]) - R * up(lat, lon)),
                            POSITION_TOL)

    def test_3_attitude(self):
        """nav/attitude: the true body attitude to ENU (the ideal scheme); REP 145 fields."""
        stamps = sorted(self.first.imu)
        self.assertGreaterEqual(len(stamps), self.samples)
        for s in stamps:
            m = self.first.imu[s]
            self.assertEqual(m.header.frame_id, "base_link")
            self.assertEqual(m.angular_velocity_covariance[0], -1.0)
            self.assertEqual(m.linear_acceleration_covariance[0], -1.0)
            self.assertEqual(list(m.orientation_covariance), [0.0] * 9)  # unknown
            lat, lon = fix_latlon(self.first.fix[s])
            C_BtoE = np.array(self.first.truth[s].C_BtoE).reshape(3, 3)
            C_BtoG = enu_to_earth(lat, lon).T @ C_BtoE
            self.assertLess(angle_of(quat_matrix(m.orientation).T @ C_BtoG), ANGLE_TOL,
                            "t = %g" % s)

    def test_4_odometry(self):
        """nav/odom: at nav/fix on the sphere, the body's attitude, no twist."""
        # nav/fix of t_0 goes out before anything can connect (nothing waits for it).
        stamps = sorted(s for s in self.first.odom if s in self.first.nav_fix)
        self.assertGreaterEqual(len(self.first.odom), self.samples)
        self.assertGreaterEqual(len(stamps), self.samples - 1)
        for s in stamps:
            m = self.first.odom[s]
            self.assertEqual((m.header.frame_id, m.child_frame_id), ("earth", "base_link"))
            lat, lon = fix_latlon(self.first.nav_fix[s])
            p = m.pose.pose.position
            self.assertLess(np.linalg.norm(np.array([p.x, p.y, p.z]) - R * up(lat, lon)),
                            POSITION_TOL, "t = %g" % s)
            C_BtoE = np.array(self.first.truth[s].C_BtoE).reshape(3, 3)
            self.assertLess(angle_of(quat_matrix(m.pose.pose.orientation).T @ C_BtoE), ANGLE_TOL)
            self.assertEqual([m.twist.covariance[7 * i] for i in range(6)], [-1.0] * 6)

    def test_5_tf_off(self):
        """publish_tf false on the three nodes: the run publishes everything but /tf."""
        # The first run's process has left (its monitor ended the run once acknowledged).
        self.wait(lambda: self.truth_sub.get_num_connections() == 0, 60, "the first run to end")
        for node in ("vehicle_motion", "gyro_platform", "navigation_computer"):
            rospy.set_param("/%s/publish_tf" % node, False)
        with self.first.lock:
            type(self).cur = Run()
        proc = subprocess.Popen([util.library_binary("composed_suite")])
        try:
            # To its end (the monitor leaves once this node has acknowledged the last step).
            self.assertEqual(proc.wait(timeout=120), 0)
        finally:
            if proc.poll() is None:
                proc.terminate()
                proc.wait(timeout=10)
        end = self.last_step * self.h
        self.assertGreaterEqual(self.first.tf_messages, self.samples)  # the first run's
        # The second run's late outputs arrived (the vehicle paces on this node's
        # acknowledgements, so the end of the run comes well after every connection).
        self.assertGreater(max(self.cur.fix, default=0.0), end - 1e-6)
        self.assertGreater(max(self.cur.imu, default=0.0), end - 1e-6)
        self.assertEqual(self.cur.tf_messages, 0)


if __name__ == "__main__":
    rostest.rosrun("free_azimuth_ins", "ros_outputs", RosOutputs)
