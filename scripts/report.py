#!/usr/bin/python3
"""Plots and a markdown summary for one free_azimuth_ins run.

    report.py <results.csv | run_dir | run.bag> --output <dir> [--scenario-yaml <file>]
              [--title ...]

Reads results.csv (and summary.yaml beside it, when present) as written by
`simulate ... --output <run_dir>`, or the run's bag (`--record`), and writes into <dir>:

    position_error.png  position error (m) vs time (h), log scale when it spans decades
    tilt.png            platform tilt alpha, beta and total tilt (rad) vs time
    azimuth.png         azimuth error, computed minus true, wrapped to +-180 deg
    tilt_spectrum.png   Hann-windowed, zero-padded amplitude spectrum of alpha and beta with
                        the theoretical lines (Schuler, chapter 3 modes, Foucault, Earth rate)
    track.png           true and computed track (lon/lat, or azimuthal about the pole)
    summary.md          the numbers, the dominant spectral peaks vs the marked lines, the plots

Only numpy and matplotlib (Agg) are used. User errors (missing file, missing columns, too few
rows, NaN, time not increasing, bad YAML values) print one line naming the file and the problem
and exit with status 1. PNGs carry no timestamp or version metadata, so equal inputs give
byte-identical files.

Input sources: load_input() dispatches on the path. results.csv (or a run directory) goes to
load_csv(); a *.bag (a run recorded with `simulate ... --record`, scripts/record_run) goes to
load_bag(), which joins the run's sample topics on the step number into the columns of
results.csv, in its units. Both return the same plain column dict {name: 1-D float numpy
array}, checked by validate_columns(); summary.yaml beside either file is read when present.
The bag needs rosbag (Debian's python3-rosbag), imported only for bags; the messages are decoded
from the definitions stored in the bag, so the package's generated messages are not needed.
"""

import argparse
import math
import os
import sys
from collections import namedtuple

import numpy as np

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

# --------------------------------------------------------------------------------------------
# Constants and defaults (the simulator's own defaults, include/free_azimuth_ins/math/earth.h)

DEFAULT_R = 6371000.0  # m, radius of the sphere S
DEFAULT_U = 7.292115e-5  # rad/s, Earth's spin rate
DEFAULT_J = 9.81  # m/s^2, gravitational attraction on S

RESULTS_NAME = "results.csv"
SUMMARY_NAME = "summary.yaml"

# Columns the report uses. Any other column in the file is allowed and ignored.
REQUIRED_COLUMNS = (
    "t",
    "lat_true_deg",
    "lon_true_deg",
    "lat_nav_deg",
    "lon_nav_deg",
    "azimuth_true_deg",
    "azimuth_nav_deg",
    "pos_error_m",
    "tilt_rad",
    "alpha_rad",
    "beta_rad",
    "speed_mps",
)

PNG_NAMES = ("position_error.png", "tilt.png", "azimuth.png", "tilt_spectrum.png", "track.png")

PNG_METADATA = {"Software": None}  # no version string; Agg PNGs carry no date by default
DPI = 110
POLAR_LAT_DEG = 80.0  # a route reaching beyond this |latitude| is drawn about the pole
PAD_FACTOR = 8  # zero padding of the FFT: at least this many times the record length
PEAK_MIN_REL = 0.1  # peaks weaker than this fraction of the strongest are not reported
MAX_PEAKS = 3  # per component
VISIBLE_FRACTION = 0.005  # two lines "differ visibly" if this far apart in axis width
SAME_LINE_REL = 1e-3  # lines closer than this (relative) are drawn as one
DISPLAY_LO = 0.8  # the spectrum axis starts at this fraction of 1/T (lines need f >= 1/T)


class ReportError(Exception):
    """A user error: bad input file or option. main() prints it and exits 1."""


class BagInputUnavailable(ReportError):
    """Raised by load_bag() when rosbag cannot be imported (python3-rosbag not installed)."""


# --------------------------------------------------------------------------------------------
# Input


def _is_number(s):
    try:
        float(s)
        return True
    except ValueError:
        return False


def load_csv(path):
    """Read results.csv into {column: float array}. Raises ReportError on any problem."""
    if not os.path.exists(path):
        raise ReportError("%s: file not found" % path)
    if not os.path.isfile(path):
        raise ReportError("%s: not a regular file" % path)
    try:
        with open(path, "r", encoding="utf-8-sig", newline="") as f:
            text = f.read()
    except (OSError, UnicodeDecodeError) as e:
        raise ReportError("%s: cannot read (%s)" % (path, e))
    lines = text.splitlines()
    # Skip blank lines but remember the 1-based line numbers for messages.
    numbered = [(i + 1, ln) for i, ln in enumerate(lines) if ln.strip()]
    if not numbered:
        raise ReportError("%s: file is empty (expected a header row and data rows)" % path)
    header_line, header = numbered[0]
    names = [h.strip() for h in header.split(",")]
    if any(not n for n in names):
        raise ReportError("%s: line %d: header has an empty column name" % (path, header_line))
    dup = sorted({n for n in names if names.count(n) > 1})
    if dup:
        raise ReportError("%s: line %d: duplicate column(s) %s" % (path, header_line, ", ".join(dup)))
    if _is_number(names[0]):
        raise ReportError(
            "%s: line %d: no header row (the first line starts with a number)" % (path, header_line)
        )
    missing = [c for c in REQUIRED_COLUMNS if c not in names]
    if missing:
        raise ReportError(
            "%s: missing column(s) %s (the header has: %s)"
            % (path, ", ".join(missing), ", ".join(names))
        )
    rows = numbered[1:]
    ncol = len(names)
    data = np.empty((len(rows), ncol))
    for r, (lineno, ln) in enumerate(rows):
        fields = ln.split(",")
        if len(fields) != ncol:
            raise ReportError(
                "%s: line %d: %d fields, the header has %d" % (path, lineno, len(fields), ncol)
            )
        for c, s in enumerate(fields):
            try:
                data[r, c] = float(s)
            except ValueError:
                raise ReportError(
                    "%s: line %d: column %s: '%s' is not a number" % (path, lineno, names[c], s.strip())
                )
    cols = {n: data[:, i].copy() for i, n in enumerate(names)}
    cols["_lineno"] = np.array([ln for ln, _ in rows], dtype=float)
    return cols


