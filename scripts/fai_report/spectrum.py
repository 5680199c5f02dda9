"""The tilt's spectrum: amplitude spectrum, its peaks and the theoretical lines to compare.

Lines (with the run's constants, constants.py): the Schuler frequency sqrt(g/R) of the scheme's
g, chapter III's two tilt modes sqrt(g'/R), g' = j - v^2/R (along track) and sqrt(j/R) (across,
(3.27)), the Foucault rate U sin(mean latitude), the Earth rate U, and for a scheme whose k is
not the tuning (2.48) the loop's own frequency sqrt(k j / (H g)) (with the tuned k it is
sqrt(j/R)).
"""

import math
from collections import namedtuple

import numpy as np

from .constants import is_mistuned
from .units import format_period

PAD_FACTOR = 8  # zero padding of the FFT: at least this many times the record length
PEAK_MIN_REL = 0.1  # peaks weaker than this fraction of the strongest are not reported
MAX_PEAKS = 3  # per component
VISIBLE_FRACTION = 0.005  # two lines "differ visibly" if this far apart in axis width
SAME_LINE_REL = 1e-3  # lines closer than this (relative) are drawn as one
DISPLAY_LO = 0.8  # the spectrum axis starts at this fraction of 1/T (lines need f >= 1/T)
# A tilt component whose largest |value| is below this is rounding noise (an ideal run stays
# near 1e-11 rad over 24 h; the smallest modelled effect, exact pendulums, is 6e-6 rad): its
# spectrum is drawn but no peaks are reported.
ROUNDING_FLOOR_RAD = 1e-10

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


Candidates = namedtuple("Candidates", "schuler along across foucault earth loop")


def theoretical_lines(consts, v_mean, lat_mean_deg):
    """All candidate lines (before band and visibility checks): Candidates of Line or None."""
    R, U, j, g = consts.R, consts.U, consts.j, consts.g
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
    loop = (Line("loop", "mis-tuned loop √(k·j/(H·g))",
                 math.sqrt(consts.k * j / (consts.H * g)) / (2 * math.pi))
            if is_mistuned(consts) else None)
    return Candidates(schuler, along, across, foucault, earth, loop)


def _axis_pos(f, band):
    lo, hi = band
    return (math.log10(f) - math.log10(lo)) / (math.log10(hi) - math.log10(lo))


def differ_visibly(f1, f2, band):
    """Whether two frequencies are at least VISIBLE_FRACTION of the (log) axis width apart."""
    return abs(_axis_pos(f1, band) - _axis_pos(f2, band)) >= VISIBLE_FRACTION


def select_lines(candidates, band):
    """The lines to mark inside band, plus notes about the ones left out."""
    schuler, along, across, foucault, earth, loop = candidates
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
    chosen += [ln for ln in (loop, foucault, earth) if ln is not None]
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


def analyse_spectrum(cols, consts):
    """The spectrum of alpha and beta, their peaks, the lines and notes: a dict for the plot and
    summary.md. floor: {component: max |value|} for components at the rounding floor."""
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
    series = {"alpha": alpha, "beta": beta}
    # Components at the rounding floor: their spectrum is drawn, their "peaks" are noise.
    floor = {k: float(np.max(np.abs(x))) for k, x in series.items()
             if amps[k] is not None and np.max(np.abs(x)) < ROUNDING_FLOOR_RAD}
    peaks = {k: (find_peaks(f, a, f_min=f_lo, f_max=nyq) if a is not None and k not in floor
                 else []) for k, a in amps.items()}
    strongest = max((p for ps in peaks.values() for p in ps[:1]), key=lambda p: p.freq_hz, default=None)
    f_hi = 4.0 * cands.schuler.freq_hz
    if cands.loop is not None:
        f_hi = max(f_hi, 1.5 * cands.loop.freq_hz)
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
        "f": f, "amp": amps, "peaks": peaks, "floor": floor, "band": band, "lines": lines,
        "notes": notes,
        "dt": dt, "T": T, "v_mean": v_mean, "lat_mean": lat_mean, "consts": consts,
        "nfft": 2 * (len(f) - 1),
    }


