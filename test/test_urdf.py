#!/usr/bin/env python3
"""Checks of the platform's robot description (urdf/free_azimuth_platform.urdf).

Run from anywhere, with no roscore and no build:
    python3 test/test_urdf.py [-v] [--junit-xml RESULT.xml]
    python3 -m unittest discover -s test -p test_urdf.py      (from the package root)

1. scripts/make_urdf.py regenerates the committed URDF byte for byte (and deterministically,
   and with a --prefix that prefixes every link and joint name);
2. check_urdf (Debian's liburdfdom-tools; override with $CHECK_URDF) accepts it;
3. the XML has the links and joints of Fig. 3 with the right types, axes, parents, children,
   limits and mimics; every link has visual geometry and a material; the gimbal chain gives
   C_platform_to_body = Rx(q1) Ry(q2) Rz(q3) about a common centre; the rotor cylinders lie
   along the spin axes H1..H6 of (2.7), (2.12), (2.17) for zero and non-zero deviations; the
   pendulums hang along -z and swing the right way; correctors 11 and 12 sit on the precession
   axes of housings 1 and 3; each group of bodies has its own colour family;
4. config/platform_joints.yaml lists the URDF's independent joints and mimics.

Every check is a function that raises AssertionError; TestChecksCanFail feeds each of them a
deliberately broken description and requires it to fail.

Standard library only, plus PyYAML (python3-yaml) for the YAML file.
"""

import copy
import math
import os
import shutil
import subprocess
import sys
import tempfile
import time
import unittest
import xml.etree.ElementTree as ET

HERE = os.path.dirname(os.path.abspath(__file__))
PKG = os.path.dirname(HERE)
SCRIPT = os.path.join(PKG, "scripts", "make_urdf.py")
URDF = os.path.join(PKG, "urdf", "free_azimuth_platform.urdf")
JOINTS_YAML = os.path.join(PKG, "config", "platform_joints.yaml")
CHECK_URDF = os.environ.get("CHECK_URDF") or shutil.which("check_urdf") or "/usr/bin/check_urdf"

TOL = 1e-6
HALF_PI = 0.5 * math.pi

# ------------------------------------------------------------------------------------------
# What Fig. 3 and the design brief require (written independently of make_urdf.py).

X, Y, Z = (1.0, 0.0, 0.0), (0.0, 1.0, 0.0), (0.0, 0.0, 1.0)

# name: (type, parent, child, axis in the parent link's frame)
EXPECTED_JOINTS = {
    "outer_gimbal_joint": ("continuous", "base_link", "outer_gimbal", X),
    "middle_gimbal_joint": ("revolute", "outer_gimbal", "middle_gimbal", Y),
    "inner_gimbal_joint": ("continuous", "middle_gimbal", "platform", Z),
    "housing_1_joint": ("revolute", "platform", "housing_1", Z),
    "housing_2_joint": ("revolute", "platform", "housing_2", Z),
    "housing_3_joint": ("revolute", "platform", "housing_3", Z),
    "housing_4_joint": ("revolute", "platform", "housing_4", Z),
    "housing_5_joint": ("revolute", "platform", "housing_5", X),
    "housing_6_joint": ("revolute", "platform", "housing_6", X),
    "pendulum_7_joint": ("revolute", "platform", "pendulum_7", X),
    "pendulum_8_joint": ("revolute", "platform", "pendulum_8", Y),
}
# (lower, upper) for revolute joints
EXPECTED_LIMITS = {
    "middle_gimbal_joint": (-HALF_PI, HALF_PI),
    "housing_1_joint": (-0.5, 0.5), "housing_2_joint": (-0.5, 0.5),
    "housing_3_joint": (-0.5, 0.5), "housing_4_joint": (-0.5, 0.5),
    "housing_5_joint": (-0.5, 0.5), "housing_6_joint": (-0.5, 0.5),
    "pendulum_7_joint": (-0.5, 0.5), "pendulum_8_joint": (-0.5, 0.5),
}
EXPECTED_MIMIC = {  # joint: (master, multiplier, offset)
    "housing_2_joint": ("housing_1_joint", -1.0, 0.0),
    "housing_4_joint": ("housing_3_joint", -1.0, 0.0),
    "housing_6_joint": ("housing_5_joint", -1.0, 0.0),
}
INDEPENDENT_JOINTS = [
    "outer_gimbal_joint", "middle_gimbal_joint", "inner_gimbal_joint",
    "housing_1_joint", "housing_3_joint", "housing_5_joint",
    "pendulum_7_joint", "pendulum_8_joint",
]
FIXED_ON_PLATFORM = ["integrator_9", "integrator_10", "corrector_11", "corrector_12",
                     "constant_moment_13", "constant_moment_14"]