RAD2DEG = 180.0 / math.pi  # the simulator's kRad2Deg (results.cpp): the same double

# The topics of a run's bag that make the rows of results.csv, one message per output sample
# (scripts/record_run records them): topic -> message type.
BAG_TOPICS = {
    "/monitor/errors": "free_azimuth_ins/NavigationErrors",
    "/nav/solution_sample": "free_azimuth_ins/NavigationSolution",
    "/pendulums/angles_sample": "free_azimuth_ins/PendulumAngles",
    "/integrators/moments_sample": "free_azimuth_ins/CorrectionMoments",
    "/vehicle/truth_sample": "free_azimuth_ins/VehicleTruth",
    "/platform/state_sample": "free_azimuth_ins/PlatformState",
}

# Each column of results.csv from the bag: (topic, value of the message), in the CSV's order
# and units, exactly as ResultsCsv::write (src/lib/config/results.cpp) computes it: degrees are the
# radians times RAD2DEG, one multiplication in double, so the columns are the same doubles.
BAG_COLUMNS = (
    ("t", "/vehicle/truth_sample", lambda m: m.t),
    ("lat_true_deg", "/monitor/errors", lambda m: m.lat_true * RAD2DEG),
    ("lon_true_deg", "/monitor/errors", lambda m: m.lon_true * RAD2DEG),
    ("lat_nav_deg", "/nav/solution_sample", lambda m: m.lat * RAD2DEG),
    ("lon_nav_deg", "/nav/solution_sample", lambda m: m.lon * RAD2DEG),
    ("azimuth_true_deg", "/monitor/errors", lambda m: m.azimuth_true * RAD2DEG),
    ("azimuth_nav_deg", "/nav/solution_sample", lambda m: m.azimuth * RAD2DEG),
    ("pos_error_m", "/monitor/errors", lambda m: m.position_error),
    ("tilt_rad", "/monitor/errors", lambda m: m.tilt),
    ("alpha_rad", "/monitor/errors", lambda m: m.alpha),
    ("beta_rad", "/monitor/errors", lambda m: m.beta),
    ("theta_rad", "/pendulums/angles_sample", lambda m: m.theta),
    ("psi_rad", "/pendulums/angles_sample", lambda m: m.psi),
    ("N12", "/integrators/moments_sample", lambda m: m.N12),
    ("N34", "/integrators/moments_sample", lambda m: m.N34),
    ("heading_true_deg", "/vehicle/truth_sample", lambda m: m.heading * RAD2DEG),
    ("speed_mps", "/vehicle/truth_sample", lambda m: m.speed),
    ("nav_valid", "/nav/solution_sample", lambda m: 1.0 if m.valid else 0.0),
    ("gimbal_outer_deg", "/platform/state_sample", lambda m: m.gimbal.x * RAD2DEG),
    ("gimbal_middle_deg", "/platform/state_sample", lambda m: m.gimbal.y * RAD2DEG),
    ("gimbal_inner_deg", "/platform/state_sample", lambda m: m.gimbal.z * RAD2DEG),
    ("delta_deg", "/platform/state_sample", lambda m: m.precession.x * RAD2DEG),
    ("gamma_deg", "/platform/state_sample", lambda m: m.precession.y * RAD2DEG),
    ("epsilon_deg", "/platform/state_sample", lambda m: m.precession.z * RAD2DEG),
)


def load_bag(path):
    """Read a run's bag into the same column dict as load_csv() (without _lineno).

    The rows are the output samples: the steps of BAG_TOPICS, joined on the step number each
    message carries. A bag cut short (Ctrl-C during a recorded run) may end with a step that
    only some topics reached: such trailing steps are left out. A step missing from a topic
    before that, a step twice on a topic, a missing topic or one of another type is an error.
    """
    try:
        import rosbag  # lazily: the CSV path needs no ROS
    except ImportError as e:
        raise BagInputUnavailable("%s: cannot read bags: rosbag is not importable (%s; "
                                  "install python3-rosbag)" % (path, e))
    if not os.path.exists(path):
        raise ReportError("%s: file not found" % path)
    if not os.path.isfile(path):
        raise ReportError("%s: not a regular file" % path)
    try:
        bag = rosbag.Bag(path, "r")
    except Exception as e:  # ROSBagException, ROSBagFormatException, OSError, ...
        raise ReportError("%s: cannot read as a rosbag (%s)"
                          % (path, str(e).strip() or type(e).__name__))
    by_step = {}
    try:
        info = bag.get_type_and_topic_info().topics
        for topic in sorted(BAG_TOPICS):
            want = BAG_TOPICS[topic]
            if topic not in info:
                raise ReportError(
                    "%s: no topic %s (%s) in the bag: a run's bag records %s (simulate "
                    "--record)" % (path, topic, want, ", ".join(sorted(BAG_TOPICS))))
            if info[topic].msg_type != want:
                raise ReportError("%s: topic %s is %s, not %s"
                                  % (path, topic, info[topic].msg_type, want))
        for topic, msg, _ in bag.read_messages(topics=sorted(BAG_TOPICS)):
            steps = by_step.setdefault(topic, {})
            step = int(msg.step)
            if step in steps:
                raise ReportError("%s: topic %s has step %d twice" % (path, topic, step))
            steps[step] = msg
    except ReportError:
        raise
    except Exception as e:  # a corrupt or truncated bag
        raise ReportError("%s: cannot read the bag's messages (%s)"
                          % (path, str(e).strip() or type(e).__name__))
    finally:
        bag.close()
    for topic in sorted(BAG_TOPICS):
        if not by_step.get(topic):
            raise ReportError("%s: topic %s has no messages" % (path, topic))
    common = set.intersection(*(set(v) for v in by_step.values()))
    if not common:
        raise ReportError("%s: the sample topics have no step in common" % path)
    last = max(common)
    every = set().union(*(set(v) for v in by_step.values()))
    for topic in sorted(BAG_TOPICS):
        holes = sorted(s for s in every if s <= last and s not in by_step[topic])
        if holes:
            raise ReportError("%s: topic %s has no message for step %d (%d step(s) missing "
                              "before the last complete step %d)"
                              % (path, topic, holes[0], len(holes), last))
    steps = sorted(common)
    cols = {}
    for name, topic, value in BAG_COLUMNS:
        msgs = by_step[topic]
        cols[name] = np.array([value(msgs[s]) for s in steps], dtype=float)
    return cols


