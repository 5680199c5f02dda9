#!/usr/bin/python3
"""Tests for scripts/bag_to_track (rosbag of sensor_msgs/NavSatFix -> track file).

    /usr/bin/python3 test/test_bag_to_track.py [-v] [--junit-xml FILE]     (from the package)

Writes small bags with rosbag's Python API (Debian's python3-rosbag, no roscore), converts them
and checks the track file line by line; the tracks are then loaded by the C++ loader through
`simulate_library <scenario> --check` on a scenario written beside them (route type
track_file), which needs the built package (build/devel): those tests are skipped without it.
"""

import math
import os
import shutil
import subprocess
import sys
import tempfile
import unittest

import rosbag
from genpy import Time
from geometry_msgs.msg import QuaternionStamped
from sensor_msgs.msg import NavSatFix, NavSatStatus
from std_msgs.msg import String

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.abspath(os.path.join(HERE, ".."))
TOOL = os.path.join(ROOT, "scripts", "bag_to_track")
sys.path.insert(0, HERE)
from devel_space import devel_prefix  # noqa: E402

DEVEL = devel_prefix(ROOT)  # <ws>/devel in a catkin workspace, else build/devel
SIMULATE_LIBRARY = os.path.join(DEVEL, "lib", "free_azimuth_ins", "simulate_library")
NO_BUILD = "the package is not built (no %s): run make -C build first" % SIMULATE_LIBRARY

R = 6371000.0
T0 = 1714557600  # s, absolute (Unix) stamps as a receiver writes them
DT_NS = 250000000  # 4 Hz