ROTOR_PARENT = {"rotor_%d" % n: "housing_%d" % n for n in range(1, 7)}
EXPECTED_LINKS = (
    {"base_link", "outer_gimbal", "middle_gimbal", "platform", "pendulum_7", "pendulum_8"}
    | {"housing_%d" % n for n in range(1, 7)} | set(ROTOR_PARENT) | set(FIXED_ON_PLATFORM))


def spin_axis(n, e):
    """Unit spin axis of gyro n in platform axes at deviation e of housing n's master
    (precession angle pi/2 + e), from the seed's (2.7), (2.12), (2.17)."""
    a = HALF_PI + e  # delta, gamma or epsilon
    return {
        1: (math.cos(a), math.sin(a), 0.0),
        2: (math.cos(a), -math.sin(a), 0.0),
        3: (math.sin(a), -math.cos(a), 0.0),
        4: (-math.sin(a), -math.cos(a), 0.0),
        5: (0.0, math.sin(a), -math.cos(a)),
        6: (0.0, -math.sin(a), -math.cos(a)),
    }[n]


MASTER_OF_HOUSING = {1: 1, 2: 1, 3: 3, 4: 3, 5: 5, 6: 5}

# Colour groups: links, and a predicate that every rgba of the group must satisfy.
def _grey(c):
    return max(c[:3]) - min(c[:3]) < 0.06


def _blue(c):
    return c[2] > c[0] + 0.3 and c[2] > c[1] + 0.2


def _red(c):
    return c[0] > c[1] + 0.3 and c[0] > c[2] + 0.3


def _green(c):
    return c[1] > c[0] + 0.3 and c[1] > c[2] + 0.3


def _gold(c):
    return c[0] > 0.7 and c[1] > 0.55 and c[2] < 0.5 * c[1]


def _magenta(c):
    return c[0] > 0.5 and c[2] > 0.4 and c[1] < 0.3 and abs(c[0] - c[2]) < 0.3


def _any(c):
    return True


COLOUR_GROUPS = {
    "mount": (["base_link"], _any),
    "gimbals": (["outer_gimbal", "middle_gimbal"], _grey),
    "platform": (["platform"], _blue),
    "gyros_12": (["housing_1", "housing_2", "rotor_1", "rotor_2"], _red),
    "gyros_34": (["housing_3", "housing_4", "rotor_3", "rotor_4"], _green),
    "gyros_56": (["housing_5", "housing_6", "rotor_5", "rotor_6"], _gold),
    "pendulums": (["pendulum_7", "pendulum_8"], _magenta),
    "integrators": (["integrator_9", "integrator_10"], _any),
    "correctors": (["corrector_11", "corrector_12"], _any),
    "constant_moment": (["constant_moment_13", "constant_moment_14"], _any),
}
MIN_GROUP_COLOUR_DISTANCE = 0.2  # RGB distance between any two colours of different groups

# ------------------------------------------------------------------------------------------
# Small linear algebra (no numpy).


def mat_mul(a, b):
    return tuple(tuple(sum(a[i][k] * b[k][j] for k in range(3)) for j in range(3))
                 for i in range(3))


def mat_vec(a, v):
    return tuple(sum(a[i][k] * v[k] for k in range(3)) for i in range(3))


def column(a, j):
    return (a[0][j], a[1][j], a[2][j])


def rot_x(q):
    c, s = math.cos(q), math.sin(q)
    return ((1.0, 0.0, 0.0), (0.0, c, -s), (0.0, s, c))


def rot_y(q):
    c, s = math.cos(q), math.sin(q)
    return ((c, 0.0, s), (0.0, 1.0, 0.0), (-s, 0.0, c))


def rot_z(q):
    c, s = math.cos(q), math.sin(q)
    return ((c, -s, 0.0), (s, c, 0.0), (0.0, 0.0, 1.0))


def rpy_matrix(rpy):
    """URDF convention: fixed axes roll about x, then pitch about y, then yaw about z."""
    return mat_mul(rot_z(rpy[2]), mat_mul(rot_y(rpy[1]), rot_x(rpy[0])))


def axis_angle(axis, q):
    n = math.sqrt(sum(c * c for c in axis))
    x, y, z = (c / n for c in axis)
    c, s, t = math.cos(q), math.sin(q), 1.0 - math.cos(q)
    return ((t * x * x + c, t * x * y - s * z, t * x * z + s * y),
            (t * x * y + s * z, t * y * y + c, t * y * z - s * x),
            (t * x * z - s * y, t * y * z + s * x, t * z * z + c))