def resolve_input(path):
    """(kind, data_path, summary_path or None) for a CSV file, a run directory or a bag."""
    if os.path.isdir(path):
        csv_path = os.path.join(path, RESULTS_NAME)
        if not os.path.exists(csv_path):
            raise ReportError("%s: run directory has no %s" % (path, RESULTS_NAME))
        summary = os.path.join(path, SUMMARY_NAME)
        return "csv", csv_path, summary if os.path.isfile(summary) else None
    kind = "bag" if path.endswith(".bag") else "csv"
    summary = os.path.join(os.path.dirname(os.path.abspath(path)), SUMMARY_NAME)
    return kind, path, summary if os.path.isfile(summary) else None


def load_input(path):
    """(columns, source_path, summary_path). Columns are validated."""
    kind, data_path, summary = resolve_input(path)
    cols = load_bag(data_path) if kind == "bag" else load_csv(data_path)
    validate_columns(cols, data_path)
    return cols, data_path, summary


def validate_columns(cols, source):
    """Check what the report relies on: columns present, >= 2 rows, finite, t increasing."""
    missing = [c for c in REQUIRED_COLUMNS if c not in cols]
    if missing:
        raise ReportError("%s: missing column(s) %s" % (source, ", ".join(missing)))
    n = len(cols["t"])
    if n < 2:
        raise ReportError("%s: fewer than 2 data rows (found %d)" % (source, n))
    lineno = cols.get("_lineno")

    def where(i):
        return "line %d" % int(lineno[i]) if lineno is not None else "row %d" % (i + 1)

    for c in REQUIRED_COLUMNS:
        v = np.asarray(cols[c], dtype=float)
        if len(v) != n:
            raise ReportError("%s: column %s has %d values, t has %d" % (source, c, len(v), n))
        bad = np.flatnonzero(~np.isfinite(v))
        if bad.size:
            raise ReportError(
                "%s: %s: column %s is %s (%d non-finite value(s) in that column)"
                % (source, where(bad[0]), c, v[bad[0]], bad.size)
            )
    t = np.asarray(cols["t"], dtype=float)
    dt = np.diff(t)
    bad = np.flatnonzero(dt <= 0)
    if bad.size:
        i = bad[0] + 1
        raise ReportError(
            "%s: %s: time is not increasing (t = %.17g after t = %.17g)"
            % (source, where(i), t[i], t[i - 1])
        )


def read_flat_yaml(path):
    """summary.yaml: flat `key: value` lines -> {key: str}. Comments and quotes stripped."""
    out = {}
    try:
        with open(path, "r", encoding="utf-8") as f:
            for raw in f:
                line = raw.strip()
                if not line or line.startswith("#") or ":" not in line:
                    continue
                k, v = line.split(":", 1)
                v = v.strip()
                if len(v) >= 2 and v[0] == v[-1] and v[0] in "\"'":
                    v = v[1:-1]
                elif " #" in v:
                    v = v.split(" #", 1)[0].strip()
                out[k.strip()] = v
    except (OSError, UnicodeDecodeError) as e:
        raise ReportError("%s: cannot read (%s)" % (path, e))
    return out


# --------------------------------------------------------------------------------------------
# Scenario constants (--scenario-yaml)

EarthConstants = namedtuple("EarthConstants", "R U j g")


def _tiny_yaml_sections(text, sections):
    """Minimal reader for the top-level sections named, written either as
    `section: {k: v, ...}` or as a block of indented `k: v` lines. Only the direct scalar
    children are read. Used only when python3-yaml is not importable."""
    out = {s: {} for s in sections}
    current, child_indent = None, None
    for raw in text.splitlines():
        line = raw.split("#", 1)[0].rstrip()
        if not line.strip():
            continue
        indent = len(line) - len(line.lstrip())
        key, sep, rest = line.strip().partition(":")
        key, rest = key.strip(), rest.strip()
        if indent == 0:
            current, child_indent = (key if key in out else None), None
            if current and rest.startswith("{") and rest.endswith("}"):
                for item in rest[1:-1].split(","):
                    k, s2, v = item.partition(":")
                    if s2:
                        out[current][k.strip()] = v.strip().strip("\"'")
                current = None
            continue
        if current is None or not sep:
            continue
        if child_indent is None:
            child_indent = indent
        if indent == child_indent and rest and not rest.startswith("{"):
            out[current][key] = rest.strip("\"'")
    return out


