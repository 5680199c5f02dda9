"""Plots and a markdown summary for one free_azimuth_ins run (the code of scripts/report.py).

    report.py <results.csv | run_dir | run.bag> --output <dir> [--scenario-yaml <file>]
              [--title ...]

Reads results.csv (and summary.yaml beside it, when present) as written by
`simulate ... --output <run_dir>`, or the run's bag (`--record`), and writes into <dir>:

    position_error.png  position error vs time; m (log scale when it spans decades), or km on
                        a linear axis above 10 km
    tilt.png            platform tilt alpha, beta and total tilt (rad) vs time
    azimuth.png         azimuth error, computed minus true, wrapped to +-180 deg
    tilt_spectrum.png   Hann-windowed, zero-padded amplitude spectrum of alpha and beta with
                        the theoretical lines (Schuler, chapter 3 modes, Foucault, Earth rate,
                        a mis-tuned loop's own frequency)
    track.png           true and computed track (lon/lat, or azimuthal about the pole)
    summary.md          the numbers, the dominant spectral peaks vs the marked lines, the plots

Time axes are in minutes for runs under 2 h, in hours otherwise. Samples where the navigation
reports itself invalid (results.csv's nav_valid = 0: the seed's form inside its polar cap) are
marked on the navigation plots and left out of the position and azimuth error figures; the
tilt (the platform's own, not the computer's) keeps every sample. A tilt component that stays
below ROUNDING_FLOOR_RAD (an ideal run) is reported as rounding noise, without peaks.

The spectrum's lines use the constants the run used: summary.yaml's earth and scheme sections
(written by the simulator since it records them), else --scenario-yaml, else a bag's copy of
its scenario (<bag>.scenario.yaml); without any of them the simulator's defaults, with a
warning. --scenario-yaml, when given, wins.

Modules: inputs (results.csv, bags, summary.yaml), constants (the Earth and scheme constants),
validity (navigation validity and the error figures), spectrum, plots, summary (summary.md),
units (axis units and number formats), cli (make_report, main).

User errors (missing file, missing columns, too few rows, NaN, time not increasing, bad YAML
values) print one line naming the file and the problem and exit with status 1. PNGs carry no
timestamp or version metadata, so equal inputs give byte-identical files. Needs numpy,
matplotlib (Agg) and, for YAML files, python3-yaml; rosbag only for bags.
"""