IDENTITY = ((1.0, 0.0, 0.0), (0.0, 1.0, 0.0), (0.0, 0.0, 1.0))


def compose(t1, t2):
    r1, p1 = t1
    r2, p2 = t2
    return (mat_mul(r1, r2), tuple(a + b for a, b in zip(mat_vec(r1, p2), p1)))


def dist(a, b):
    return math.sqrt(sum((x - y) ** 2 for x, y in zip(a, b)))


def dot(a, b):
    return sum(x * y for x, y in zip(a, b))


def cross(a, b):
    return (a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0])


def mat_dist(a, b):
    return max(abs(a[i][j] - b[i][j]) for i in range(3) for j in range(3))


def require(cond, msg):
    """Like assert, but not stripped by python -O."""
    if not cond:
        raise AssertionError(msg)


# ------------------------------------------------------------------------------------------
# A parsed URDF.


def _floats(text, n, what):
    vals = [float(v) for v in (text or "").split()]
    require(len(vals) == n, "%s: expected %d numbers, got %r" % (what, n, text))
    return tuple(vals)


def _origin(elem, what):
    o = elem.find("origin")
    if o is None:
        return ((0.0, 0.0, 0.0), (0.0, 0.0, 0.0))
    return (_floats(o.get("xyz", "0 0 0"), 3, what + " origin xyz"),
            _floats(o.get("rpy", "0 0 0"), 3, what + " origin rpy"))


class Joint:
    pass


class Visual:
    pass


class Model:
    """The parts of a URDF the checks need; `prefix` is stripped from link and joint names."""

    def __init__(self, root, prefix=""):
        require(root.tag == "robot", "root element is <%s>, not <robot>" % root.tag)
        self.prefix = prefix

        def strip(name, what):
            require(name is not None, "%s without a name" % what)
            require(name.startswith(prefix), "%s %r lacks the prefix %r" % (what, name, prefix))
            return name[len(prefix):]

        self.materials = {}
        for m in root.findall("material"):
            c = m.find("color")
            if c is not None:
                self.materials[m.get("name")] = _floats(c.get("rgba"), 4, "material rgba")
        self.links = {}
        for l in root.findall("link"):
            name = strip(l.get("name"), "link")
            require(name not in self.links, "duplicate link %s" % name)
            visuals = []
            for v in l.findall("visual"):
                vis = Visual()
                vis.xyz, vis.rpy = _origin(v, "link %s visual" % name)
                g = v.find("geometry")
                vis.geometry = None if g is None or len(g) == 0 else g[0]
                m = v.find("material")
                vis.material = None
                if m is not None:
                    c = m.find("color")
                    if c is not None:
                        vis.material = _floats(c.get("rgba"), 4, "inline rgba")
                    elif m.get("name") in self.materials:
                        vis.material = self.materials[m.get("name")]
                visuals.append(vis)
            self.links[name] = visuals
        self.joints = {}
        self.parent_joint = {}
        for j in root.findall("joint"):
            jt = Joint()
            jt.name = strip(j.get("name"), "joint")
            require(jt.name not in self.joints, "duplicate joint %s" % jt.name)
            jt.type = j.get("type")
            p, c = j.find("parent"), j.find("child")
            require(p is not None and c is not None, "joint %s needs parent and child" % jt.name)
            jt.parent = strip(p.get("link"), "parent link")
            jt.child = strip(c.get("link"), "child link")
            jt.xyz, jt.rpy = _origin(j, "joint " + jt.name)
            a = j.find("axis")
            jt.axis = X if a is None else _floats(a.get("xyz"), 3, "joint %s axis" % jt.name)
            lim = j.find("limit")
            jt.limit = None if lim is None else {k: float(v) for k, v in lim.attrib.items()}
            mm = j.find("mimic")
            jt.mimic = None
            if mm is not None:
                jt.mimic = (strip(mm.get("joint"), "mimic joint"),
                            float(mm.get("multiplier", "1")), float(mm.get("offset", "0")))
            self.joints[jt.name] = jt
            require(jt.child not in self.parent_joint, "link %s has two parents" % jt.child)
            self.parent_joint[jt.child] = jt

    @classmethod
    def from_file(cls, path, prefix=""):
        return cls(ET.parse(path).getroot(), prefix)

    def position(self, name, q):
        if name in q:
            return q[name]
        j = self.joints[name]
        if j.mimic is not None:
            master, mult, off = j.mimic
            return mult * self.position(master, q) + off
        return 0.0

    def joint_transform(self, j, q):
        t = (rpy_matrix(j.rpy), j.xyz)
        if j.type in ("revolute", "continuous"):
            t = compose(t, (axis_angle(j.axis, self.position(j.name, q)), (0.0, 0.0, 0.0)))
        elif j.type == "prismatic":
            d = self.position(j.name, q)
            t = compose(t, (IDENTITY, tuple(d * c for c in j.axis)))
        return t

    def pose(self, link, base, q=None):
        """(R, p) of `link`'s frame in `base`'s frame for joint positions q (default 0)."""
        q = q or {}
        t = (IDENTITY, (0.0, 0.0, 0.0))
        while link != base:
            require(link in self.parent_joint, "%s is not below %s" % (link, base))
            j = self.parent_joint[link]
            t = compose(self.joint_transform(j, q), t)
            link = j.parent
        return t

    def visual_pose(self, link, vis, base, q=None):
        return compose(self.pose(link, base, q), (rpy_matrix(vis.rpy), vis.xyz))


