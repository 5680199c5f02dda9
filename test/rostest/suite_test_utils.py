"""Shared helpers of the suite's rostests."""
import filecmp
import os
import shutil
import socket
import subprocess
import tempfile
import time

import rospkg
import yaml

PKG = "free_azimuth_ins"


def package_path(*parts):
    return os.path.join(rospkg.RosPack().get_path(PKG), *parts)


def library_binary(name):
    """A program of the package in the devel space (next to the nodes)."""
    from catkin.find_in_workspaces import find_in_workspaces
    found = find_in_workspaces(["libexec"], project=PKG, path=name, first_match_only=True)
    if not found:
        raise RuntimeError("cannot find %s in the workspaces" % name)
    return found[0]


def run_library(scenario):
    """Runs the scenario through the library's batch loop; returns its output dir."""
    out = tempfile.mkdtemp(prefix="fai_library_")
    subprocess.run([library_binary("simulate_library"), scenario, "--output", out, "--quiet"],
                   check=True, stdout=subprocess.DEVNULL)
    return out


def wait_for_file(path, timeout, newer_than=0.0):
    """True once `path` exists, written after `newer_than` (a stale file does not count)."""
    end = time.time() + timeout
    while time.time() < end:
        if os.path.exists(path) and os.path.getmtime(path) >= newer_than:
            time.sleep(0.2)  # let the writer finish
            return True
        time.sleep(0.1)
    return False


def read_summary(path):
    out = {}
    with open(path) as f:
        for line in f:
            if ":" in line and not line.startswith("#"):
                k, v = line.split(":", 1)
                out[k.strip()] = v.strip().strip('"')
    return out


def same_file(a, b):
    return filecmp.cmp(a, b, shallow=False)


def fresh_dir(path):
    shutil.rmtree(path, ignore_errors=True)
    os.makedirs(path)
    return path


def scenario_steps(path):
    """(last step N, output stride in steps, loop step h) of a scenario file."""
    with open(path) as f:
        s = yaml.safe_load(f)
    rate = float(s.get("loop_rate", 100.0))
    last = int(round(float(s["duration"]) * rate))
    stride = max(1, int(round(float(s.get("output_interval", 1.0)) * rate)))
    return last, stride, 1.0 / rate


def free_port():
    """A TCP port free now, for a master of one's own (roslaunch -p)."""
    s = socket.socket()
    s.bind(("127.0.0.1", 0))
    port = s.getsockname()[1]
    s.close()
    return port


def fields(m):
    """A message's content as plain values, without header.seq (which the recorder zeroes):
    equal tuples mean equal messages, bit for bit."""
    out = []
    for name in m.__slots__:
        v = getattr(m, name)
        if name == "header":
            out.append((v.stamp.secs, v.stamp.nsecs, v.frame_id))
        elif hasattr(v, "__slots__"):
            out.append(fields(v))
        elif isinstance(v, (list, tuple)):
            out.append(tuple(v))
        else:
            out.append(v)
    return tuple(out)


def start_master(port, env, timeout=30.0):
    """A ROS master of one's own on `port` (rosmaster --core), once it accepts connections."""
    master = subprocess.Popen(["rosmaster", "--core", "-p", str(port)], env=env,
                              stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
    end = time.time() + timeout
    while True:
        try:
            socket.create_connection(("localhost", port), timeout=1).close()
            return master
        except OSError:
            if time.time() > end or master.poll() is not None:
                master.terminate()
                raise RuntimeError("no ROS master came up on port %d" % port)
            time.sleep(0.1)
