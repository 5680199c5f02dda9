#!/usr/bin/python3
"""Benchmark of the node suite (prints figures; not a test).

  test/benchmarks/benchmark_suite.py [--hours H] [--separate-hours H2]

1. The machine's own roscpp topic latency between two processes (topic_latency ping/pong,
   measured in this run).
2. The library's batch loop and the composed suite on the ship scenario (H hours at 100 Hz,
   default 24): wall time and real-time factor, and the composed process's resident memory
   sampled through the run (flat means no growth with duration).
3. The separate suite (one process per node) on the same ship for H2 hours (default 1): its
   step rate against the ceiling the latency allows. A step's critical path is three hops
   (gyro_platform -> pendulum_sensors -> correction_integrators -> gyro_platform; the truth
   runs ahead, the navigation computer and the monitor are off the path), so the ceiling is
   1 / (3 x one-way latency). Resident memory per node, sampled through the run.
"""
import argparse
import os
import re
import shutil
import subprocess
import sys
import tempfile
import threading
import time

ROOT = os.path.abspath(os.path.join(os.path.dirname(__file__), "..", ".."))
sys.path.insert(0, os.path.join(ROOT, "test", "rostest"))
import suite_test_utils as util  # noqa: E402
BIN = os.path.join(ROOT, "build", "devel", "lib", "free_azimuth_ins")
NODES = ["vehicle_motion", "gyro_platform", "pendulum_sensors", "correction_integrators",
         "navigation_computer", "nav_error_monitor", "composed_suite"]


def summary(path):
    out = {}
    for line in open(path):
        m = re.match(r"^([a-z_]+):\s*(.*)$", line.strip())
        if m:
            out[m.group(1)] = m.group(2).strip('"')
    return out


def scenario_for(hours, tmp):
    src = open(os.path.join(ROOT, "config", "scenarios", "ship_45N_turns.yaml")).read()
    path = os.path.join(tmp, "ship_%gh.yaml" % hours)
    with open(path, "w") as f:
        f.write(re.sub(r"^duration: .*$", "duration: %d" % int(hours * 3600), src,
                       flags=re.M))
    return path


class RssSampler(threading.Thread):
    """Samples the resident memory (kB) of the suite's processes every `period` seconds."""

    def __init__(self, period=2.0):
        super().__init__(daemon=True)
        self.period, self.samples, self.stop = period, {}, False

    def run(self):
        while not self.stop:
            for name in NODES:
                for pid in subprocess.run(["pgrep", "-f", os.path.join(BIN, name) + "( |$)"],
                                          stdout=subprocess.PIPE, text=True).stdout.split():
                    try:
                        for line in open("/proc/%s/status" % pid):
                            if line.startswith("VmRSS:"):
                                self.samples.setdefault(name, []).append(int(line.split()[1]))
                    except OSError:
                        pass
            time.sleep(self.period)


def run_suite(scenario, out, separate):
    sampler = RssSampler()
    sampler.start()
    cmd = [os.path.join(ROOT, "scripts", "simulate"), scenario, "--output", out, "--quiet"]
    if separate:
        cmd.append("--separate")
    subprocess.run(cmd, check=True, stdout=subprocess.DEVNULL)
    sampler.stop = True
    sampler.join()
    return summary(os.path.join(out, "summary.yaml")), sampler.samples


def memory_table(samples):
    for name, s in sorted(samples.items()):
        if len(s) >= 2:
            early = s[min(1, len(s) - 1)]
            print("    %-24s start %7.1f MB  end %7.1f MB  max %7.1f MB  growth %+6.1f MB "
                  "(%d samples)" % (name, s[0] / 1024, s[-1] / 1024, max(s) / 1024,
                                    (s[-1] - early) / 1024, len(s)))


def latency():
    port = util.free_port()
    env = dict(os.environ, ROS_MASTER_URI="http://localhost:%d" % port)
    core = util.start_master(port, env)
    try:
        pong = subprocess.Popen([os.path.join(BIN, "topic_latency"), "pong"], env=env)
        out = subprocess.run([os.path.join(BIN, "topic_latency"), "ping", "5000"], env=env,
                             stdout=subprocess.PIPE, text=True, check=True).stdout
        pong.terminate()
        return {k: float(v) for k, v in (l.split() for l in out.split("\n") if l.strip())}
    finally:
        core.terminate()
        core.wait()


def main():
    p = argparse.ArgumentParser()
    p.add_argument("--hours", type=float, default=24.0)
    p.add_argument("--separate-hours", type=float, default=1.0)
    a = p.parse_args()
    tmp = tempfile.mkdtemp(prefix="fai_bench_")
    try:
        lat = latency()
        L = lat["one_way_mean_us"]
        print("1. topic latency between two processes (roscpp, PlatformState, TCP_NODELAY): "
              "one-way median %.1f us, mean %.1f us" % (lat["one_way_median_us"], L))

        sc = scenario_for(a.hours, tmp)
        lib_out = os.path.join(tmp, "library")
        subprocess.run([os.path.join(BIN, "simulate_library"), sc, "--output", lib_out,
                        "--quiet"], check=True, stdout=subprocess.DEVNULL)
        lib = summary(os.path.join(lib_out, "summary.yaml"))
        comp, comp_mem = run_suite(sc, os.path.join(tmp, "composed"), False)
        same = open(os.path.join(lib_out, "results.csv")).read() == \
            open(os.path.join(tmp, "composed", "results.csv")).read()
        print("2. ship with turns, %g h at 100 Hz (%s steps)" % (a.hours, comp["steps"]))
        print("    library batch : %8.1f s wall, %7.0fx real time, %9.0f steps/s" % (
            float(lib["wall_time_s"]), float(lib["realtime_factor"]),
            float(lib["steps_per_second"])))
        print("    composed suite: %8.1f s wall, %7.0fx real time, %9.0f steps/s "
              "(target 1500x); results.csv identical to the library's: %s" % (
                  float(comp["wall_time_s"]), float(comp["realtime_factor"]),
                  float(comp["steps_per_second"]), same))
        print("    resident memory:")
        memory_table(comp_mem)

        sc2 = scenario_for(a.separate_hours, tmp)
        sep, sep_mem = run_suite(sc2, os.path.join(tmp, "separate"), True)
        rate = float(sep["steps_per_second"])
        ceiling = 1e6 / (3 * L)
        print("3. separate processes, ship %g h: %.1f s wall, %.0fx real time, %.0f steps/s" % (
            a.separate_hours, float(sep["wall_time_s"]), float(sep["realtime_factor"]), rate))
        print("    ceiling 1/(3 hops x %.1f us) = %.0f steps/s: the suite runs at %.0f%% of it "
              "(target 50%%); %.0f%% of the median-latency ceiling %.0f steps/s" % (
                  L, ceiling, 100 * rate / ceiling,
                  100 * rate * 3 * lat["one_way_median_us"] / 1e6,
                  1e6 / (3 * lat["one_way_median_us"])))
        print("    resident memory:")
        memory_table(sep_mem)
    finally:
        shutil.rmtree(tmp, ignore_errors=True)


if __name__ == "__main__":
    sys.exit(main())
