#!/usr/bin/python3
"""Makes the README's rviz pictures: doc/images/platform_close_up.png and doc/images/globe.png.

  scripts/make_screenshots.py [--scenario FILE] [--at SECONDS] [--realtime-factor X] [--out DIR]

Runs view.launch (its own master on a free port, rviz left out) on the scenario (default
config/scenarios/ship_watch.yaml), starts an X server (Xvfb) and rviz full screen with each of
rviz/platform.rviz and rviz/globe.rviz, waits until the run reaches --at seconds of simulated
time (default 2400: the ship in its second turn, rolling) and takes the screenshots. Needs the
package built and sourced (scripts/setup.sh; source build/devel/setup.bash).
"""
import argparse
import os
import subprocess
import sys
import tempfile
import time

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.dirname(HERE)
sys.path.insert(0, os.path.join(ROOT, "test", "rostest"))
import screenshot_utils as shots  # noqa: E402
import suite_test_utils as util  # noqa: E402

MODEL = ["housings_1_2_red", "housings_3_4_green", "housings_5_6_gold", "platform_blue"]
TRACKS = ["track_true_green", "track_nav_orange"]


def main():
    p = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    p.add_argument("--scenario", default=os.path.join(ROOT, "config", "scenarios",
                                                      "ship_watch.yaml"))
    p.add_argument("--at", type=float, default=2400.0, help="simulated time of the pictures, s")
    p.add_argument("--realtime-factor", type=float, default=120.0)
    p.add_argument("--out", default=os.path.join(ROOT, "doc", "images"))
    a = p.parse_args()
    os.makedirs(a.out, exist_ok=True)
    port = util.free_port()
    os.environ["ROS_MASTER_URI"] = "http://localhost:%d" % port
    import rospy
    from free_azimuth_ins.msg import NavigationErrors

    log = open(os.path.join(tempfile.gettempdir(), "make_screenshots.log"), "w")
    launch = subprocess.Popen(["roslaunch", "-p", str(port), "free_azimuth_ins", "view.launch",
                               "rviz:=false", "scenario:=" + os.path.abspath(a.scenario),
                               "realtime_factor:=%g" % a.realtime_factor], stdout=log,
                              stderr=subprocess.STDOUT)
    xvfb = shots.Xvfb()
    rvizes = []
    try:
        end = time.time() + 60
        while True:  # the master comes up with roslaunch
            try:
                rospy.init_node("make_screenshots", anonymous=True)
                break
            except Exception:
                if time.time() > end or launch.poll() is not None:
                    raise RuntimeError("view.launch did not start: see %s" % log.name)
                time.sleep(0.5)
        latest = [0.0]
        rospy.Subscriber("/monitor/errors", NavigationErrors,
                         lambda m: latest.__setitem__(0, m.t))
        # Both views on one X server, one after the other (full screen each).
        for config, name, classes in (("platform.rviz", "platform_close_up", MODEL),
                                      ("globe.rviz", "globe", TRACKS + ["globe_surface"])):
            rviz = shots.start_rviz(xvfb, os.path.join(ROOT, "rviz", config), name, log)
            rvizes.append(rviz)
            path = os.path.join(a.out, name + ".png")
            image = shots.wait_for(xvfb, path, lambda im: all(
                shots.count(im, c) > 100 for c in classes) and latest[0] >= a.at, timeout=600)
            rviz.terminate()
            rviz.wait(timeout=20)
            counts = {c: shots.count(image, c) for c in classes}
            print("make_screenshots: %s at t = %.0f s: %s" % (path, latest[0], counts))
            if not all(v > 100 for v in counts.values()):
                print("make_screenshots: %s lacks some colours; see %s" % (name, log.name),
                      file=sys.stderr)
                return 1
    finally:
        for r in rvizes:
            if r.poll() is None:
                r.terminate()
        xvfb.close()
        launch.terminate()
        launch.wait(timeout=30)
    return 0


if __name__ == "__main__":
    sys.exit(main())
