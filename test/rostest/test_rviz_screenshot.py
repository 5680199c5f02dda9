#!/usr/bin/python3
"""Rostest: real rviz under Xvfb draws the platform model and the tracks.

view.launch (without its rviz) runs a rolling, turning aircraft at 10x; this test starts its
own X server (Xvfb, a free display) and rviz full screen with each of the package's display
configs, takes screenshots (imagemagick's import) and counts the pixels of each colour
(screenshot_utils.CLASSES: hue bands of the URDF's materials and the track markers):

- rviz/platform.rviz: the housings of the three gyro pairs (red, green, gold) and the blue
  platform are drawn in the middle of the view, and none of those colours is in its corners
  (so the counts come from the model, not from colours everywhere). First, while the run
  goes on: an rviz started after the run has no moving links' frames (they are drawn white);
- rviz/globe.rviz, whose camera the visualizer places (frame globe_view) to show the Earth
  and the whole track: the globe covers most of the bottom band of the view (its surface
  below the camera) and almost none of the top band (the horizon is in the picture, space
  above it); the true (green) and the computed (orange) tracks are drawn in the view at a
  readable size: the green one's extent (1st to 99th percentile of its pixels) spans at least
  TRACK_SPAN of the width or the height of the picture, and each colour covers at least
  TRACK_PIXELS pixels; neither colour is in the bottom or the top band, where no track runs.

Thresholds: the model at least 150 pixels per class where expected, none where not. The
tracks: TRACK_SPAN 0.4 (the visualizer fits the track's box within 0.75 of each half of the
picture; the former fixed camera showed this fixture's whole track across 0.29 of the width,
a ship's across 0.05) and TRACK_PIXELS 1000. The screenshot is retaken until the counts reach
that or 90 s pass; measured at 1280x800: model 550 (green housings, half hidden) to 5600
(platform) pixels; the tracks 1240 to 1370 pixels (green, orange) across 0.54 to 0.56 of the
picture, the globe 100 % of the bottom band and 0 % of the top. The screenshots are kept in
$ROS_HOME/test_results/free_azimuth_ins/rviz_screenshots/ for a look.
"""
import os
import sys
import unittest

import numpy as np
import rospy
import rospkg
import rostest

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import screenshot_utils as shots  # noqa: E402
import suite_test_utils as util  # noqa: E402

MIN_PIXELS = 150
CENTRE = (0.2, 0.15, 0.85, 0.95)
CORNERS = [(0.0, 0.0, 0.12, 0.12), (0.88, 0.0, 1.0, 0.12), (0.0, 0.88, 0.12, 1.0),
           (0.88, 0.88, 1.0, 1.0)]
MODEL = ["housings_1_2_red", "housings_3_4_green", "housings_5_6_gold", "platform_blue"]
GLOBE_TOP = (0.0, 0.0, 1.0, 0.1)  # sky: the horizon is at 0.2 of the height from the top
GLOBE_BOTTOM = (0.0, 0.9, 1.0, 1.0)
TRACKS = ["track_true_green", "track_nav_orange"]
TRACK_SPAN = 0.4
TRACK_PIXELS = 1000


def span(image, name):
    """The larger of the class's extents across and down the picture (1st to 99th percentile of
    its pixels' coordinates), as a fraction of the width and the height; 0 without pixels."""
    ys, xs = np.nonzero(shots.mask(image, name))
    if len(xs) < 2:
        return 0.0
    h, w = image.shape[:2]
    return max((np.percentile(xs, 99) - np.percentile(xs, 1)) / w,
               (np.percentile(ys, 99) - np.percentile(ys, 1)) / h)


def surface(image, box):
    """The fraction of a box covered by the globe's colour."""
    h, w = image.shape[:2]
    area = (box[2] - box[0]) * w * (box[3] - box[1]) * h
    return shots.count(image, "globe_surface", box) / area


def out_dir():
    d = os.path.join(rospkg.get_ros_home(), "test_results", util.PKG, "rviz_screenshots")
    os.makedirs(d, exist_ok=True)
    return d


class RvizScreenshot(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        cls.xvfb = shots.Xvfb()
        cls.dir = out_dir()

    @classmethod
    def tearDownClass(cls):
        cls.xvfb.close()

    def shoot(self, config, name, condition):
        path = os.path.join(self.dir, name + ".png")
        with open(os.path.join(self.dir, name + ".log"), "w") as log:
            rviz = shots.start_rviz(self.xvfb, util.package_path("rviz", config), name, log)
            try:
                # Before rviz draws anything, the screen has none of the colours (control).
                image = self.xvfb.screenshot(path)
                if rviz.poll() is None and not condition(image):
                    image = shots.wait_for(self.xvfb, path, condition, timeout=90)
                self.assertIsNone(rviz.poll(), "rviz exited (see %s.log)" % name)
            finally:
                rviz.terminate()
                rviz.wait(timeout=20)
        return image, path

    # Numbered: unittest runs them by name, and the close-up needs the run still going.
    def test_0_control_blank_screen(self):
        image = self.xvfb.screenshot(os.path.join(self.dir, "blank.png"))
        for name in MODEL + TRACKS + ["globe_surface"]:
            self.assertEqual(shots.count(image, name), 0, name)

    def test_1_platform_close_up(self):
        def drawn(image):
            return all(shots.count(image, c, CENTRE) >= MIN_PIXELS for c in MODEL)

        image, path = self.shoot("platform.rviz", "platform", drawn)
        counts = {c: shots.count(image, c, CENTRE) for c in MODEL}
        print("rviz_screenshot: platform view %s: %s" % (path, counts))
        for c in MODEL:
            self.assertGreaterEqual(counts[c], MIN_PIXELS, "%s in %s" % (c, path))
            for box in CORNERS:
                self.assertEqual(shots.count(image, c, box), 0, "%s in a corner of %s" % (c, path))

    def test_2_globe_tracks(self):
        def drawn(image):
            return (surface(image, GLOBE_BOTTOM) > 0.5 and surface(image, GLOBE_TOP) < 0.02
                    and span(image, TRACKS[0]) >= TRACK_SPAN
                    and all(shots.count(image, c) >= TRACK_PIXELS for c in TRACKS))

        image, path = self.shoot("globe.rviz", "globe", drawn)
        counts = {c: shots.count(image, c) for c in TRACKS}
        extent = span(image, TRACKS[0])
        print("rviz_screenshot: globe view %s: %s, true track across %.2f of the picture, globe "
              "surface %.0f%% of the bottom band, %.1f%% of the top band"
              % (path, counts, extent, 100 * surface(image, GLOBE_BOTTOM),
                 100 * surface(image, GLOBE_TOP)))
        self.assertGreater(surface(image, GLOBE_BOTTOM), 0.5, "the globe below in %s" % path)
        self.assertLess(surface(image, GLOBE_TOP), 0.02, "no horizon (sky) in %s" % path)
        self.assertGreaterEqual(extent, TRACK_SPAN, "the true track's size in %s" % path)
        for c in TRACKS:
            self.assertGreaterEqual(counts[c], TRACK_PIXELS, "%s in %s" % (c, path))
            for box in (GLOBE_BOTTOM, GLOBE_TOP):
                self.assertEqual(shots.count(image, c, box), 0,
                                 "%s outside the track's part of %s" % (c, path))


if __name__ == "__main__":
    rospy.init_node("test_rviz_screenshot")
    rostest.rosrun(util.PKG, "rviz_screenshot", RvizScreenshot)
