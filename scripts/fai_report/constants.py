"""The Earth and scheme constants a run used: R, U, j (earth), g, H, k (scheme).

The simulator writes them into summary.yaml (earth: {R, U, j}, scheme: {g, H, k}, auto values
resolved; src/lib/config/results.cpp). A scenario file has the same keys, where absent keys take
the simulator's defaults (include/free_azimuth_ins/math/earth.h, config/scenario.h) and
scheme g and k may be `auto`: g = j, k = H g / R, the tuning (2.48).
"""

import math
import os
from collections import namedtuple

from . import inputs
from .errors import ReportError

RunConstants = namedtuple("RunConstants", "R U j g H k")

# The simulator's defaults, used for a scenario file's absent keys and, with a warning, when
# nothing says what the run used.
DEFAULT_R = 6371000.0  # m, radius of the sphere S
DEFAULT_U = 7.292115e-5  # rad/s, Earth's spin rate
DEFAULT_J = 9.81  # m/s^2, gravitational attraction on S
DEFAULT_H = 1.0  # N m s, angular momentum of each gyro pair

# k differs from the tuning H g / R by more than this (relative): the scheme is mis-tuned.
MISTUNED_REL = 1e-9

SECTIONS = (("earth", ("R", "U", "j")), ("scheme", ("g", "H", "k")))


def tuned_gain(R, g, H):
    """The tuning (2.48): k = H g / R."""
    return H * g / R


def make_constants(R=DEFAULT_R, U=DEFAULT_U, j=DEFAULT_J, g=None, H=DEFAULT_H, k=None):
    """RunConstants with the simulator's rules: g None means j, k None means H g / R."""
    g = j if g is None else g
    k = tuned_gain(R, g, H) if k is None else k
    return RunConstants(R, U, j, g, H, k)


def is_mistuned(c):
    return abs(c.k - tuned_gain(c.R, c.g, c.H)) > MISTUNED_REL * abs(tuned_gain(c.R, c.g, c.H))


def _check_positive(c, path):
    for name, v in (("earth.R", c.R), ("earth.j", c.j), ("scheme.g", c.g), ("scheme.H", c.H),
                    ("scheme.k", c.k)):
        if v <= 0:
            raise ReportError("%s: %s = %g must be positive" % (path, name, v))
    return c


def _section(doc, name, path):
    s = doc.get(name)
    if s is None:
        return {}
    if not isinstance(s, dict):
        raise ReportError("%s: %s: is not a mapping" % (path, name))
    return s


def _number(sec, name, key, path, allow_auto):
    v = sec.get(key)
    if v is None:
        return None
    if allow_auto and isinstance(v, str) and v.strip() == "auto":
        return None
    if isinstance(v, bool):
        raise ReportError("%s: %s.%s: '%s' is not a number" % (path, name, key, v))
    try:
        x = float(v)
    except (TypeError, ValueError):
        raise ReportError("%s: %s.%s: '%s' is not a number" % (path, name, key, v))
    if not math.isfinite(x):
        raise ReportError("%s: %s.%s: '%s' is not finite" % (path, name, key, v))
    return x


def constants_from_scenario(doc, path):
    """RunConstants from a scenario mapping: absent keys default, g and k may be auto."""
    earth, scheme = _section(doc, "earth", path), _section(doc, "scheme", path)
    kw = {}
    for key in ("R", "U", "j"):
        v = _number(earth, "earth", key, path, allow_auto=False)
        if v is not None:
            kw[key] = v
    for key in ("g", "H", "k"):
        v = _number(scheme, "scheme", key, path, allow_auto=key != "H")
        if v is not None:
            kw[key] = v
    return _check_positive(make_constants(**kw), path)


def read_scenario_constants(path):
    """RunConstants from a scenario YAML file (--scenario-yaml, a bag's scenario copy)."""
    return constants_from_scenario(inputs.read_yaml_mapping(path, "scenario file"), path)


def constants_from_summary(summ, path):
    """RunConstants from summary.yaml's earth and scheme sections, or None when it has neither
    (a summary written before they were recorded). Written resolved: every key must be there."""
    if not any(name in summ for name, _ in SECTIONS):
        return None
    vals = {}
    for name, keys in SECTIONS:
        sec = _section(summ, name, path)
        for key in keys:
            v = _number(sec, name, key, path, allow_auto=False)
            if v is None:
                raise ReportError("%s: %s.%s is missing (the simulator writes earth R, U, j and "
                                  "scheme g, H, k together)" % (path, name, key))
            vals[key] = v
    return _check_positive(RunConstants(**vals), path)


Choice = namedtuple("Choice", "consts source warning notes")


def _describe(c):
    return "R = %.10g m, U = %.10g rad/s, j = %.10g m/s², g = %.10g m/s², H = %.10g N m s, " \
           "k = %.10g N m/(rad s)" % tuple(c)


def _differ(a, b):
    return any(abs(x - y) > 1e-12 * max(abs(x), abs(y)) for x, y in zip(a, b))


def choose_constants(kind, data_path, summ, summary_path, scenario_yaml=None):
    """Which constants the report uses, and from where (Choice). Order: --scenario-yaml, the
    summary's sections, a bag's scenario copy, the defaults (with a warning)."""
    from_summary = constants_from_summary(summ, summary_path) if summary_path else None
    notes = []
    if scenario_yaml:
        c = read_scenario_constants(scenario_yaml)
        if from_summary is not None and _differ(c, from_summary):
            notes.append("--scenario-yaml's constants differ from %s's (%s); the report uses "
                         "--scenario-yaml's" % (inputs.SUMMARY_NAME, _describe(from_summary)))
        return Choice(c, "`%s` (--scenario-yaml)" % scenario_yaml, None, notes)
    if from_summary is not None:
        return Choice(from_summary, "`%s`" % summary_path, None, notes)
    if kind == "bag" and os.path.isfile(data_path + inputs.SCENARIO_COPY_SUFFIX):
        copy = data_path + inputs.SCENARIO_COPY_SUFFIX
        return Choice(read_scenario_constants(copy), "`%s` (the bag's scenario)" % copy, None,
                      notes)
    c = make_constants()
    if summary_path:
        why = ("%s has no earth and scheme constants (written before the simulator recorded "
               "them)" % summary_path)
    else:
        why = "%s: no %s beside it" % (data_path, inputs.SUMMARY_NAME)
    if kind == "bag":
        why += " and no %s" % (os.path.basename(data_path) + inputs.SCENARIO_COPY_SUFFIX)
    warning = ("%s: the spectrum's lines assume the simulator's defaults (%s); give the run's "
               "scenario with --scenario-yaml if it set others" % (why, _describe(c)))
    return Choice(c, "the simulator's defaults (nothing recorded them)", warning, notes)
