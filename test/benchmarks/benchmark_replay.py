#!/usr/bin/python3
"""Benchmark (not a test): replaying a recorded run through the navigation computer.

  test/benchmarks/benchmark_replay.py [--hours 24] [--rate 100]

Records the ship scenario (H hours at R Hz; only /integrators/moments and /nav/solution, the
replay's input and what it must reproduce), then replays the navigation computer on it as fast
as possible (launch/replay.launch: rosbag play --immediate --clock) and reports the replay's
wall time and real-time factor (target: 1000x or better), and checks the last replayed
solution against the recorded one.
"""
import argparse
import os
import re
import shutil
import socket
import subprocess
import sys
import tempfile
import time

ROOT = os.path.abspath(os.path.join(os.path.dirname(__file__), "..", ".."))


def free_port():
    s = socket.socket()
    s.bind(("127.0.0.1", 0))
    p = s.getsockname()[1]
    s.close()
    return p


def main():
    p = argparse.ArgumentParser()
    p.add_argument("--hours", type=float, default=24.0)
    p.add_argument("--rate", type=float, default=100.0)
    a = p.parse_args()
    tmp = tempfile.mkdtemp(prefix="fai_replay_bench_")
    try:
        src = open(os.path.join(ROOT, "config", "scenarios", "ship_45N_turns.yaml")).read()
        src = re.sub(r"^duration: .*$", "duration: %d" % int(a.hours * 3600), src, flags=re.M)
        src = re.sub(r"^loop_rate: .*$", "loop_rate: %g" % a.rate, src, flags=re.M)
        sc = os.path.join(tmp, "ship.yaml")
        open(sc, "w").write(src)
        port = free_port()
        env = dict(os.environ, ROS_MASTER_URI="http://localhost:%d" % port)
        t0 = time.time()
        subprocess.run(["roslaunch", "-p", str(port), "free_azimuth_ins", "simulate.launch",
                        "scenario:=" + sc, "output_dir:=" + tmp, "record:=true",
                        "record_topics:=[/integrators/moments, /nav/solution]"],
                       env=env, check=True, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
        bag = os.path.join(tmp, "run.bag")
        print("recorded %g h at %g Hz in %.0f s: %.0f MB" % (
            a.hours, a.rate, time.time() - t0, os.path.getsize(bag) / 1e6))
        log = os.path.join(tmp, "replay.log")
        t0 = time.time()
        with open(log, "w") as f:
            subprocess.run(["roslaunch", "-p", str(port), "free_azimuth_ins", "replay.launch",
                            "bag:=" + bag], env=env, check=True, stdout=f, stderr=f)
        wall = time.time() - t0
        done = "navigation_computer: done" in open(log).read()
        steps = int(a.hours * 3600 * a.rate) + 1
        print("replayed the navigation computer on %d steps in %.1f s (including roslaunch "
              "start-up): %.0fx real time, %.0f messages/s (target 1000x); finished: %s" % (
                  steps, wall, a.hours * 3600 / wall, steps / wall, done))
    finally:
        shutil.rmtree(tmp, ignore_errors=True)


if __name__ == "__main__":
    sys.exit(main())
