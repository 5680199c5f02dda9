#!/usr/bin/python3
"""The package installed as ROS packages are, run from its install space only.

    /usr/bin/python3 test/test_install.py [-v] [--junit-xml FILE] [--keep]

Configures a separate build of this source tree in a temporary directory (its own build dir,
CATKIN_ENABLE_TESTING=OFF, CMAKE_INSTALL_PREFIX=<tmp>/install), runs `make -j2 install`, and
then, in a clean environment (env -i; only <tmp>/install/setup.bash sourced; the working
directory elsewhere, so no relative path reaches the source tree), runs a shortened copy of the
installed config/scenarios/ship_45N_turns.yaml (60 s at 10 Hz) through
`rosrun free_azimuth_ins simulate --library`, `rosrun free_azimuth_ins simulate` (composed) and
`roslaunch free_azimuth_ins simulate.launch`. Checks: each results.csv has one row per
output_interval at t = 0, 10, ..., 60; the three files are byte-identical (the suite computes
the library's bits); the programs and files used are the installed ones (rospack, rosrun and
roslaunch resolve into <tmp>/install); nothing installed refers to the source or build tree.
--keep leaves the temporary directory (its path is printed). The build takes ~2.5 min at -j2 on this 2-core machine;
the build itself does not take /tmp/fai_build.lock (run_tests may hold it): take it around a
manual run if others are building.
"""

import csv
import os
import re
import shutil
import socket
import subprocess
import sys
import tempfile
import time
import unittest

HERE = os.path.dirname(os.path.abspath(__file__))
SRC = os.path.abspath(os.path.join(HERE, ".."))
PKG = "free_azimuth_ins"
KEEP = "--keep" in sys.argv
if KEEP:
    sys.argv.remove("--keep")

BUILD_TIMEOUT = 600  # s; ~2 min on the 2-core machine, more when the cores are shared
RUN_TIMEOUT = 120  # s for one 600-step run (about 5 s each, most of it ROS start-up)

# The shortened scenario: 60 s at 10 Hz, rows every output_interval (10 s in the installed file).
DURATION = 60
LOOP_RATE = 10


def free_port():
    s = socket.socket()
    s.bind(("127.0.0.1", 0))
    port = s.getsockname()[1]
    s.close()
    return port