def read_scenario_constants(path, use_pyyaml=True):
    """EarthConstants(R, U, j, g) from a scenario YAML; missing keys take the defaults and
    scheme g 'auto' (or absent) means j, as in the simulator (Scenario::schemeG)."""
    if not os.path.isfile(path):
        raise ReportError("%s: scenario file not found" % path)
    try:
        with open(path, "r", encoding="utf-8") as f:
            text = f.read()
    except (OSError, UnicodeDecodeError) as e:
        raise ReportError("%s: cannot read (%s)" % (path, e))
    doc = None
    if use_pyyaml:
        try:
            import yaml  # python3-yaml; optional
        except ImportError:
            yaml = None
        if yaml is not None:
            try:
                doc = yaml.safe_load(text)
            except yaml.YAMLError as e:
                raise ReportError("%s: not valid YAML (%s)" % (path, str(e).splitlines()[0]))
            if doc is None:
                doc = {}
            if not isinstance(doc, dict):
                raise ReportError("%s: top level is not a mapping" % path)
    if doc is None:
        doc = _tiny_yaml_sections(text, ("earth", "scheme"))

    def section(name):
        s = doc.get(name)
        if s is None:
            return {}
        if not isinstance(s, dict):
            raise ReportError("%s: %s: is not a mapping" % (path, name))
        return s

    def number(sec, key, default, allow_auto=False):
        v = section(sec).get(key)
        if v is None:
            return default
        if allow_auto and str(v).strip() == "auto":
            return None
        if isinstance(v, bool):
            raise ReportError("%s: %s.%s: '%s' is not a number" % (path, sec, key, v))
        try:
            x = float(v)
        except (TypeError, ValueError):
            raise ReportError("%s: %s.%s: '%s' is not a number" % (path, sec, key, v))
        if not math.isfinite(x):
            raise ReportError("%s: %s.%s: '%s' is not finite" % (path, sec, key, v))
        return x

    R = number("earth", "R", DEFAULT_R)
    U = number("earth", "U", DEFAULT_U)
    j = number("earth", "j", DEFAULT_J)
    g = number("scheme", "g", None, allow_auto=True)
    if g is None:
        g = j
    for name, v in (("earth.R", R), ("earth.j", j), ("scheme.g", g)):
        if v <= 0:
            raise ReportError("%s: %s = %g must be positive" % (path, name, v))
    return EarthConstants(R, U, j, g)


# --------------------------------------------------------------------------------------------
# Spectrum and peaks

Peak = namedtuple("Peak", "freq_hz period_s amplitude")
Line = namedtuple("Line", "key label freq_hz")


def uniform_series(t, x):
    """(dt, x on a uniform grid, resampled?) — linear interpolation if t is not uniform."""
    t = np.asarray(t, dtype=float)
    x = np.asarray(x, dtype=float)
    d = np.diff(t)
    dt = float(np.median(d))
    if np.max(np.abs(d - dt)) <= 1e-6 * dt:
        return dt, x, False
    n = int(math.floor((t[-1] - t[0]) / dt + 1e-9)) + 1
    tu = t[0] + dt * np.arange(n)
    return dt, np.interp(tu, t, x), True


def amplitude_spectrum(x, dt, pad_factor=PAD_FACTOR):
    """One-sided amplitude spectrum of uniformly sampled x (step dt, s).

    The linear trend is removed, a Hann window applied and the FFT zero-padded to a power of
    two >= pad_factor * len(x). Scaled so a sinusoid of amplitude A well inside the band peaks
    at A. Returns (frequency in Hz, amplitude in the units of x)."""
    x = np.asarray(x, dtype=float)
    n = len(x)
    if n < 2:
        raise ValueError("amplitude_spectrum needs at least 2 samples")
    k = np.arange(n, dtype=float)
    a, b = np.polyfit(k, x, 1) if n > 2 else (0.0, float(np.mean(x)))
    y = x - (a * k + b)
    if np.max(np.abs(y)) <= 1e-12 * np.max(np.abs(x)):
        y = np.zeros(n)  # a pure trend: what is left is rounding, not a signal
    w = np.hanning(n) if n > 2 else np.ones(n)
    nfft = 1 << int(math.ceil(math.log2(max(pad_factor * n, 2))))
    spec = np.abs(np.fft.rfft(y * w, nfft)) * (2.0 / np.sum(w))
    f = np.fft.rfftfreq(nfft, dt)
    return f, spec


def find_peaks(f, amp, f_min=0.0, f_max=None, max_peaks=MAX_PEAKS, min_rel=PEAK_MIN_REL):
    """Dominant local maxima of amp(f) in [f_min, f_max], strongest first.

    Each maximum is refined by fitting a parabola to log(amplitude) at the three bins around
    it (exact for a Gaussian, a close fit to the Hann main lobe). Peaks below min_rel times the
    strongest in the band are dropped (Hann side lobes are at 0.028). Returns [Peak]."""
    f = np.asarray(f, dtype=float)
    amp = np.asarray(amp, dtype=float)
    if f_max is None:
        f_max = f[-1]
    if len(amp) < 3:
        return []
    inner = np.arange(1, len(amp) - 1)
    is_max = (amp[inner] > amp[inner - 1]) & (amp[inner] >= amp[inner + 1]) & (amp[inner] > 0)
    idx = inner[is_max]
    idx = idx[(f[idx] >= f_min) & (f[idx] <= f_max)]
    if idx.size == 0:
        return []
    df = f[1] - f[0]
    peaks = []
    for i in idx:
        a0, a1, a2 = amp[i - 1], amp[i], amp[i + 1]
        fi, ai = f[i], a1
        if a0 > 0 and a2 > 0:
            l0, l1, l2 = math.log(a0), math.log(a1), math.log(a2)
            den = l0 - 2.0 * l1 + l2
            if den < 0:
                p = 0.5 * (l0 - l2) / den
                if abs(p) <= 1.0:
                    fi = f[i] + p * df
                    ai = math.exp(l1 - 0.25 * (l0 - l2) * p)
        peaks.append(Peak(fi, 1.0 / fi if fi > 0 else math.inf, ai))
    peaks.sort(key=lambda p: (-p.amplitude, p.freq_hz))
    top = peaks[0].amplitude
    return [p for p in peaks if p.amplitude >= min_rel * top][:max_peaks]