# ------------------------------------------------------------------------------------------
# The checks. Each raises AssertionError with a message on failure.


def check_generated_identical(generated, committed):
    require(generated == committed,
            "make_urdf.py output differs from the committed %s (regenerate it with "
            "scripts/make_urdf.py urdf/free_azimuth_platform.urdf)" % os.path.relpath(URDF, PKG))


def check_urdf_tool(path):
    require(os.path.exists(CHECK_URDF),
            "check_urdf not found (%s): install liburdfdom-tools" % CHECK_URDF)
    r = subprocess.run([CHECK_URDF, path], stdout=subprocess.PIPE, stderr=subprocess.STDOUT,
                       universal_newlines=True)
    require(r.returncode == 0 and "Successfully Parsed XML" in r.stdout,
            "check_urdf failed (rc %d):\n%s" % (r.returncode, r.stdout))
    return r.stdout


def check_links(m):
    require(set(m.links) == EXPECTED_LINKS,
            "links: missing %s, unexpected %s" % (sorted(EXPECTED_LINKS - set(m.links)),
                                                  sorted(set(m.links) - EXPECTED_LINKS)))
    roots = [l for l in m.links if l not in m.parent_joint]
    require(roots == ["base_link"], "the tree's root must be base_link alone, got %s" % roots)


def check_joints(m):
    for name, (jtype, parent, child, axis) in EXPECTED_JOINTS.items():
        require(name in m.joints, "joint %s missing" % name)
        j = m.joints[name]
        require(j.type == jtype, "%s: type %s, expected %s" % (name, j.type, jtype))
        require((j.parent, j.child) == (parent, child),
                "%s: %s -> %s, expected %s -> %s" % (name, j.parent, j.child, parent, child))
        a = mat_vec(rpy_matrix(j.rpy), j.axis)  # axis in the parent link's frame
        require(dist(a, axis) < TOL, "%s: axis %s in %s, expected %s" % (name, a, parent, axis))
        require(j.limit is not None and j.limit.get("effort", 0) > 0
                and j.limit.get("velocity", 0) > 0,
                "%s: needs <limit> with positive effort and velocity" % name)
        if name in EXPECTED_LIMITS:
            lo, hi = EXPECTED_LIMITS[name]
            require(abs(j.limit.get("lower", 0.0) - lo) < TOL
                    and abs(j.limit.get("upper", 0.0) - hi) < TOL,
                    "%s: limits %s, expected [%g, %g]" % (name, j.limit, lo, hi))
    # the fixed bodies: rotors on their housings, instruments on the platform
    for link, parent in list(ROTOR_PARENT.items()) + [(l, "platform") for l in FIXED_ON_PLATFORM]:
        j = m.parent_joint.get(link)
        require(j is not None and j.type == "fixed" and j.parent == parent,
                "%s must hang on %s by a fixed joint" % (link, parent))
    movable = [n for n, j in m.joints.items() if j.type != "fixed"]
    require(set(movable) == set(EXPECTED_JOINTS),
            "movable joints %s, expected %s" % (sorted(movable), sorted(EXPECTED_JOINTS)))


def check_mimic(m):
    for name, j in m.joints.items():
        if name in EXPECTED_MIMIC:
            require(j.mimic is not None, "%s must be a mimic joint" % name)
            master, mult, off = EXPECTED_MIMIC[name]
            require(j.mimic[0] == master, "%s mimics %s, expected %s" % (name, j.mimic[0], master))
            require(abs(j.mimic[1] - mult) < TOL and abs(j.mimic[2] - off) < TOL,
                    "%s: multiplier %g offset %g, expected %g, %g"
                    % (name, j.mimic[1], j.mimic[2], mult, off))
            mj = m.joints.get(master)
            require(mj is not None and mj.mimic is None and mj.axis is not None
                    and dist(mat_vec(rpy_matrix(mj.rpy), mj.axis),
                             mat_vec(rpy_matrix(j.rpy), j.axis)) < TOL,
                    "%s and its master %s must turn about parallel axes" % (name, master))
        else:
            require(j.mimic is None, "%s must not be a mimic joint" % name)