def fix(k, lat=None, lon=None, alt=None, status=NavSatStatus.STATUS_FIX, stamp_ns=None):
    """Fix k of a track due North at 5 m/s from 45 N 10 E, 4 Hz from T0."""
    m = NavSatFix()
    ns = k * DT_NS if stamp_ns is None else stamp_ns
    m.header.stamp = Time(T0 + ns // 1000000000, ns % 1000000000)
    m.header.frame_id = "gps"
    m.status.status = status
    m.status.service = NavSatStatus.SERVICE_GPS
    m.latitude = 45.0 + math.degrees(5.0 * ns * 1e-9 / R) if lat is None else lat
    m.longitude = 10.0 if lon is None else lon
    m.altitude = 12.5 + 0.1 * k if alt is None else alt
    return m


def write_bag(path, messages):
    """messages: [(topic, msg)], written in this order at the messages' stamps (or T0)."""
    with rosbag.Bag(path, "w") as bag:
        for topic, msg in messages:
            t = msg.header.stamp if hasattr(msg, "header") else Time(T0)
            bag.write(topic, msg, t)


def devel_env():
    """The environment of build/devel/setup.bash (the package's launch files and generated
    messages, as `source build/devel/setup.bash` gives them), for running the suite."""
    setup = os.path.join(DEVEL, "setup.bash")
    p = subprocess.run(["bash", "-c", 'set +u; source "$0" >/dev/null && env -0', setup],
                       capture_output=True, check=True)
    return dict(kv.split("=", 1) for kv in p.stdout.decode().split("\0") if "=" in kv)


def run_tool(*args):
    p = subprocess.run([sys.executable, TOOL] + list(args), capture_output=True, text=True)
    return p.returncode, p.stdout, p.stderr


def read_track(path):
    with open(path) as f:
        lines = f.read().splitlines()
    return lines[0].split(","), [ln.split(",") for ln in lines[1:]]


class TmpDirCase(unittest.TestCase):
    def setUp(self):
        self.tmp = tempfile.mkdtemp(prefix="test_bag_to_track_")

    def tearDown(self):
        shutil.rmtree(self.tmp, ignore_errors=True)

    def path(self, *p):
        return os.path.join(self.tmp, *p)

    def check_with_cpp_loader(self, track_name, extra="", duration=4):
        """simulate_library --check on a scenario beside the track: (rc, output). The duration
        must be within the track (a track shorter than the scenario is an error)."""
        scen = self.path("scenario.yaml")
        with open(scen, "w") as f:
            f.write("name: from_bag\nduration: %g\nloop_rate: 10\noutput_interval: 1\n"
                    "route:\n  type: track_file\n  file: %s\n  smoothing_time: 1\n%s"
                    % (duration, track_name, extra))
        p = subprocess.run([SIMULATE_LIBRARY, scen, "--check"], capture_output=True, text=True)
        return p.returncode, p.stdout + p.stderr


class ConvertTest(TmpDirCase):
    N = 20  # fixes with a fix, plus the bad ones below

    def make_bag(self):
        msgs = [("/fix", fix(k)) for k in range(self.N)]
        # A no-fix message (the receiver's NaNs, status -1) and a NaN latitude with status 0,
        # among the good ones; and a message on another topic.
        msgs.insert(5, ("/fix", fix(0, lat=float("nan"), lon=float("nan"), alt=float("nan"),
                                    status=NavSatStatus.STATUS_NO_FIX,
                                    stamp_ns=5 * DT_NS - DT_NS // 2)))
        msgs.insert(12, ("/fix", fix(0, lat=float("nan"), stamp_ns=11 * DT_NS + DT_NS // 2)))
        msgs.append(("/chatter", String(data="hello")))
        bag = self.path("fixes.bag")
        write_bag(bag, msgs)
        return bag

    def test_rows_header_and_skips(self):
        bag = self.make_bag()
        out = self.path("track.csv")
        rc, stdout, err = run_tool(bag, "--topic", "/fix", "--output", out)
        self.assertEqual(rc, 0, err)
        header, rows = read_track(out)
        self.assertEqual(header, ["time", "lat", "lon", "height"])
        self.assertEqual(len(rows), self.N)
        for k, row in enumerate(rows):
            m = fix(k)
            # The stamp exactly (secs.nanoseconds), the values as the same doubles.
            self.assertEqual(row[0], "%d.%09d" % (m.header.stamp.secs, m.header.stamp.nsecs))
            self.assertEqual(float(row[1]), m.latitude)
            self.assertEqual(float(row[2]), m.longitude)
            self.assertEqual(float(row[3]), m.altitude)
        self.assertEqual(rows[1][0], "1714557600.250000000")
        self.assertIn("wrote 20 fixes", stdout)
        self.assertIn("skipped 2 of 22 message(s): 1 without a fix (status < 0), 1 with a "
                      "non-finite latitude or longitude (stamps 1714557602.875000000)", stdout)
        self.assertNotIn("out of stamp order", stdout)

    @unittest.skipUnless(os.path.exists(SIMULATE_LIBRARY), NO_BUILD)
    def test_track_loads_with_the_cpp_loader(self):
        bag = self.make_bag()
        rc, _, err = run_tool(bag, "--topic", "/fix", "--output", self.path("track.csv"))
        self.assertEqual(rc, 0, err)
        rc, out = self.check_with_cpp_loader("track.csv")  # relative to the scenario's folder
        self.assertEqual(rc, 0, out)
        self.assertIn("valid (40 steps)", out)
        # The loader's notes, printed by simulate_library: its reading of the file.
        self.assertIn("20 samples from lines 2 to 21, comma-separated, header on line 1, "
                      "t = 0 to 4.75 s", out)
        self.assertIn("times start at 1714557600.000000000 s (line 2)", out)
        self.assertIn("heights 12.5 to 14.4 m read, not used", out)

    def test_out_of_order_stamps_are_sorted_and_reported(self):
        msgs = [("/fix", fix(k)) for k in range(6)]
        msgs[2], msgs[3] = msgs[3], msgs[2]  # arrival order differs from stamp order
        bag = self.path("order.bag")
        with rosbag.Bag(bag, "w") as b:
            for i, (topic, m) in enumerate(msgs):
                b.write(topic, m, Time(T0 + 10 + i))  # bag times: arrival
        rc, stdout, err = run_tool(bag, "--topic", "/fix", "--output", self.path("t.csv"))
        self.assertEqual(rc, 0, err)
        _, rows = read_track(self.path("t.csv"))
        self.assertEqual([r[0] for r in rows], ["%d.%09d" % (T0 + k * DT_NS // 10**9,
                                                             k * DT_NS % 10**9)
                                                for k in range(6)])
        self.assertIn("1 fix(es) were out of stamp order in the bag: written in stamp order",
                      stdout)

    def test_missing_altitude_leaves_the_height_column_out(self):
        msgs = [("/fix", fix(k)) for k in range(8)]
        msgs[4] = ("/fix", fix(4, alt=float("nan")))  # NavSatFix: NaN = no altitude
        bag = self.path("noalt.bag")
        write_bag(bag, msgs)
        rc, stdout, err = run_tool(bag, "--topic", "/fix", "--output", self.path("t.csv"))
        self.assertEqual(rc, 0, err)
        header, rows = read_track(self.path("t.csv"))
        self.assertEqual(header, ["time", "lat", "lon"])
        self.assertEqual(len(rows), 8)
        self.assertIn("1 fix(es) have no altitude (NaN): the height column is left out", stdout)
        if os.path.exists(SIMULATE_LIBRARY):
            rc, out = self.check_with_cpp_loader("t.csv", duration=1)  # 8 fixes: 1.75 s
            self.assertEqual(rc, 0, out)

    def test_heading_topic(self):
        msgs = [("/fix", fix(k)) for k in range(8)]
        for k in range(8):  # ENU orientation, yaw = 90 deg - heading; heading 350 + 5k deg
            q = QuaternionStamped()
            q.header.stamp = Time(T0, k * DT_NS + 10000000)  # 10 ms after the fix
            yaw = math.radians(90.0 - (350.0 + 5.0 * k))
            q.quaternion.z, q.quaternion.w = math.sin(yaw / 2), math.cos(yaw / 2)
            msgs.append(("/heading", q))
        bag = self.path("heading.bag")
        write_bag(bag, msgs)
        rc, stdout, err = run_tool(bag, "--topic", "/fix", "--output", self.path("t.csv"),
                                   "--heading-topic", "/heading")
        self.assertEqual(rc, 0, err)
        header, rows = read_track(self.path("t.csv"))
        self.assertEqual(header, ["time", "lat", "lon", "height", "heading"])
        for k, row in enumerate(rows):
            self.assertAlmostEqual(float(row[4]), (350.0 + 5.0 * k) % 360.0, places=9)
            self.assertTrue(0.0 <= float(row[4]) < 360.0, row)
        self.assertIn("headings from /heading (nearest stamp within 0.5 s)", stdout)
        if os.path.exists(SIMULATE_LIBRARY):
            rc, out = self.check_with_cpp_loader("t.csv", duration=1)  # 8 fixes: 1.75 s
            self.assertEqual(rc, 0, out)
            self.assertIn("headings read from column 5 (heading)", out)
        # Fixes without a heading within the tolerance: an error, nothing written.
        rc, _, err = run_tool(bag, "--topic", "/fix", "--output", self.path("t2.csv"),
                              "--heading-topic", "/heading", "--heading-tolerance", "0.005")
        self.assertEqual(rc, 1)
        self.assertIn("8 fix(es) have no /heading message within 0.005 s of their stamp "
                      "(the first at t = 1714557600.000000000 s)", err)
        self.assertFalse(os.path.exists(self.path("t2.csv")))


class ScenarioBagRouteTest(TmpDirCase):
    """route: {type: navsatfix_bag}: scripts/simulate converts the bag (bag_to_track) and runs
    the converted scenario; the results equal those of the same track as a track_file."""

    SCENARIO = ("name: from_bag\nduration: 4\nloop_rate: 10\noutput_interval: 1\n"
                "route:\n  type: %s\n%s  smoothing_time: 1\n")
    N = ConvertTest.N
    make_bag = ConvertTest.make_bag

    def simulate(self, scenario, out):
        return subprocess.run([sys.executable, os.path.join(ROOT, "scripts", "simulate"),
                               scenario, "--output", out, "--library", "--quiet"],
                              capture_output=True, text=True, timeout=120, env=devel_env())

    def test_bag_route_equals_track_file_route(self):
        self.make_bag()
        with open(self.path("bag_scenario.yaml"), "w") as f:
            f.write(self.SCENARIO % ("navsatfix_bag", "  bag: fixes.bag\n  topic: /fix\n"))
        p = self.simulate(self.path("bag_scenario.yaml"), self.path("out_bag"))
        self.assertEqual(p.returncode, 0, p.stdout + p.stderr)
        self.assertIn("route from fixes.bag (/fix)", p.stdout)
        self.assertIn("bag_to_track: ", p.stdout)  # its report (the skipped fixes) is shown
        with open(self.path("out_bag", "scenario.yaml")) as f:
            converted = f.read()
        self.assertIn("type: track_file", converted)
        self.assertNotIn("topic:", converted)
        # The same bag converted by hand, as a track_file scenario.
        rc, _, err = run_tool(self.path("fixes.bag"), "--topic", "/fix",
                              "--output", self.path("track.csv"))
        self.assertEqual(rc, 0, err)
        with open(self.path("file_scenario.yaml"), "w") as f:
            f.write(self.SCENARIO % ("track_file", "  file: track.csv\n"))
        p = self.simulate(self.path("file_scenario.yaml"), self.path("out_file"))
        self.assertEqual(p.returncode, 0, p.stdout + p.stderr)
        with open(self.path("out_bag", "results.csv"), "rb") as a, \
                open(self.path("out_file", "results.csv"), "rb") as b:
            self.assertEqual(a.read(), b.read())

    def test_bag_route_errors(self):
        self.make_bag()
        with open(self.path("no_topic.yaml"), "w") as f:
            f.write(self.SCENARIO % ("navsatfix_bag", "  bag: fixes.bag\n"))
        p = self.simulate(self.path("no_topic.yaml"), self.path("out1"))
        self.assertNotEqual(p.returncode, 0)
        self.assertIn("route.topic is required for type navsatfix_bag", p.stderr)
        with open(self.path("wrong_topic.yaml"), "w") as f:
            f.write(self.SCENARIO % ("navsatfix_bag", "  bag: fixes.bag\n  topic: /gps\n"))
        p = self.simulate(self.path("wrong_topic.yaml"), self.path("out2"))
        self.assertNotEqual(p.returncode, 0)
        self.assertIn("could not be converted", p.stderr)
        # Straight to the C++ loader (simulate_library, the nodes): it says what to do.
        q = subprocess.run([SIMULATE_LIBRARY, self.path("wrong_topic.yaml"), "--check"],
                           capture_output=True, text=True)
        self.assertNotEqual(q.returncode, 0)
        self.assertIn("route.type: navsatfix_bag", q.stdout + q.stderr)
        self.assertIn("scripts/simulate", q.stdout + q.stderr)


class ErrorTest(TmpDirCase):
    def expect_error(self, args, *parts):
        out = self.path("track.csv")
        with open(out, "w") as f:  # an existing output is not touched on errors
            f.write("old\n")
        rc, stdout, err = run_tool(*(list(args) + ["--output", out]))
        self.assertEqual(rc, 1, "rc=%d stdout=%r stderr=%r" % (rc, stdout, err))
        self.assertNotIn("Traceback", err)
        self.assertEqual(len(err.strip().splitlines()), 1, err)
        self.assertTrue(err.startswith("bag_to_track: error: "), err)
        for p in parts:
            self.assertIn(p, err)
        with open(out) as f:
            self.assertEqual(f.read(), "old\n")
        self.assertEqual(sorted(os.listdir(self.tmp)), sorted(self.files + ["track.csv"]))

    def setUp(self):
        super().setUp()
        self.bag = self.path("b.bag")
        write_bag(self.bag, [("/fix", fix(k)) for k in range(3)] +
                  [("/chatter", String(data="x"))] +
                  [("/nofix", fix(k, status=NavSatStatus.STATUS_NO_FIX)) for k in range(3)] +
                  [("/onefix", fix(0))])
        self.files = ["b.bag"]

    def test_missing_topic(self):
        self.expect_error([self.bag, "--topic", "/gps/fix"], self.bag, "no topic /gps/fix",
                          "sensor_msgs/NavSatFix topics in it: /fix, /nofix, /onefix",
                          "/chatter (std_msgs/String)")

    def test_wrong_type(self):
        self.expect_error([self.bag, "--topic", "/chatter"], self.bag,
                          "topic /chatter is std_msgs/String, not sensor_msgs/NavSatFix")
        self.expect_error([self.bag, "--topic", "/fix", "--heading-topic", "/chatter"],
                          "heading topic /chatter is std_msgs/String, not "
                          "free_azimuth_ins/VehicleTruth or geometry_msgs/QuaternionStamped")

    def test_empty_no_fix_only_or_one_fix(self):
        self.expect_error([self.bag, "--topic", "/nofix"], self.bag,
                          "/nofix: 0 of 3 fix message(s) usable (3 without a fix, status < 0")
        self.expect_error([self.bag, "--topic", "/onefix"], "1 of 1 fix message(s) usable",
                          "a track needs at least 2")
        empty = self.path("empty.bag")
        rosbag.Bag(empty, "w").close()
        self.files.append("empty.bag")
        self.expect_error([empty, "--topic", "/fix"], "no topic /fix in the bag (it has no "
                          "topics)")

    def test_not_a_bag_and_missing_file(self):
        with open(self.path("x.bag"), "w") as f:
            f.write("not a bag\n")
        self.files.append("x.bag")
        self.expect_error([self.path("x.bag"), "--topic", "/fix"], "x.bag: cannot read as a "
                          "rosbag")
        self.expect_error([self.path("none.bag"), "--topic", "/fix"], "none.bag: file not found")

    def test_bad_arguments(self):
        rc, _, err = run_tool(self.bag, "--output", self.path("t.csv"))
        self.assertEqual(rc, 2)
        self.assertIn("--topic", err)


@unittest.skipUnless(os.path.exists(SIMULATE_LIBRARY), NO_BUILD)
class RecordedRunTest(TmpDirCase):
    """The suite's own fixes: a recorded run's /vehicle/fix, with /vehicle/truth_sample's
    headings, gives the true track of results.csv."""

    def test_recorded_vehicle_fix(self):
        out = self.path("run")
        p = subprocess.run([sys.executable, os.path.join(ROOT, "scripts", "simulate"),
                            os.path.join(ROOT, "test", "fixtures", "short_ship.yaml"),
                            "--output", out, "--record", "--quiet"],
                           capture_output=True, text=True, timeout=300, env=devel_env())
        self.assertEqual(p.returncode, 0, p.stdout + p.stderr)
        rc, stdout, err = run_tool(os.path.join(out, "run.bag"), "--topic", "/vehicle/fix",
                                   "--heading-topic", "/vehicle/truth_sample",
                                   "--output", self.path("track.csv"))
        self.assertEqual(rc, 0, err)
        header, rows = read_track(self.path("track.csv"))
        self.assertEqual(header, ["time", "lat", "lon", "height", "heading"])
        with open(os.path.join(out, "results.csv")) as f:
            lines = f.read().splitlines()
        names = lines[0].split(",")
        res = [dict(zip(names, map(float, ln.split(",")))) for ln in lines[1:]]
        self.assertEqual(len(rows), len(res))
        for row, r in zip(rows, res):
            self.assertEqual(float(row[0]), r["t"])
            self.assertAlmostEqual(float(row[1]), r["lat_true_deg"], delta=1e-12)
            self.assertAlmostEqual(float(row[2]), r["lon_true_deg"], delta=1e-12)
            self.assertAlmostEqual(float(row[4]) % 360, r["heading_true_deg"] % 360, delta=1e-9)
        rc, out_text = self.check_with_cpp_loader("track.csv")
        self.assertEqual(rc, 0, out_text)


if __name__ == "__main__":
    sys.path.insert(0, HERE)
    import junit_unittest  # noqa: E402
    sys.exit(junit_unittest.main(sys.argv, "test_bag_to_track"))
