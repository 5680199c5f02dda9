"""Reading a run: results.csv, a run directory, a run's bag, summary.yaml.

load_input() dispatches on the path. results.csv (or a run directory) goes to load_csv(); a
*.bag (a run recorded with `simulate ... --record`, scripts/record_run) goes to load_bag(),
which joins the run's sample topics on the step number into the columns of results.csv, in its
units. Both return the same plain column dict {name: 1-D float numpy array}, checked by
validate_columns(); summary.yaml beside either file is read when present (read_summary()).
The bag needs rosbag (Debian's python3-rosbag), imported only for bags; the messages are decoded
from the definitions stored in the bag, so the package's generated messages are not needed.
"""

import math
import os

import numpy as np

from .errors import BagInputUnavailable, ReportError

RESULTS_NAME = "results.csv"
SUMMARY_NAME = "summary.yaml"
SCENARIO_COPY_SUFFIX = ".scenario.yaml"  # record_run copies the scenario to <bag> + this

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
# Used when present: 1 where the navigation computer reports a valid solution, 0 where not.
NAV_VALID_COLUMN = "nav_valid"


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


RAD2DEG = 180.0 / math.pi  # the simulator's kRadToDeg (math/units.h): the same double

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
    except rosbag.ROSBagUnindexedException:  # its recorder was killed before closing it
        size = os.path.getsize(path)
        if size < 4096 + 13:  # rosbag writes the magic line and a 4096-byte header record first
            raise ReportError("%s: cannot read as a rosbag (%d bytes: too short to hold a bag "
                              "header, so no reindex can repair it)" % (path, size))
        base = path[:-4] if path.endswith(".bag") else path
        raise ReportError("%s is not indexed: its recorder stopped without closing it (killed?)."
                          " Repair it with `rosbag reindex %s` (it keeps the original as "
                          "%s.orig.bag), then run the report again" % (path, path, base))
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
    if NAV_VALID_COLUMN in cols:
        v = np.asarray(cols[NAV_VALID_COLUMN], dtype=float)
        if len(v) != n:
            raise ReportError("%s: column %s has %d values, t has %d"
                              % (source, NAV_VALID_COLUMN, len(v), n))
        bad = np.flatnonzero((v != 0) & (v != 1))
        if bad.size:
            raise ReportError("%s: %s: column %s is %s (0 or 1 expected; %d such value(s))"
                              % (source, where(bad[0]), NAV_VALID_COLUMN, v[bad[0]], bad.size))


def _yaml_module(path):
    try:
        import yaml  # python3-yaml, imported only when a YAML file is read
    except ImportError as e:
        raise ReportError("%s: cannot read YAML: the yaml module is not importable (%s; install "
                          "python3-yaml)" % (path, e))
    return yaml


def read_yaml_mapping(path, what="file"):
    """A YAML file whose top level is a mapping -> dict (empty file: {})."""
    if not os.path.isfile(path):
        raise ReportError("%s: %s not found" % (path, what))
    yaml = _yaml_module(path)
    try:
        with open(path, "r", encoding="utf-8") as f:
            text = f.read()
    except (OSError, UnicodeDecodeError) as e:
        raise ReportError("%s: cannot read (%s)" % (path, e))
    try:
        doc = yaml.safe_load(text)
    except yaml.YAMLError as e:
        raise ReportError("%s: not valid YAML (%s)" % (path, " ".join(str(e).split())))
    if doc is None:
        return {}
    if not isinstance(doc, dict):
        raise ReportError("%s: the top level is not a mapping" % path)
    return doc


def read_summary(path):
    """summary.yaml -> dict, values as YAML types (numbers, bools, the constants' sections)."""
    return read_yaml_mapping(path, "summary")


def summary_number(summ, key, path):
    """summary[key] as a float, None when absent; a value that is not a number is an error."""
    if key not in summ:
        return None
    v = summ[key]
    if isinstance(v, bool) or not isinstance(v, (int, float)):
        raise ReportError("%s: %s: %r is not a number" % (path, key, v))
    return float(v)
