#!/usr/bin/env python3
"""Writes the track-file fixtures of test/test_track_file.cpp (python3 stdlib only, deterministic).

  harbour_track.csv        a harbour departure logged at 1 Hz for 30 min with GPS-like noise
  harbour_track_truth.csv  the same track without noise, at the same times (the test's reference)
  bad_duplicate.csv        one duplicated time with a different position
  bad_jump.csv             one sample 5 km off the track
  gap_track.txt            whitespace-separated, no header, with a 60 s gap

The committed files are exactly what this script writes; the test regenerates them into a
temporary directory and compares the bytes. Usage: make_track_fixture.py [--out DIR]
"""

import argparse
import math
import os
import random

SEED = 20240501
R = 6371000.0  # m, the sphere S of EarthModel
T0 = 1714557600  # s, 2024-05-01 10:00:00 UTC: absolute (Unix) times, as loggers write them
DURATION = 1800  # s
DT = 0.125  # s, integration step: a power of 2, so the profiles' corners fall on steps exactly
NOISE = 2.0  # m, standard deviation of the East and North position noise, white
LAT0, LON0, HEADING0 = 59.9050, 10.7300, 160.0  # deg


def speed(t):
    """At rest for 60 s, then a raised-cosine run-up to 8 m/s over 120 s (peak 0.1 m/s^2)."""
    if t <= 60.0:
        return 0.0
    if t >= 180.0:
        return 8.0
    return 4.0 * (1.0 - math.cos(math.pi * (t - 60.0) / 120.0))


# Turns (start s, heading change deg, rate deg/s): the rate ramps up and down over 10 s, as a
# ship's rudder would, so the path's acceleration is continuous.
TURNS = [(300.0, 70.0, 1.0), (800.0, -110.0, 0.8), (1400.0, 45.0, 0.5)]
RAMP = 10.0


def turn_rate(t):
    """Heading rate, deg/s: a trapezoid per turn with area = the heading change."""
    for start, change, rate in TURNS:
        r = math.copysign(rate, change)
        plateau = abs(change) / rate - RAMP
        u = t - start
        if 0.0 <= u < RAMP:
            return r * u / RAMP
        if RAMP <= u < RAMP + plateau:
            return r
        if RAMP + plateau <= u < 2.0 * RAMP + plateau:
            return r * (2.0 * RAMP + plateau - u) / RAMP
    return 0.0


def rates(t, y):
    """d/dt of (lat rad, lon rad, heading deg) on the sphere S."""
    lat, _, h = y
    v, hr = speed(t), math.radians(h)
    return (v * math.cos(hr) / R, v * math.sin(hr) / (R * math.cos(lat)), turn_rate(t))


def truth():
    """The noiseless track at 1 s: (t, lat deg, lon deg, heading deg), by RK4 at DT."""
    y = (math.radians(LAT0), math.radians(LON0), HEADING0)
    out = []
    per_second = int(round(1.0 / DT))
    for k in range(DURATION * per_second + 1):
        t = k * DT
        if k % per_second == 0:
            out.append((t, math.degrees(y[0]), math.degrees(y[1]), y[2]))
        k1 = rates(t, y)
        k2 = rates(t + DT / 2, [a + DT / 2 * b for a, b in zip(y, k1)])
        k3 = rates(t + DT / 2, [a + DT / 2 * b for a, b in zip(y, k2)])
        k4 = rates(t + DT, [a + DT * b for a, b in zip(y, k3)])
        y = tuple(a + DT / 6 * (b + 2 * c + 2 * d + e) for a, b, c, d, e in zip(y, k1, k2, k3, k4))
    return out


def write(path, lines):
    with open(path, "w", newline="\n") as f:
        f.write("".join(line + "\n" for line in lines))


def harbour(out_dir):
    rng = random.Random(SEED)
    track = truth()
    head = (f"# make_track_fixture.py (seed {SEED}): harbour departure from {LAT0} N {LON0} E, "
            f"at rest 60 s, run-up to 8 m/s, turns {TURNS} (start s, deg, deg/s)")
    noisy = [head + f", 1 Hz, {NOISE} m white East/North noise, height 14 m +- 3 m",
             "time,lat,lon,height,heading"]
    exact = [head + ", without noise (the reference for the noisy harbour_track.csv)",
             "time,lat,lon,heading"]
    for t, lat, lon, h in track:
        e, n = rng.gauss(0.0, NOISE), rng.gauss(0.0, NOISE)
        height = 14.0 + rng.gauss(0.0, 3.0)
        heading = (h + rng.gauss(0.0, 0.3)) % 360.0
        lat_n = lat + math.degrees(n / R)
        lon_n = lon + math.degrees(e / (R * math.cos(math.radians(lat))))
        noisy.append(f"{T0 + t:.1f},{lat_n:.8f},{lon_n:.8f},{height:.2f},{heading:.2f}")
        exact.append(f"{T0 + t:.1f},{lat:.10f},{lon:.10f},{h % 360.0:.4f}")
    write(os.path.join(out_dir, "harbour_track.csv"), noisy)
    write(os.path.join(out_dir, "harbour_track_truth.csv"), exact)


def straight(n, t0=0.0, lat0=43.0, lon0=5.0, v=5.0):
    """n samples at 1 Hz due North at v m/s: (t, lat deg, lon deg)."""
    return [(t0 + i, lat0 + math.degrees(v * i / R), lon0) for i in range(n)]


def bad_fixtures(out_dir):
    # Line numbers below are those of the files as written (two comment lines, then the header).
    east = math.degrees(25.0 / (R * math.cos(math.radians(43.0))))
    rows = straight(20)
    rows.insert(11, (rows[10][0], rows[10][1], rows[10][2] + east))
    write(os.path.join(out_dir, "bad_duplicate.csv"),
          ["# make_track_fixture.py: 1 Hz due North at 5 m/s",
           "# line 15 repeats the time of line 14 (t = 10) at a position 25 m East of it",
           "time,lat,lon"] + [f"{t:.1f},{la:.8f},{lo:.8f}" for t, la, lo in rows])

    rows = straight(20)
    t, la, lo = rows[12]
    rows[12] = (t, la + math.degrees(5000.0 / R), lo)
    write(os.path.join(out_dir, "bad_jump.csv"),
          ["# make_track_fixture.py: 1 Hz due North at 5 m/s",
           "# line 16 (t = 12) is 5 km North of the track: a jump from line 15",
           "time,lat,lon"] + [f"{t:.1f},{la:.8f},{lo:.8f}" for t, la, lo in rows])

    rows = straight(30, t0=1000.0) + straight(30, t0=1089.0, lat0=43.0 + math.degrees(5.0 * 89 / R))
    write(os.path.join(out_dir, "gap_track.txt"),
          ["# make_track_fixture.py: time lat lon height, 1 Hz due North at 5 m/s",
           "# a 60 s gap from line 32 (t = 1029) to line 33 (t = 1089)"] +
          [f"{t:7.1f}  {la:12.8f}\t{lo:11.8f}  {10.0 + 0.1 * i:5.2f}"
           for i, (t, la, lo) in enumerate(rows)])


def main():
    here = os.path.dirname(os.path.abspath(__file__))
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--out", default=os.path.join(here, "..", "test", "fixtures"),
                    help="directory to write into (default: test/fixtures)")
    out_dir = ap.parse_args().out
    os.makedirs(out_dir, exist_ok=True)
    harbour(out_dir)
    bad_fixtures(out_dir)


if __name__ == "__main__":
    main()