def theoretical_lines(consts, v_mean, lat_mean_deg):
    """All candidate lines (before band and visibility checks), as
    (schuler, ch3_along, ch3_across, foucault, earth) Line or None."""
    R, U, j, g = consts
    schuler = Line("schuler", "Schuler √(g/R)", math.sqrt(g / R) / (2 * math.pi))
    g_app = j - v_mean ** 2 / R
    along = (
        Line("ch3_along", "ch.3 along-track √(g'/R), g' = j − v²/R", math.sqrt(g_app / R) / (2 * math.pi))
        if g_app > 0
        else None
    )
    across = Line("ch3_across", "ch.3 across-track √(j/R)", math.sqrt(j / R) / (2 * math.pi))
    fouc_f = abs(U * math.sin(math.radians(lat_mean_deg))) / (2 * math.pi)
    foucault = Line("foucault", "Foucault U·sin φ̄", fouc_f) if fouc_f > 0 else None
    earth = Line("earth", "Earth rate U", abs(U) / (2 * math.pi)) if U != 0 else None
    return schuler, along, across, foucault, earth


def _axis_pos(f, band):
    lo, hi = band
    return (math.log10(f) - math.log10(lo)) / (math.log10(hi) - math.log10(lo))


def differ_visibly(f1, f2, band):
    """Whether two frequencies are at least VISIBLE_FRACTION of the (log) axis width apart."""
    return abs(_axis_pos(f1, band) - _axis_pos(f2, band)) >= VISIBLE_FRACTION


def select_lines(candidates, band):
    """The lines to mark inside band, plus notes about the ones left out."""
    schuler, along, across, foucault, earth = candidates
    lo, hi = band
    lines, notes = [], []
    chosen = [schuler]
    if along is not None and differ_visibly(along.freq_hz, across.freq_hz, band):
        chosen += [along, across]
    elif along is None:
        notes.append("ch.3 along-track mode: none (v²/R ≥ j, no apparent gravity)")
        chosen.append(across)
    else:
        notes.append(
            "ch.3 modes √(g'/R) and √(j/R) not marked separately: at the mean speed they differ "
            "by %.2g %% (not visible on this axis)"
            % (100 * abs(across.freq_hz - along.freq_hz) / across.freq_hz)
        )
    chosen += [ln for ln in (foucault, earth) if ln is not None]
    if earth is None:
        notes.append("U = 0: no Foucault or Earth-rate lines")
    for ln in chosen:
        if lo <= ln.freq_hz <= hi:
            lines.append(ln)
        else:
            why = "longer than the record" if ln.freq_hz < lo else "above the plotted band"
            notes.append("%s (%s) not marked: %s" % (ln.label, format_period(1 / ln.freq_hz), why))
    # Merge lines that coincide (e.g. Schuler with the scheme's g = j and ch.3 √(j/R)).
    merged = []
    for ln in lines:
        for i, m in enumerate(merged):
            if abs(m.freq_hz - ln.freq_hz) <= SAME_LINE_REL * m.freq_hz:
                merged[i] = Line(m.key + "+" + ln.key, m.label + " = " + ln.label, m.freq_hz)
                break
        else:
            merged.append(ln)
    return merged, notes


def nearest_line(freq, lines):
    if not lines:
        return None, math.nan
    best = min(lines, key=lambda ln: abs(math.log(freq / ln.freq_hz)))
    return best, (1.0 / freq - 1.0 / best.freq_hz) / (1.0 / best.freq_hz)


# --------------------------------------------------------------------------------------------
# Formatting helpers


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


def fmt(x, unit=""):
    if x is None or (isinstance(x, float) and not math.isfinite(x)):
        return "n/a"
    s = "%.4g" % x
    return s + (" " + unit if unit else "")


def wrap180(deg):
    return (np.asarray(deg) + 180.0) % 360.0 - 180.0


def azimuth_error(cols):
    """Computed minus true azimuth, deg, wrapped to [-180, 180)."""
    return wrap180(cols["azimuth_nav_deg"] - cols["azimuth_true_deg"])


def azimuth_units(max_abs_deg):
    """(unit, factor from deg): deg from 1 deg up, else arcsec."""
    return ("deg", 1.0) if max_abs_deg >= 1.0 else ("arcsec", 3600.0)


# --------------------------------------------------------------------------------------------
# Plots


def _style():
    plt.style.use("default")
    plt.rcParams.update(
        {
            "figure.figsize": (9.0, 5.0),
            "axes.grid": True,
            "grid.alpha": 0.35,
            "axes.formatter.useoffset": False,
            "legend.fontsize": 9,
            "path.simplify": True,
        }
    )


def _save(fig, path):
    fig.savefig(path, dpi=DPI, metadata=PNG_METADATA)
    plt.close(fig)


def spans_decades(v, decades=2.0):
    p = np.asarray(v)[np.asarray(v) > 0]
    return p.size >= 2 and p.max() / p.min() >= 10 ** decades


def plot_position_error(cols, title, path):
    th = cols["t"] / 3600.0
    e = cols["pos_error_m"]
    fig, ax = plt.subplots()
    ax.plot(th, e, lw=1.0, color="C0", label="position error")
    i = int(np.argmax(e))
    ax.plot([th[i]], [e[i]], "o", color="C3", ms=5, label="max %.4g m at %.3g h" % (e[i], th[i]))
    if spans_decades(e):
        ax.set_yscale("log")
    ax.set_xlabel("time (h)")
    ax.set_ylabel("position error (m)")
    ax.set_title("%s: position error (great-circle distance, computed vs true)" % title)
    ax.legend(loc="best")
    fig.tight_layout()
    _save(fig, path)