def check_visuals(m):
    for link, visuals in m.links.items():
        require(len(visuals) > 0, "link %s has no <visual>" % link)
        for k, v in enumerate(visuals):
            what = "link %s visual %d" % (link, k)
            g = v.geometry
            require(g is not None and g.tag in ("box", "cylinder", "sphere", "mesh"),
                    "%s has no geometry" % what)
            if g.tag == "box":
                require(all(s > 0 for s in _floats(g.get("size"), 3, what)), "%s: size" % what)
            elif g.tag in ("cylinder", "sphere"):
                require(float(g.get("radius", "0")) > 0, "%s: radius" % what)
                if g.tag == "cylinder":
                    require(float(g.get("length", "0")) > 0, "%s: length" % what)
            require(v.material is not None, "%s has no material with a colour" % what)
            require(all(0.0 <= c <= 1.0 for c in v.material) and v.material[3] > 0.3,
                    "%s: rgba %s out of range or nearly invisible" % (what, v.material))


def check_gimbal_kinematics(m):
    """C_platform_to_body = Rx(q1) Ry(q2) Rz(q3), the axes meeting at one point."""
    samples = [(0.0, 0.0, 0.0), (0.3, -0.7, 1.9), (-2.5, 1.2, -0.4), (1.0, 0.5, 3.0)]
    centre = None
    for q1, q2, q3 in samples:
        q = {"outer_gimbal_joint": q1, "middle_gimbal_joint": q2, "inner_gimbal_joint": q3}
        r, p = m.pose("platform", "base_link", q)
        want = mat_mul(rot_x(q1), mat_mul(rot_y(q2), rot_z(q3)))
        require(mat_dist(r, want) < TOL,
                "platform attitude in base_link at q = %s is not Rx Ry Rz" % ((q1, q2, q3),))
        # the platform origin does not move when the gimbals turn: the axes share one centre
        if centre is None:
            centre = p
        require(dist(p, centre) < TOL,
                "the platform origin moves with the gimbal angles: the axes do not intersect")


def rotor_wheel(m, rotor):
    cyl = [v for v in m.links[rotor] if v.geometry is not None and v.geometry.tag == "cylinder"]
    require(cyl, "%s has no cylinder" % rotor)
    return max(cyl, key=lambda v: float(v.geometry.get("radius")))


def check_spin_axes(m):
    """Rotor frame z and rotor wheel cylinder axis along H_n in platform axes."""
    for e in (0.0, 0.3, -0.45):
        for n in range(1, 7):
            q = {"housing_%d_joint" % MASTER_OF_HOUSING[n]: e}
            want = spin_axis(n, e)
            rotor = "rotor_%d" % n
            r, _ = m.pose(rotor, "platform", q)
            require(dist(column(r, 2), want) < TOL,
                    "rotor %d frame z = %s in platform axes at deviation %g, spin axis H%d = %s"
                    % (n, column(r, 2), e, n, want))
            rv, _ = m.visual_pose(rotor, rotor_wheel(m, rotor), "platform", q)
            require(dist(column(rv, 2), want) < TOL,
                    "rotor %d cylinder axis = %s in platform axes at deviation %g, H%d = %s"
                    % (n, column(rv, 2), e, n, want))
            for v in m.links[rotor]:  # any axle drawn with the rotor is along it too
                if v.geometry is not None and v.geometry.tag == "cylinder":
                    rv, _ = m.visual_pose(rotor, v, "platform", q)
                    require(abs(abs(dot(column(rv, 2), want)) - 1.0) < TOL,
                            "a cylinder of rotor %d is not along its spin axis" % n)
    # at zero deviation: the pairs' spins are antiparallel and the three pairs perpendicular
    h = {n: spin_axis(n, 0.0) for n in range(1, 7)}
    require(dist(h[1], Y) < TOL and dist(h[2], (0, -1, 0)) < TOL and dist(h[3], X) < TOL
            and dist(h[4], (-1, 0, 0)) < TOL and dist(h[5], Y) < TOL
            and dist(h[6], (0, -1, 0)) < TOL, "spin_axis() itself is wrong")
    # the rotors sit in their housings: rotor centre within the housing's extent
    for n in range(1, 7):
        _, pr = m.pose("rotor_%d" % n, "housing_%d" % n)
        require(math.sqrt(dot(pr, pr)) < 0.1, "rotor %d is far from its housing" % n)