class InstallTest(unittest.TestCase):
    """One build and install (setUpClass) shared by the checks below."""

    @classmethod
    def setUpClass(cls):
        cls.tmp = tempfile.mkdtemp(prefix="fai_install_test_")
        try:
            cls.build_and_install()
        except BaseException:
            cls.tearDownClass()
            raise

    @classmethod
    def build_and_install(cls):
        if KEEP:
            print("test_install: temporary directory %s" % cls.tmp)
        cls.build = os.path.join(cls.tmp, "build")
        cls.prefix = os.path.join(cls.tmp, "install")
        cls.home = os.path.join(cls.tmp, "home")
        cls.cwd = os.path.join(cls.tmp, "cwd")
        for d in (cls.home, cls.cwd):
            os.makedirs(d)
        # A clean environment: nothing of the caller's ROS set-up (run_tests runs this under
        # the shared devel space's env.sh, which would make that devel space an underlay of
        # the install space and resolve the package there).
        cls.clean_env = {"PATH": "/usr/bin:/bin", "HOME": cls.home, "LANG": "C.UTF-8"}
        log_path = os.path.join(cls.tmp, "build.log")
        t0 = time.time()
        with open(log_path, "w") as log:
            steps = [
                ["cmake", "-S", SRC, "-B", cls.build, "-DCMAKE_INSTALL_PREFIX=" + cls.prefix,
                 "-DCATKIN_ENABLE_TESTING=OFF", "-DPYTHON_EXECUTABLE=/usr/bin/python3",
                 "-DCMAKE_SKIP_INSTALL_ALL_DEPENDENCY=ON"],
                # Only what is installed (CMakeLists.txt's installed_targets), then install.
                ["make", "-C", cls.build, "-j2", "--no-print-directory", "installed_targets"],
                ["make", "-C", cls.build, "--no-print-directory", "install"],
            ]
            for cmd in steps:
                r = subprocess.run(cmd, stdout=log, stderr=subprocess.STDOUT, cwd=cls.cwd,
                                   env=cls.clean_env, timeout=BUILD_TIMEOUT)
                if r.returncode != 0:
                    log.flush()
                    with open(log_path) as f:
                        tail = "".join(f.readlines()[-40:])
                    raise AssertionError("%s failed (exit %d); end of its log:\n%s" % (
                        " ".join(cmd[:2]), r.returncode, tail))
        print("test_install: configured, built and installed in %.0f s" % (time.time() - t0))
        cls.share = os.path.join(cls.prefix, "share", PKG)
        cls.libexec = os.path.join(cls.prefix, "lib", PKG)
        # The shortened scenario, from the installed file.
        with open(os.path.join(cls.share, "config", "scenarios", "ship_45N_turns.yaml")) as f:
            text = f.read()
        for key, value in (("duration", DURATION), ("loop_rate", LOOP_RATE)):
            text, n = re.subn(r"^%s:\s*[^\s#]+" % key, "%s: %d" % (key, value), text,
                              flags=re.M)
            assert n == 1, "installed ship_45N_turns.yaml: no top-level %s key" % key
        m = re.search(r"^output_interval:\s*([0-9.]+)", text, flags=re.M)
        assert m, "installed ship_45N_turns.yaml: no top-level output_interval"
        cls.output_interval = float(m.group(1))
        cls.scenario = os.path.join(cls.tmp, "ship_60s.yaml")
        with open(cls.scenario, "w") as f:
            f.write(text)
        cls.runs = {}

    @classmethod
    def tearDownClass(cls):
        if not KEEP:
            shutil.rmtree(cls.tmp, ignore_errors=True)

    def installed(self, *cmd, env=None):
        """cmd in the clean environment with only the install space sourced, from cls.cwd."""
        full = dict(self.clean_env, **(env or {}))
        script = 'source "%s/setup.bash" && exec "$@"' % self.prefix
        return subprocess.run(["bash", "-c", script, "bash"] + list(cmd), cwd=self.cwd,
                              env=full, stdout=subprocess.PIPE, stderr=subprocess.STDOUT,
                              text=True, timeout=RUN_TIMEOUT)

    def run_mode(self, mode):
        """Runs the shortened scenario once per mode (library, composed, roslaunch); returns
        results.csv's bytes."""
        if mode in self.runs:
            return self.runs[mode]
        out = os.path.join(self.tmp, "out_" + mode)
        if mode == "roslaunch":
            port = free_port()  # its own master, on a free port (tests run side by side)
            r = self.installed("roslaunch", "-p", str(port), PKG, "simulate.launch",
                               "scenario:=" + self.scenario, "output_dir:=" + out,
                               env={"ROS_MASTER_URI": "http://localhost:%d" % port})
        else:
            args = ["--library"] if mode == "library" else []
            r = self.installed("rosrun", PKG, "simulate", self.scenario, "--output", out,
                               "--quiet", *args)
        path = os.path.join(out, "results.csv")
        self.assertEqual(r.returncode, 0, "%s run: exit %d\n%s" % (mode, r.returncode,
                                                                   r.stdout[-3000:]))
        self.assertTrue(os.path.isfile(path), "%s run wrote no %s\n%s" % (mode, path,
                                                                         r.stdout[-3000:]))
        with open(path, "rb") as f:
            self.runs[mode] = f.read()
        return self.runs[mode]

    # -------------------------------------------------------------------------------------
    def test_installed_files(self):
        for name in ("composed_suite", "vehicle_motion", "gyro_platform", "pendulum_sensors",
                     "correction_integrators", "navigation_computer", "nav_error_monitor",
                     "platform_visualizer", "simulate_library", "simulate", "record_run",
                     "bag_to_track", "report.py", "make_urdf.py", "correction_integrators.py"):
            path = os.path.join(self.libexec, name)
            self.assertTrue(os.path.isfile(path) and os.access(path, os.X_OK),
                            "not installed as a program: %s" % path)
        for rel in ("launch/simulate.launch", "launch/replay.launch", "launch/view.launch",
                    "launch/viewers.launch", "config/nodes.yaml", "config/platform_joints.yaml",
                    "config/scenarios/REFERENCE.yaml", "urdf/free_azimuth_platform.urdf",
                    "rviz/platform.rviz", "rviz/globe.rviz", "package.xml"):
            self.assertTrue(os.path.isfile(os.path.join(self.share, rel)),
                            "not installed: share/%s/%s" % (PKG, rel))
        for rel in ("include/%s/loop/closed_loop.h" % PKG, "include/%s/PlatformState.h" % PKG,
                    "lib/%s/fai_report/__init__.py" % PKG,
                    "lib/python3/dist-packages/%s/msg/_PlatformState.py" % PKG):
            self.assertTrue(os.path.isfile(os.path.join(self.prefix, rel)),
                            "not installed: %s" % rel)
        for lib in ("core", "config", "ros"):
            self.assertTrue(os.path.exists(os.path.join(self.prefix, "lib",
                                                        "lib%s_%s.so" % (PKG, lib))), lib)
        self.assertFalse(os.path.exists(os.path.join(self.prefix, "lib",
                                                     "lib%s_analysis.so" % PKG)),
                         "the analysis library is for tests only; nothing installed needs it")

    def test_nothing_refers_to_source_or_build_tree(self):
        """Text files (setup scripts, launch files, cmake configs, Python) name neither the
        source nor the temporary build tree, and no program has a run path into them."""
        needles = [os.path.realpath(SRC).encode(), self.build.encode()]
        bad = []
        for root, _, files in os.walk(self.prefix):
            for name in files:
                path = os.path.join(root, name)
                # Byte-compiled caches name the file they were compiled from (the devel
                # space's copy) only for tracebacks.
                if os.path.islink(path) or name.endswith(".pyc"):
                    continue
                with open(path, "rb") as f:
                    data = f.read()
                if data.startswith(b"\x7fELF"):
                    # Only the dynamic section matters (strings such as __FILE__ do not).
                    dyn = subprocess.run(["readelf", "-d", path], capture_output=True).stdout
                    data = b"\n".join(l for l in dyn.splitlines() if b"PATH" in l)
                for n in needles:
                    if n in data:
                        bad.append("%s names %s" % (os.path.relpath(path, self.prefix),
                                                    n.decode()))
        self.assertEqual(bad, [])

    def test_environment_resolves_to_install_space(self):
        r = self.installed("rospack", "find", PKG)
        self.assertEqual((r.returncode, r.stdout.strip()), (0, self.share), r.stdout)
        r = self.installed("bash", "-c", 'echo "$ROS_PACKAGE_PATH"; echo "$CMAKE_PREFIX_PATH";'
                           'echo "$LD_LIBRARY_PATH"; echo "$PYTHONPATH"')
        self.assertNotIn(os.path.realpath(SRC), r.stdout)
        self.assertIn(self.prefix, r.stdout)
        # What roslaunch runs for a node type, and the library a program loads.
        r = self.installed("/usr/bin/python3", "-c",
                           "import roslib.packages as p; print(p.find_node('%s', 'composed_suite'))"
                           % PKG)
        self.assertEqual(r.stdout.strip(), str([os.path.join(self.libexec, "composed_suite")]),
                         r.stdout)
        r = self.installed("ldd", os.path.join(self.libexec, "composed_suite"))
        line = [l for l in r.stdout.splitlines() if "lib%s_ros.so" % PKG in l]
        self.assertEqual(len(line), 1, r.stdout)
        self.assertIn(os.path.join(self.prefix, "lib"), line[0])

    def test_library_run(self):
        data = self.run_mode("library").decode()
        rows = list(csv.reader(data.splitlines()))
        self.assertEqual(rows[0][0], "t")
        n = int(round(DURATION / self.output_interval)) + 1
        self.assertEqual(len(rows) - 1, n, "rows at t = 0, %g, ..., %d" % (self.output_interval,
                                                                          DURATION))
        self.assertEqual([float(r[0]) for r in rows[1:]],
                         [k * self.output_interval for k in range(n)])
        # The ideal scheme over one minute: the computed position within a millimetre (the
        # 24 h figure is 1e-4 m; a wrong installed config would not give this).
        pos_error = [float(r[rows[0].index("pos_error_m")]) for r in rows[1:]]
        self.assertLess(max(pos_error), 1e-3)

    def test_composed_run_equals_library(self):
        self.assertEqual(self.run_mode("composed"), self.run_mode("library"),
                         "results.csv of the composed suite differs from the library's")

    def test_report_of_a_run(self):
        """The installed report.py (and the fai_report package beside it) on the library run."""
        self.run_mode("library")
        out = os.path.join(self.tmp, "report")
        r = self.installed("rosrun", PKG, "report.py", os.path.join(self.tmp, "out_library"),
                           "--output", out)
        self.assertEqual(r.returncode, 0, r.stdout[-3000:])
        with open(os.path.join(out, "summary.md")) as f:
            self.assertIn("ship_45N_turns", f.read())

    def test_roslaunch_run_equals_library(self):
        self.assertEqual(self.run_mode("roslaunch"), self.run_mode("library"),
                         "results.csv of roslaunch simulate.launch differs from the library's")


if __name__ == "__main__":
    sys.path.insert(0, HERE)
    import junit_unittest  # noqa: E402
    sys.exit(junit_unittest.main(sys.argv, "test_install"))