def plot_tilt(cols, title, path):
    th = cols["t"] / 3600.0
    fig, ax = plt.subplots()
    ax.plot(th, cols["alpha_rad"], lw=0.9, color="C0", label="α (about platform x)")
    ax.plot(th, cols["beta_rad"], lw=0.9, color="C1", label="β (about platform y)")
    ax.plot(th, cols["tilt_rad"], lw=1.2, color="k", label="total tilt")
    ax.axhline(0.0, color="0.5", lw=0.6)
    ax.set_xlabel("time (h)")
    ax.set_ylabel("angle to the local level (rad)")
    ax.set_title("%s: platform tilt" % title)
    ax.ticklabel_format(axis="y", style="sci", scilimits=(-3, 3))
    ax.legend(loc="best")
    fig.tight_layout()
    _save(fig, path)


def plot_azimuth(cols, title, path):
    th = cols["t"] / 3600.0
    err = azimuth_error(cols)
    unit, scale = azimuth_units(float(np.max(np.abs(err))))
    fig, ax = plt.subplots()
    ax.plot(th, err * scale, lw=1.0, color="C2", label="computed − true")
    ax.axhline(0.0, color="0.5", lw=0.6)
    ax.set_xlabel("time (h)")
    ax.set_ylabel("azimuth error (%s)" % unit)
    ax.set_title("%s: platform azimuth error (y axis from North toward East)" % title)
    ax.ticklabel_format(axis="y", style="sci", scilimits=(-3, 4))
    ax.legend(loc="best")
    fig.tight_layout()
    _save(fig, path)


def plot_spectrum(spec, title, path):
    from matplotlib.ticker import FuncFormatter, LogLocator

    f_ch = spec["f"] * 3600.0  # cycles per hour
    lo, hi = spec["band"][0] * 3600.0 * DISPLAY_LO, spec["band"][1] * 3600.0
    fig, ax = plt.subplots(figsize=(9.0, 6.4))
    sel = (f_ch >= lo) & (f_ch <= hi)
    ymax, ymin = 0.0, math.inf
    for name, color, greek in (("alpha", "C0", "α"), ("beta", "C1", "β")):
        amp = spec["amp"][name]
        if amp is None:
            ax.plot([], [], color=color, label="%s: identically zero" % greek)
            continue
        a = amp[sel]
        pos = a[a > 0]
        if pos.size:
            ymax, ymin = max(ymax, pos.max()), min(ymin, pos.min())
        ax.plot(f_ch[sel], np.where(a > 0, a, np.nan), lw=1.0, color=color, label=greek)
        ps = spec["peaks"][name]
        if ps:
            ax.plot([p.freq_hz * 3600.0 for p in ps], [p.amplitude for p in ps], "v",
                    color=color, ms=7, mec="k", mew=0.5,
                    label="%s peaks: %s" % (greek, ", ".join(format_period(p.period_s) for p in ps)))
    if ymax > 0:
        ax.set_yscale("log")
        ax.set_ylim(max(ymin * 0.5, ymax * 1e-6), ymax * 10)
    else:
        ax.text(0.5, 0.5, "no tilt signal (α and β identically zero after detrending)",
                transform=ax.transAxes, ha="center", va="center")
    ax.set_xscale("log")
    ax.set_xlim(lo, hi)
    ax.xaxis.set_major_locator(LogLocator(base=10, subs=(1.0, 2.0, 5.0)))
    ax.xaxis.set_major_formatter(FuncFormatter(lambda x, _: "%g" % x))
    ax.xaxis.set_minor_formatter(FuncFormatter(lambda x, _: ""))
    styles = ["--", "-.", ":", (0, (5, 2, 1, 2)), (0, (1, 1))]
    for k, ln in enumerate(spec["lines"]):
        fl = ln.freq_hz * 3600.0
        ax.axvline(fl, color="C%d" % (3 + k), ls=styles[k % len(styles)], lw=1.3,
                   label="%s: %s" % (ln.label, format_period(1.0 / ln.freq_hz)))
    ax.set_xlabel("frequency (cycles/h)")
    ax.set_ylabel("amplitude (rad)")
    ax.set_title("%s: tilt spectrum (Hann window, zero-padded FFT)" % title, fontsize=11)
    ax.legend(loc="upper center", bbox_to_anchor=(0.5, -0.12), ncol=2, fontsize=8, frameon=False)
    fig.tight_layout()
    _save(fig, path)