def check_pendulums(m):
    for n, joint, swing in ((7, "pendulum_7_joint", lambda a: (0.0, math.sin(a), -math.cos(a))),
                            (8, "pendulum_8_joint", lambda a: (-math.sin(a), 0.0, -math.cos(a)))):
        link = "pendulum_%d" % n
        bobs = [v for v in m.links[link] if v.geometry is not None and v.geometry.tag == "sphere"]
        require(len(bobs) == 1, "pendulum %d needs one sphere (the bob)" % n)
        for a in (0.0, 0.35, -0.4):
            _, pivot = m.pose(link, "platform", {joint: a})
            _, bob = m.visual_pose(link, bobs[0], "platform", {joint: a})
            d = tuple(b - p for b, p in zip(bob, pivot))
            length = math.sqrt(dot(d, d))
            require(length > 0.02, "pendulum %d: bob too close to the pivot" % n)
            u = tuple(c / length for c in d)
            require(dist(u, swing(a)) < TOL,
                    "pendulum %d at %g rad hangs along %s, expected %s" % (n, a, u, swing(a)))


def check_correctors(m):
    for link, housing in (("corrector_11", "housing_1_joint"), ("corrector_12", "housing_3_joint")):
        hj = m.joints[housing]
        a = mat_vec(rpy_matrix(hj.rpy), hj.axis)  # precession axis in platform axes
        points = [m.pose(link, "platform")[1]]
        points += [m.visual_pose(link, v, "platform")[1] for v in m.links[link]]
        for p in points:
            off = tuple(x - y for x, y in zip(p, hj.xyz))
            c = cross(off, a)
            require(math.sqrt(dot(c, c)) < TOL,
                    "%s is not on the precession axis of %s" % (link, housing))


def check_colours(m):
    group_colours = {}
    for g, (links, ok) in COLOUR_GROUPS.items():
        cols = set()
        for l in links:
            for v in m.links[l]:
                require(v.material is not None, "%s: visual without colour" % l)
                require(ok(v.material), "%s: colour %s does not fit group %s" % (l, v.material, g))
                cols.add(tuple(v.material[:3]))
        group_colours[g] = cols
    covered = set(l for links, _ in COLOUR_GROUPS.values() for l in links)
    require(covered == set(m.links), "colour groups miss %s" % sorted(set(m.links) - covered))
    names = sorted(group_colours)
    for i, a in enumerate(names):
        for b in names[i + 1:]:
            for ca in group_colours[a]:
                for cb in group_colours[b]:
                    require(dist(ca, cb) >= MIN_GROUP_COLOUR_DISTANCE,
                            "groups %s and %s share a colour (%s vs %s)" % (a, b, ca, cb))


def check_joint_yaml(data, m):
    require(isinstance(data, dict), "platform_joints.yaml must be a mapping")
    require(data.get("joints") == INDEPENDENT_JOINTS,
            "joints: %s, expected %s" % (data.get("joints"), INDEPENDENT_JOINTS))
    independent = sorted(n for n, j in m.joints.items() if j.type != "fixed" and j.mimic is None)
    require(sorted(data["joints"]) == independent,
            "the YAML joints %s are not the URDF's independent joints %s"
            % (data["joints"], independent))
    mimic = data.get("mimic")
    require(isinstance(mimic, list), "mimic: must be a list")
    got = {}
    for e in mimic:
        require(isinstance(e, dict) and {"joint", "master", "multiplier"} <= set(e),
                "mimic entry %r needs joint, master, multiplier" % (e,))
        got[e["joint"]] = (e["master"], float(e["multiplier"]), float(e.get("offset", 0.0)))
    urdf_mimic = {n: j.mimic for n, j in m.joints.items() if j.mimic is not None}
    require(got == urdf_mimic, "YAML mimic %s differs from the URDF's %s" % (got, urdf_mimic))
    require(got == EXPECTED_MIMIC, "YAML mimic %s, expected %s" % (got, EXPECTED_MIMIC))


def check_all_xml(m):
    check_links(m)
    check_joints(m)
    check_mimic(m)
    check_visuals(m)
    check_gimbal_kinematics(m)
    check_spin_axes(m)
    check_pendulums(m)
    check_correctors(m)
    check_colours(m)


# ------------------------------------------------------------------------------------------


def generate(path, *extra):
    subprocess.run([sys.executable, SCRIPT, path] + list(extra), check=True)
    with open(path, "rb") as f:
        return f.read()


def read_bytes(path):
    with open(path, "rb") as f:
        return f.read()


