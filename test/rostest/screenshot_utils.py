"""Xvfb, rviz and screenshots, for the rviz rostest and scripts/make_screenshots.py.

Hues are in degrees from -180 to 180 (red at 0, so that its band does not wrap).

Colour classes are hue bands of saturated, not too dark pixels: rviz shades the model with
its light, which changes brightness and a little saturation but keeps the hue of each
material (urdf/free_azimuth_platform.urdf) and of each marker (close_up_markers.cpp, globe_markers.cpp).
"""
import os
import subprocess
import time

import numpy as np

# name: (hue from, hue to in degrees, minimum saturation, minimum value)
CLASSES = {
    "housings_1_2_red": (-12.0, 12.0, 0.6, 0.3),   # gyro_12_red 0.8 0.1 0.1
    "housings_3_4_green": (110.0, 135.0, 0.6, 0.3),  # gyro_34_green 0.1 0.62 0.15
    "housings_5_6_gold": (38.0, 52.0, 0.7, 0.3),   # gyro_56_gold 0.85 0.65 0.05
    "platform_blue": (-150.0, -132.0, 0.6, 0.3),   # platform_blue 0.12 0.42 0.95 (218 deg)
    "globe_surface": (-150.0, -132.0, 0.6, 0.2),   # kGlobe 0.12 0.36 0.75, opaque (217 deg)
    "track_true_green": (120.0, 135.0, 0.7, 0.6),  # kTrackTrue 0.1 0.9 0.2 (unlit lines)
    "track_nav_orange": (28.0, 38.0, 0.8, 0.7),    # kTrackNav 1.0 0.55 0.0
}


def hsv(image):
    """Hue in degrees (-180..180), saturation and value of an RGB float image."""
    r, g, b = image[..., 0], image[..., 1], image[..., 2]
    mx, mn = image.max(axis=-1), image.min(axis=-1)
    d = np.where(mx - mn > 1e-9, mx - mn, 1.0)
    h = np.where(mx == r, (g - b) / d % 6.0, np.where(mx == g, (b - r) / d + 2.0,
                                                      (r - g) / d + 4.0)) * 60.0
    h = np.where(h > 180.0, h - 360.0, h)
    h = np.where(mx - mn > 1e-9, h, np.nan)
    s = np.where(mx > 1e-9, (mx - mn) / np.where(mx > 1e-9, mx, 1.0), 0.0)
    return h, s, mx


def mask(image, name):
    lo, hi, smin, vmin = CLASSES[name]
    h, s, v = hsv(image)
    with np.errstate(invalid="ignore"):
        return (h >= lo) & (h <= hi) & (s >= smin) & (v >= vmin)


def count(image, name, box=None):
    """Pixels of a class inside box = (x0, y0, x1, y1) as fractions of the image."""
    m = mask(image, name)
    if box:
        hgt, wid = m.shape
        x0, y0, x1, y1 = box
        m = m[int(y0 * hgt):int(y1 * hgt), int(x0 * wid):int(x1 * wid)]
    return int(m.sum())


def read_png(path):
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.image as mpimg
    image = mpimg.imread(path).astype(np.float64)
    if image.ndim == 2:  # import writes a uniform screen as greyscale
        image = np.stack([image] * 3, axis=-1)
    return image[..., :3]


class Xvfb:
    """An X server on a free display (Xvfb -displayfd picks it)."""

    def __init__(self, size="1280x800"):
        r, w = os.pipe()
        self.proc = subprocess.Popen(["Xvfb", "-displayfd", str(w), "-screen", "0",
                                      size + "x24", "-nolisten", "tcp"], pass_fds=(w,),
                                     stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
        os.close(w)
        with os.fdopen(r) as f:
            number = f.readline().strip()
        if not number:
            raise RuntimeError("Xvfb did not start (is the xvfb package installed?)")
        self.display = ":" + number

    def env(self):
        return dict(os.environ, DISPLAY=self.display)

    def screenshot(self, path):
        subprocess.run(["import", "-display", self.display, "-window", "root", path],
                       check=True, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
        return read_png(path)

    def close(self):
        self.proc.terminate()
        self.proc.wait(timeout=10)


def start_rviz(xvfb, config, name, log):
    """rviz full screen (only its render area) with a display config, on the Xvfb display."""
    return subprocess.Popen(["rosrun", "rviz", "rviz", "-d", config, "--fullscreen",
                             "__name:=" + name], env=xvfb.env(), stdout=log,
                            stderr=subprocess.STDOUT)


def wait_for(xvfb, path, condition, timeout):
    """Screenshots until condition(image) holds or the timeout (s) passes; the last image."""
    end = time.time() + timeout
    while True:
        image = xvfb.screenshot(path)
        if condition(image) or time.time() > end:
            return image
        time.sleep(0.5)
