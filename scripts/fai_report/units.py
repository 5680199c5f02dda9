"""Units of the axes and number formats shared by the plots and summary.md."""

import math
from collections import namedtuple

import numpy as np

LARGE_DISTANCE_M = 10e3  # errors beyond this are shown in km (and nautical miles)
NAUTICAL_MILE_M = 1852.0
MINUTES_BELOW_S = 2 * 3600.0  # time axes in minutes for runs shorter than this, else hours

Unit = namedtuple("Unit", "name scale")  # value in the unit = SI value * scale


def time_unit(duration_s):
    """Minutes for runs under 2 h, hours for longer ones."""
    return Unit("min", 1 / 60.0) if duration_s < MINUTES_BELOW_S else Unit("h", 1 / 3600.0)


def distance_unit(max_m):
    """km above LARGE_DISTANCE_M, else m."""
    return Unit("km", 1e-3) if max_m is not None and max_m >= LARGE_DISTANCE_M else Unit("m", 1.0)


def fmt(x, unit=""):
    if x is None or (isinstance(x, float) and not math.isfinite(x)):
        return "n/a"
    s = "%.4g" % x
    return s + (" " + unit if unit else "")


def fmt_distance(m):
    """'0.0874 m', or '21.67 km (11.7 nmi)' beyond LARGE_DISTANCE_M."""
    if m is None or not math.isfinite(m):
        return "n/a"
    if abs(m) >= LARGE_DISTANCE_M:
        return "%.4g km (%.4g nmi)" % (m / 1e3, m / NAUTICAL_MILE_M)
    return "%.4g m" % m


def fmt_time(t_s, unit):
    return "%.4g %s" % (t_s * unit.scale, unit.name)


def format_period(seconds):
    if not math.isfinite(seconds):
        return "∞"
    if seconds < 120:
        return "%.4g s" % seconds
    if seconds < 2 * 3600:
        return "%.4g min" % (seconds / 60)
    if seconds < 3 * 86400:
        return "%.4g h" % (seconds / 3600)
    return "%.4g d" % (seconds / 86400)


def wrap180(deg):
    return (np.asarray(deg) + 180.0) % 360.0 - 180.0


def azimuth_units(max_abs_deg):
    """(unit, factor from deg): deg from 1 deg up, else arcsec."""
    return ("deg", 1.0) if max_abs_deg >= 1.0 else ("arcsec", 3600.0)