def load_yaml(path):
    import yaml  # python3-yaml
    with open(path) as f:
        return yaml.safe_load(f)


class TestGeneration(unittest.TestCase):
    def setUp(self):
        self.tmp = tempfile.mkdtemp(prefix="test_urdf_")

    def tearDown(self):
        shutil.rmtree(self.tmp, ignore_errors=True)

    def test_regenerates_committed_file(self):
        out = generate(os.path.join(self.tmp, "platform.urdf"))
        check_generated_identical(out, read_bytes(URDF))

    def test_deterministic(self):
        a = generate(os.path.join(self.tmp, "a.urdf"))
        b = generate(os.path.join(self.tmp, "sub_dir_b.urdf"))
        self.assertEqual(a, b)

    def test_prefix(self):
        path = os.path.join(self.tmp, "prefixed.urdf")
        generate(path, "--prefix", "fai_")
        check_urdf_tool(path)
        m = Model.from_file(path, prefix="fai_")  # every name must carry the prefix
        check_all_xml(m)
        root = ET.parse(path).getroot()
        names = [e.get("name") for e in root.findall("link") + root.findall("joint")]
        names += [e.get("link") for e in root.iter() if e.tag in ("parent", "child")]
        names += [e.get("joint") for e in root.iter("mimic")]
        self.assertTrue(names and all(n.startswith("fai_") for n in names))

    def test_bad_prefix_rejected(self):
        r = subprocess.run([sys.executable, SCRIPT, os.path.join(self.tmp, "x.urdf"),
                            "--prefix", "a b"], stdout=subprocess.PIPE, stderr=subprocess.PIPE)
        self.assertNotEqual(r.returncode, 0)


