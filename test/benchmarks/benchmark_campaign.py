#!/usr/bin/python3
"""Campaign throughput: runs per minute of the 24 h ship with turns at 10 Hz
(config/campaigns/ship_24h_gyro_budget.yaml) with one worker and with one per core, and the
parallel efficiency (speed-up / workers). Prints figures; not part of the test run.

    /usr/bin/python3 test/benchmarks/benchmark_campaign.py [--runs N] [--jobs J]

N runs (default 4) are made twice, into temporary directories, with 1 and with J workers
(default: the core count). On a loaded machine the figures are lower bounds.
"""
import argparse
import os
import shutil
import subprocess
import sys
import tempfile
import time

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.dirname(os.path.dirname(HERE))


def campaign(runs, jobs, out):
    t0 = time.monotonic()
    p = subprocess.run([sys.executable, os.path.join(ROOT, "scripts", "campaign"),
                        os.path.join(ROOT, "config", "campaigns", "ship_24h_gyro_budget.yaml"),
                        "--output", out, "--runs", str(runs), "--jobs", str(jobs)],
                       stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
    if p.returncode != 0:
        sys.exit("benchmark_campaign: campaign failed: " + p.stderr.strip())
    return time.monotonic() - t0


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--runs", type=int, default=4)
    ap.add_argument("--jobs", type=int, default=os.cpu_count() or 1)
    a = ap.parse_args()
    tmp = tempfile.mkdtemp(prefix="benchmark_campaign.")
    try:
        t1 = campaign(a.runs, 1, os.path.join(tmp, "j1"))
        tj = campaign(a.runs, a.jobs, os.path.join(tmp, "jn"))
        same = all(open(os.path.join(tmp, "j1", f), "rb").read() ==
                   open(os.path.join(tmp, "jn", f), "rb").read() for f in ("stats.csv",
                                                                           "runs.csv"))
    finally:
        shutil.rmtree(tmp, ignore_errors=True)
    print("24 h ship with turns, 10 Hz (864001 steps per run), %d runs" % a.runs)
    print("  1 worker : %.1f s, %.2f runs/min" % (t1, 60.0 * a.runs / t1))
    print("  %d workers: %.1f s, %.2f runs/min" % (a.jobs, tj, 60.0 * a.runs / tj))
    print("  parallel efficiency %.0f %% (speed-up %.2f on %d workers)"
          % (100.0 * t1 / tj / a.jobs, t1 / tj, a.jobs))
    print("  statistics identical for 1 and %d workers: %s" % (a.jobs, same))


if __name__ == "__main__":
    main()
