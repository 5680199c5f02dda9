#!/usr/bin/python3
"""Rostest: real rviz under Xvfb draws the platform model and the tracks.

view.launch (without its rviz) runs a rolling, turning aircraft at 30x; this test starts its
own X server (Xvfb, a free display) and rviz full screen with each of the package's display
configs, takes screenshots (imagemagick's import) and counts the pixels of each colour
(screenshot_utils.CLASSES: hue bands of the URDF's materials and the track markers):

- rviz/platform.rviz: the housings of the three gyro pairs (red, green, gold) and the blue
  platform are drawn in the middle of the view, and none of those colours is in its corners
  (so the counts come from the model, not from colours everywhere);
- rviz/globe.rviz: the globe (latched, so there at once) covers most of the bottom band of
  the view (its surface ahead of the camera); the true (green) and the computed (orange)
  tracks are drawn around the vehicle in the middle of the view, and neither colour is in the
  bottom band, where no track runs.

Thresholds: at least 150 pixels per class where expected, none where not. The screenshot is
retaken until the counts reach that (the tracks grow as the run goes on) or 90 s pass;
measured at 1280x800: model 550 (green housings, half hidden) to 5600 (platform) pixels,
tracks 170 to 240 pixels when first reached. The screenshots are kept in
$ROS_HOME/test_results/free_azimuth_ins/rviz_screenshots/ for a look.
"""
import os
import sys
import unittest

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
GLOBE_MIDDLE = (0.05, 0.15, 0.95, 0.8)
GLOBE_BOTTOM = (0.0, 0.88, 1.0, 1.0)
TRACKS = ["track_true_green", "track_nav_orange"]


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

    def test_control_blank_screen(self):
        image = self.xvfb.screenshot(os.path.join(self.dir, "blank.png"))
        for name in MODEL + TRACKS + ["globe_surface"]:
            self.assertEqual(shots.count(image, name), 0, name)

    def test_platform_close_up(self):
        def drawn(image):
            return all(shots.count(image, c, CENTRE) >= MIN_PIXELS for c in MODEL)

        image, path = self.shoot("platform.rviz", "platform", drawn)
        counts = {c: shots.count(image, c, CENTRE) for c in MODEL}
        print("rviz_screenshot: platform view %s: %s" % (path, counts))
        for c in MODEL:
            self.assertGreaterEqual(counts[c], MIN_PIXELS, "%s in %s" % (c, path))
            for box in CORNERS:
                self.assertEqual(shots.count(image, c, box), 0, "%s in a corner of %s" % (c, path))

    def test_globe_tracks(self):
        def surface(image):
            h, w = image.shape[:2]
            band = (GLOBE_BOTTOM[2] - GLOBE_BOTTOM[0]) * w * (GLOBE_BOTTOM[3] - GLOBE_BOTTOM[1]) * h
            return shots.count(image, "globe_surface", GLOBE_BOTTOM) / band

        def drawn(image):
            return surface(image) > 0.5 and all(
                shots.count(image, c, GLOBE_MIDDLE) >= MIN_PIXELS for c in TRACKS)

        image, path = self.shoot("globe.rviz", "globe", drawn)
        counts = {c: shots.count(image, c, GLOBE_MIDDLE) for c in TRACKS}
        print("rviz_screenshot: globe view %s: %s, globe surface %.0f%% of the bottom band"
              % (path, counts, 100 * surface(image)))
        self.assertGreater(surface(image), 0.5, "the globe in %s" % path)
        for c in TRACKS:
            self.assertGreaterEqual(counts[c], MIN_PIXELS, "%s in %s" % (c, path))
            self.assertEqual(shots.count(image, c, GLOBE_BOTTOM), 0,
                             "%s below the tracks in %s" % (c, path))


if __name__ == "__main__":
    rospy.init_node("test_rviz_screenshot")
    rostest.rosrun(util.PKG, "rviz_screenshot", RvizScreenshot)