class TestCommittedUrdf(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        cls.model = Model.from_file(URDF)

    def test_check_urdf(self):
        out = check_urdf_tool(URDF)
        self.assertIn("root Link: base_link", out)

    def test_links(self):
        check_links(self.model)

    def test_joints(self):
        check_joints(self.model)

    def test_mimic(self):
        check_mimic(self.model)

    def test_visuals_and_materials(self):
        check_visuals(self.model)

    def test_gimbal_kinematics(self):
        check_gimbal_kinematics(self.model)

    def test_spin_axes(self):
        check_spin_axes(self.model)

    def test_pendulums(self):
        check_pendulums(self.model)

    def test_correctors_on_precession_axes(self):
        check_correctors(self.model)

    def test_colours(self):
        check_colours(self.model)

    def test_joint_yaml(self):
        check_joint_yaml(load_yaml(JOINTS_YAML), self.model)


def _mutated(fn):
    """A Model of the committed URDF after fn(root) has broken it."""
    root = ET.parse(URDF).getroot()
    fn(root)
    return Model(root)


def _joint(root, name):
    return [j for j in root.findall("joint") if j.get("name") == name][0]


def _link(root, name):
    return [l for l in root.findall("link") if l.get("name") == name][0]


class TestChecksCanFail(unittest.TestCase):
    """Each check must reject a description broken in the way it guards against."""

    def assertFails(self, check, *args):
        with self.assertRaises(AssertionError):
            check(*args)

    def test_identity_check_fails(self):
        good = read_bytes(URDF)
        self.assertFails(check_generated_identical, good + b" ", good)
        self.assertFails(check_generated_identical, good.replace(b"0.085", b"0.086", 1), good)

    def test_check_urdf_fails(self):
        tmp = tempfile.mkdtemp(prefix="test_urdf_bad_")
        try:
            bad = os.path.join(tmp, "bad.urdf")
            with open(bad, "wb") as f:
                f.write(read_bytes(URDF).replace(b'<parent link="middle_gimbal"/>',
                                                 b'<parent link="no_such_link"/>', 1))
            self.assertFails(check_urdf_tool, bad)
        finally:
            shutil.rmtree(tmp, ignore_errors=True)

    def test_links_check_fails(self):
        def drop_integrator(root):
            root.remove(_link(root, "integrator_10"))
            root.remove(_joint(root, [j.get("name") for j in root.findall("joint")
                                      if j.find("child").get("link") == "integrator_10"][0]))
        self.assertFails(check_links, _mutated(drop_integrator))

    def test_joint_type_check_fails(self):
        self.assertFails(check_joints, _mutated(
            lambda r: _joint(r, "middle_gimbal_joint").set("type", "continuous")))

    def test_joint_axis_check_fails(self):
        self.assertFails(check_joints, _mutated(
            lambda r: _joint(r, "housing_5_joint").find("axis").set("xyz", "0 1 0")))
        self.assertFails(check_joints, _mutated(
            lambda r: _joint(r, "outer_gimbal_joint").find("origin").set("rpy", "0 0 1.5707963")))

    def test_joint_parent_check_fails(self):
        self.assertFails(check_joints, _mutated(
            lambda r: _joint(r, "pendulum_7_joint").find("parent").set("link", "middle_gimbal")))

    def test_joint_limit_check_fails(self):
        self.assertFails(check_joints, _mutated(
            lambda r: _joint(r, "housing_3_joint").find("limit").set("upper", "0.2")))

    def test_mimic_multiplier_check_fails(self):
        self.assertFails(check_mimic, _mutated(
            lambda r: _joint(r, "housing_2_joint").find("mimic").set("multiplier", "1")))

    def test_mimic_master_check_fails(self):
        self.assertFails(check_mimic, _mutated(
            lambda r: _joint(r, "housing_4_joint").find("mimic").set("joint", "housing_1_joint")))

    def test_visual_check_fails(self):
        def drop_visuals(root):
            l = _link(root, "integrator_9")
            for v in l.findall("visual"):
                l.remove(v)
        self.assertFails(check_visuals, _mutated(drop_visuals))

    def test_material_check_fails(self):
        def drop_material(root):
            v = _link(root, "corrector_12").find("visual")
            v.remove(v.find("material"))
        self.assertFails(check_visuals, _mutated(drop_material))

    def test_gimbal_check_fails(self):
        self.assertFails(check_gimbal_kinematics, _mutated(
            lambda r: _joint(r, "middle_gimbal_joint").find("axis").set("xyz", "1 0 0")))
        self.assertFails(check_gimbal_kinematics, _mutated(
            lambda r: _joint(r, "inner_gimbal_joint").find("origin").set("xyz", "0 0 0.05")))

    def test_spin_axis_check_fails(self):
        # rotor 3 not turned onto x
        self.assertFails(check_spin_axes, _mutated(
            lambda r: _joint(r, "rotor_3_joint").find("origin").set("rpy", "0 0 0")))
        # rotor 2 reversed (along +y instead of -y)
        def flip(root):
            o = _joint(root, "rotor_2_joint").find("origin")
            o.set("rpy", _joint(root, "rotor_1_joint").find("origin").get("rpy"))
        self.assertFails(check_spin_axes, _mutated(flip))
        # housing 6 turning the wrong way (mimic +1)
        self.assertFails(check_spin_axes, _mutated(
            lambda r: _joint(r, "housing_6_joint").find("mimic").set("multiplier", "1")))

    def test_pendulum_check_fails(self):
        self.assertFails(check_pendulums, _mutated(
            lambda r: _joint(r, "pendulum_8_joint").find("axis").set("xyz", "0 -1 0")))

        def bob_up(root):
            for v in _link(root, "pendulum_7").findall("visual"):
                if v.find("geometry")[0].tag == "sphere":
                    v.find("origin").set("xyz", "0 0 0.075")
        self.assertFails(check_pendulums, _mutated(bob_up))

    def test_corrector_check_fails(self):
        self.assertFails(check_correctors, _mutated(
            lambda r: _joint(r, "corrector_11_joint").find("origin").set("xyz", "0.05 0.05 -0.02")))

    def test_colour_check_fails(self):
        def same_colour(root):
            for m in root.findall("material"):
                if m.get("name") == "corrector_cyan":
                    m.find("color").set("rgba", "1 0.5 0 1")  # the integrators' orange
        self.assertFails(check_colours, _mutated(same_colour))

        def green_rotor(root):
            for m in root.findall("material"):
                if m.get("name") == "rotor_12_red":
                    m.find("color").set("rgba", "0.2 0.9 0.2 1")
        self.assertFails(check_colours, _mutated(green_rotor))

    def test_yaml_check_fails(self):
        m = Model.from_file(URDF)
        good = load_yaml(JOINTS_YAML)
        bad = copy.deepcopy(good)
        bad["joints"].remove("housing_5_joint")
        self.assertFails(check_joint_yaml, bad, m)
        bad = copy.deepcopy(good)
        bad["mimic"][1]["multiplier"] = 1.0
        self.assertFails(check_joint_yaml, bad, m)
        bad = copy.deepcopy(good)
        bad["joints"].append("housing_2_joint")
        self.assertFails(check_joint_yaml, bad, m)


# ------------------------------------------------------------------------------------------
# Running, optionally with a JUnit XML result file (for catkin_test_results).


if __name__ == "__main__":
    sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
    import junit_unittest  # noqa: E402
    sys.exit(junit_unittest.main(sys.argv, "test_urdf"))