def plot_track(cols, title, path, R=DEFAULT_R):
    lat_t, lon_t = cols["lat_true_deg"], cols["lon_true_deg"]
    lat_n, lon_n = cols["lat_nav_deg"], cols["lon_nav_deg"]
    polar = float(np.max(np.abs(lat_t))) > POLAR_LAT_DEG
    fig, ax = plt.subplots(figsize=(8.0, 7.0) if polar else None)
    if polar:
        north = float(np.max(lat_t)) >= -float(np.min(lat_t))
        s = 1.0 if north else -1.0

        def proj(lat, lon):  # azimuthal equidistant about the pole, km
            rho = R / 1000.0 * np.radians(90.0 - s * np.asarray(lat))
            lam = np.radians(lon)
            return rho * np.sin(lam), -s * rho * np.cos(lam)

        xt, yt = proj(lat_t, lon_t)
        xn, yn = proj(lat_n, lon_n)
        colat_max = float(np.max(90.0 - s * lat_t))
        step = 5.0 if colat_max <= 20 else 10.0 if colat_max <= 60 else 30.0
        ring = np.linspace(0, 360, 361)
        for c in np.arange(step, colat_max + step, step):
            gx, gy = proj(np.full_like(ring, s * (90.0 - c)), ring)
            ax.plot(gx, gy, color="0.8", lw=0.6)
            ax.text(0, -s * (R / 1000.0 * math.radians(c)), "%g°%s" % (90 - c, "N" if north else "S"),
                    fontsize=7, color="0.5", ha="left", va="bottom")
        rmax = R / 1000.0 * math.radians(math.ceil(colat_max / step) * step)
        for lon in range(0, 360, 30):
            gx, gy = proj(np.array([90.0 * s, s * (90.0 - rmax / (R / 1000.0) * 180 / math.pi)]),
                          np.array([lon, lon]))
            ax.plot(gx, gy, color="0.8", lw=0.6)
            ax.text(gx[1] * 1.04, gy[1] * 1.04, "%d°" % (lon if lon <= 180 else lon - 360),
                    fontsize=7, color="0.5", ha="center", va="center")
        ax.plot([0], [0], "+", color="0.3", ms=10)
        ax.grid(False)
        ax.set_aspect("equal", adjustable="datalim")
        ax.set_xlabel("km (azimuthal equidistant about the %s pole)" % ("North" if north else "South"))
        ax.set_ylabel("km")
        x_t, y_t, x_n, y_n = xt, yt, xn, yn
    else:
        lon_tu = np.degrees(np.unwrap(np.radians(lon_t)))
        lon_nu = lon_tu + wrap180(lon_n - lon_t)
        x_t, y_t, x_n, y_n = lon_tu, lat_t, lon_nu, lat_n
        lat_mid = 0.5 * (float(np.max(lat_t)) + float(np.min(lat_t)))
        ax.set_aspect(1.0 / max(math.cos(math.radians(lat_mid)), 0.05), adjustable="datalim")
        ax.set_xlabel("longitude (deg E)")
        ax.set_ylabel("latitude (deg N)")
    ax.plot(x_t, y_t, color="C0", lw=2.2, label="true")
    ax.plot(x_n, y_n, color="C3", lw=1.0, ls="--", label="computed")
    ax.plot([x_t[0]], [y_t[0]], "o", color="g", ms=8, label="start", zorder=5)
    ax.plot([x_t[-1]], [y_t[-1]], "s", color="k", ms=7, label="end (true)", zorder=5)
    ax.plot([x_n[-1]], [y_n[-1]], "x", color="C3", ms=9, mew=2, label="end (computed)", zorder=6)
    ax.set_title("%s: track" % title)
    ax.legend(loc="best")
    fig.tight_layout()
    _save(fig, path)


# --------------------------------------------------------------------------------------------
# Analysis and summary


def analyse_spectrum(cols, consts):
    dt, alpha, res_a = uniform_series(cols["t"], cols["alpha_rad"])
    _, beta, _ = uniform_series(cols["t"], cols["beta_rad"])
    T = dt * (len(alpha) - 1)
    f, amp_a = amplitude_spectrum(alpha, dt)
    _, amp_b = amplitude_spectrum(beta, dt)
    nyq = 0.5 / dt
    f_lo = 1.0 / T if T > 0 else f[1]
    f_lo = min(f_lo, nyq / 10)
    v_mean = float(np.mean(cols["speed_mps"]))
    lat_mean = float(np.mean(cols["lat_true_deg"]))
    cands = theoretical_lines(consts, v_mean, lat_mean)
    amps = {"alpha": amp_a, "beta": amp_b}
    for k in amps:
        if not np.any(amps[k] > 0) or np.max(amps[k]) <= 1e-300:
            amps[k] = None
    peaks = {k: (find_peaks(f, a, f_min=f_lo, f_max=nyq) if a is not None else []) for k, a in amps.items()}
    strongest = max((p for ps in peaks.values() for p in ps[:1]), key=lambda p: p.freq_hz, default=None)
    f_hi = 4.0 * cands[0].freq_hz
    if strongest is not None:
        f_hi = max(f_hi, 1.5 * strongest.freq_hz)
    f_hi = min(f_hi, nyq)
    if f_hi <= f_lo * 1.5:
        f_hi = nyq
    band = (f_lo, f_hi)
    for k in peaks:  # report only what the plot shows
        peaks[k] = [p for p in peaks[k] if p.freq_hz <= f_hi]
    lines, notes = select_lines(cands, band)
    along, across = cands[1], cands[2]
    if any("ch3" in ln.key for ln in lines) and along is not None:
        sep = abs(across.freq_hz - along.freq_hz)
        if sep < 2.0 / T:
            notes.append(
                "the record (%s) is too short to resolve the two ch.3 modes (the Hann main lobe "
                "needs ≳ %s); a single peak between them is a blend of both"
                % (format_period(T), format_period(2.0 / sep))
            )
    if res_a:
        notes.append("time steps are not uniform: series linearly resampled at dt = %g s" % dt)
    return {
        "f": f, "amp": amps, "peaks": peaks, "band": band, "lines": lines, "notes": notes,
        "dt": dt, "T": T, "v_mean": v_mean, "lat_mean": lat_mean, "consts": consts,
        "nfft": 2 * (len(f) - 1),
    }


