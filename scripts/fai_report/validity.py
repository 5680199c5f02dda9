"""Where the navigation is valid, and the error figures over those samples.

The navigation computer reports its solution invalid where it has none: the seed's form
(2.56) inside its polar cap. Those samples' computed position and azimuth are not a
navigation error (results.csv still holds the distance to a held or meaningless position),
so they are left out of the position and azimuth error figures and marked on the plots. The
tilt is the platform's own and keeps every sample.
"""

from collections import namedtuple

import numpy as np

from . import inputs
from .units import wrap180

# valid: bool array; spans: [(first, last)] index runs of invalid samples; known: whether the
# input had a validity column at all.
Validity = namedtuple("Validity", "valid spans n_invalid known")


def invalid_spans(valid):
    """Index runs [(first, last)] (inclusive) where valid is False."""
    bad = np.concatenate(([False], ~np.asarray(valid, dtype=bool), [False]))
    d = np.diff(bad.astype(np.int8))
    starts, ends = np.flatnonzero(d == 1), np.flatnonzero(d == -1) - 1
    return [(int(a), int(b)) for a, b in zip(starts, ends)]


def nav_validity(cols):
    col = cols.get(inputs.NAV_VALID_COLUMN)
    if col is None:
        valid = np.ones(len(cols["t"]), dtype=bool)
        return Validity(valid, [], 0, False)
    valid = np.asarray(col) != 0
    return Validity(valid, invalid_spans(valid), int(np.count_nonzero(~valid)), True)


def azimuth_error(cols):
    """Computed minus true azimuth, deg, wrapped to [-180, 180)."""
    return wrap180(cols["azimuth_nav_deg"] - cols["azimuth_true_deg"])


def masked(x, valid):
    """x with NaN where the navigation is invalid (breaks plotted lines there)."""
    return np.where(valid, np.asarray(x, dtype=float), np.nan)


# Over the valid samples; None where there is no valid sample.
Figures = namedtuple("Figures", "n_valid max_pos max_pos_t final_pos final_pos_t final_is_last "
                     "max_az_deg")


def error_figures(cols, validity):
    v = validity.valid
    t = cols["t"]
    if not np.any(v):
        return Figures(0, None, None, None, None, False, None)
    idx = np.flatnonzero(v)
    e = cols["pos_error_m"]
    i_max = idx[int(np.argmax(e[idx]))]
    i_fin = idx[-1]
    az = np.abs(azimuth_error(cols))[idx]
    return Figures(len(idx), float(e[i_max]), float(t[i_max]), float(e[i_fin]), float(t[i_fin]),
                   bool(i_fin == len(t) - 1), float(np.max(az)))


def span_edges(t, first, last):
    """Time interval drawn for an index run: half a sample beyond its ends (so that a single
    sample has a width), clipped to the record."""
    t0 = 0.5 * (t[first - 1] + t[first]) if first > 0 else t[first]
    t1 = 0.5 * (t[last] + t[last + 1]) if last + 1 < len(t) else t[last]
    return float(t0), float(t1)