def write_summary(path, cols, spec, summ, title, data_path, summary_path):
    t = cols["t"]
    e = cols["pos_error_m"]
    az = azimuth_error(cols)
    az_max = float(np.max(np.abs(az)))
    unit, scale = azimuth_units(az_max)
    i_max = int(np.argmax(e))

    def sf(key):
        if key not in summ:
            return None
        try:
            return float(summ[key])
        except ValueError:
            return None

    R, U, j, g = spec["consts"]
    L = []
    L.append("# %s" % title)
    L.append("")
    L.append("Input: `%s`%s" % (data_path, (" and `%s`" % summary_path) if summary_path else " (no summary.yaml)"))
    L.append("")
    L.append("| quantity | value |")
    L.append("| --- | --- |")
    L.append("| scenario | %s |" % summ.get("scenario", "n/a"))
    if summ.get("interrupted") == "true":
        L.append("| interrupted | **yes** |")
    L.append("| duration | %.4g h (%g s; %d samples every %g s) |"
             % ((t[-1] - t[0]) / 3600, t[-1] - t[0], len(t), spec["dt"]))
    L.append("| steps | %s |" % summ.get("steps", "n/a"))
    mx = sf("max_position_error_m")
    sampled = "%s at %.4g h in the samples" % (fmt(float(e[i_max]), "m"), t[i_max] / 3600)
    L.append("| max position error | %s |" % (
        "%s (summary.yaml, every step); %s" % (fmt(mx, "m"), sampled) if mx is not None else sampled))
    fe = sf("final_position_error_m")
    L.append("| final position error | %s |" % fmt(fe if fe is not None else float(e[-1]), "m"))
    mt = sf("max_tilt_rad")
    L.append("| max tilt | %s |" % fmt(mt if mt is not None else float(np.max(cols["tilt_rad"])), "rad"))
    ma = sf("max_azimuth_error_rad")
    L.append("| max azimuth error | %s %s in results.csv%s |"
             % (fmt(az_max * scale), unit,
                (" (%s rad every step, summary.yaml)" % fmt(ma)) if ma is not None else ""))
    L.append("| real-time factor | %s |" % (fmt(sf("realtime_factor")) if sf("realtime_factor") is not None else "n/a"))
    L.append("| mean speed, mean latitude | %.4g m/s, %.4g° |" % (spec["v_mean"], spec["lat_mean"]))
    L.append("| constants | R = %g m, U = %g rad/s, j = %g m/s², scheme g = %g m/s² |" % (R, U, j, g))
    L.append("")
    L.append("## Tilt spectrum")
    L.append("")
    L.append("Linear trend removed, Hann window, zero-padded FFT (%d points); record %s, "
             "resolution 1/T = %.4g cycles/h; band %.4g–%.4g cycles/h."
             % (spec["nfft"], format_period(spec["T"]), 3600 / spec["T"],
                spec["band"][0] * 3600, spec["band"][1] * 3600))
    L.append("")
    L.append("Marked lines:")
    for ln in spec["lines"]:
        L.append("- %s: %s (%.4g cycles/h)" % (ln.label, format_period(1 / ln.freq_hz), ln.freq_hz * 3600))
    for n in spec["notes"]:
        L.append("- note: %s" % n)
    L.append("")
    L.append("Dominant peaks (strongest first):")
    L.append("")
    any_peak = False
    for name, greek in (("alpha", "alpha"), ("beta", "beta")):
        if spec["amp"][name] is None:
            L.append("- %s: identically zero after detrending, no peaks" % greek)
            continue
        for p in spec["peaks"][name]:
            any_peak = True
            ln, rel = nearest_line(p.freq_hz, spec["lines"])
            cmp_txt = ("; %s %s (%+.2f %%)" % (ln.label, format_period(1 / ln.freq_hz), 100 * rel)
                       if ln is not None else "; no marked line")
            L.append("- %s: peak at %s, amplitude %s rad%s"
                     % (greek, format_period(p.period_s), fmt(p.amplitude), cmp_txt))
    if not any_peak:
        L.append("- none in the band")
    L.append("")
    L.append("## Plots")
    L.append("")
    for name, caption in (("position_error.png", "position error"), ("tilt.png", "tilt"),
                          ("azimuth.png", "azimuth error"), ("tilt_spectrum.png", "tilt spectrum"),
                          ("track.png", "track")):
        L.append("![%s](%s)" % (caption, name))
        L.append("")
    with open(path, "w", encoding="utf-8") as f:
        f.write("\n".join(L).rstrip() + "\n")


def make_report(input_path, output_dir, scenario_yaml=None, title=None):
    """Everything main() does, raising ReportError for user errors. Returns the summary path."""
    cols, data_path, summary_path = load_input(input_path)
    summ = read_flat_yaml(summary_path) if summary_path else {}
    consts = (read_scenario_constants(scenario_yaml) if scenario_yaml
              else EarthConstants(DEFAULT_R, DEFAULT_U, DEFAULT_J, DEFAULT_J))
    if not title:
        title = summ.get("scenario") or os.path.basename(
            os.path.dirname(os.path.abspath(data_path))) or "run"
    try:
        os.makedirs(output_dir, exist_ok=True)
    except OSError as e:
        raise ReportError("%s: cannot create output directory (%s)" % (output_dir, e))
    if not os.access(output_dir, os.W_OK):
        raise ReportError("%s: output directory is not writable" % output_dir)
    _style()
    spec = analyse_spectrum(cols, consts)
    plot_position_error(cols, title, os.path.join(output_dir, "position_error.png"))
    plot_tilt(cols, title, os.path.join(output_dir, "tilt.png"))
    plot_azimuth(cols, title, os.path.join(output_dir, "azimuth.png"))
    plot_spectrum(spec, title, os.path.join(output_dir, "tilt_spectrum.png"))
    plot_track(cols, title, os.path.join(output_dir, "track.png"), R=consts.R)
    out = os.path.join(output_dir, "summary.md")
    write_summary(out, cols, spec, summ, title, data_path, summary_path)
    return out


def main(argv=None):
    ap = argparse.ArgumentParser(
        prog="report.py",
        description="Plots and a markdown summary of a free_azimuth_ins run (results.csv or "
        "the run's bag).")
    ap.add_argument("input", help="results.csv, a run directory holding it, or a run's .bag "
                    "(simulate --record)")
    ap.add_argument("--output", required=True, help="directory for the PNGs and summary.md")
    ap.add_argument("--scenario-yaml", help="scenario file: earth R, U, j and scheme g")
    ap.add_argument("--title", help="title for the plots and summary (default: scenario name)")
    args = ap.parse_args(argv)
    try:
        out = make_report(args.input, args.output, args.scenario_yaml, args.title)
    except ReportError as e:
        print("report.py: error: %s" % e, file=sys.stderr)
        return 1
    print("report.py: wrote %s and %d plots in %s" % (os.path.basename(out), len(PNG_NAMES), args.output))
    return 0


if __name__ == "__main__":
    sys.exit(main())
