#!/usr/bin/env python3
"""Write the URDF of the free-azimuth gyro platform (Ishlinsky, Fig. 3 of chapter II).

Usage:
    make_urdf.py OUTPUT.urdf [--prefix PREFIX]      (OUTPUT "-" writes to stdout)

Python 3 standard library only. The output is deterministic: the same arguments give the same
bytes on every run, whatever the output path, so the committed urdf/free_azimuth_platform.urdf
can be checked against a fresh run (test/test_urdf.py does).

The assembly, in the seed's numbering:
  base_link            the vehicle mount (REP 103 body axes: x forward, y left, z up). Its
                       origin is the suspension point, the common centre of the three gimbal
                       axes; the mounting plate and pillars are drawn below it.
  outer_gimbal         outer ring, turns about the body x axis            (q1, continuous)
  middle_gimbal        middle ring, turns about the outer ring's y axis   (q2, +-pi/2)
  platform             the platform Pi, turns about the middle ring's z axis (q3, continuous),
                       so that C_platform_to_body = Rx(q1) Ry(q2) Rz(q3)
  housing_1..6         gyro housings; the joint angle is the deviation e = angle - pi/2 of the
                       precession angle (delta for 1-2, gamma for 3-4, epsilon for 5-6). The
                       anti-parallelogram couples the two housings of a pair: housing 2, 4, 6 is
                       a mimic of 1, 3, 5 with multiplier -1.
  rotor_1..6           the rotors; each rotor frame's z axis is the spin axis (the direction
                       of the proper angular momentum H^(N) of (2.7), (2.12), (2.17)).
  pendulum_7, _8       pendulums; 7 swings about the platform x axis (theta), 8 about y (psi)
  integrator_9, _10    integrating devices forming N12 = k int(theta) and N34 = -k int(psi)
  corrector_11, _12    correction electromagnets on the precession axes of housings 1 and 3
  constant_moment_13, _14   devices adding the constant moments N3 and N4
"""

import argparse
import math
import re
import sys

PI = math.pi
HALF_PI = 0.5 * math.pi

# ------------------------------------------------------------------------------------------
# Small vector / rotation helpers (no numpy: standard library only).


def cross(a, b):
    return (a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0])


def scale(a, s):
    return tuple(s * x for x in a)


def add(*vs):
    return tuple(sum(c) for c in zip(*vs))


def rpy_from_columns(c0, c1, c2):
    """URDF roll-pitch-yaw (R = Rz(yaw) Ry(pitch) Rx(roll)) of the rotation whose columns are
    the unit vectors c0, c1, c2 (the rotated frame's x, y, z axes in the parent frame)."""
    # Snap rounding noise (cos(pi/2) = 6e-17 and the like) and signed zeros, so that the
    # branch taken and the sign of +-pi do not depend on the last bit.
    r = [[round(c[i], 12) + 0.0 for c in (c0, c1, c2)] for i in range(3)]
    if abs(r[2][0]) > 1.0 - 1e-12:
        # pitch = -+pi/2: only roll - yaw is defined; take yaw = 0.
        pitch = -HALF_PI if r[2][0] > 0 else HALF_PI
        roll = math.atan2(-r[1][2], r[1][1])
        yaw = 0.0
    else:
        pitch = math.atan2(-r[2][0], math.hypot(r[0][0], r[1][0]))
        roll = math.atan2(r[2][1], r[2][2])
        yaw = math.atan2(r[1][0], r[0][0])
    return tuple(snap_angle(a) for a in (roll, pitch, yaw))


def snap_angle(a):
    """-pi and pi are the same angle: write pi; and write -0 as 0."""
    if abs(a + PI) < 1e-12:
        return PI
    return a + 0.0


def frame_rpy(x_dir, z_dir):
    """rpy of a frame with its x axis along x_dir and z axis along z_dir (orthogonal units)."""
    y_dir = cross(z_dir, x_dir)
    return rpy_from_columns(x_dir, y_dir, z_dir)


def z_to_rpy(d):
    """rpy of a frame whose z axis is the unit axis direction d (a cylinder's axis)."""
    # The frame's x axis is helper x d, with the helper chosen by a fixed rule: z unless d is
    # near z. Then x is never along +-z, which keeps the rpy away from pitch = +-pi/2.
    helper = (0.0, 0.0, 1.0) if abs(d[2]) < 0.9 else (1.0, 0.0, 0.0)
    x_dir = cross(helper, d)
    n = math.sqrt(sum(c * c for c in x_dir))
    x_dir = scale(x_dir, 1.0 / n)
    return frame_rpy(x_dir, d)


X = (1.0, 0.0, 0.0)
Y = (0.0, 1.0, 0.0)
Z = (0.0, 0.0, 1.0)
ZERO = (0.0, 0.0, 0.0)


def neg(a):
    return scale(a, -1.0)


# ------------------------------------------------------------------------------------------
# Deterministic number formatting.


def fmt(v):
    s = "%.9f" % v
    s = s.rstrip("0").rstrip(".")
    if s in ("-0", ""):
        s = "0"
    return s


def fvec(v):
    return " ".join(fmt(c) for c in v)


# ------------------------------------------------------------------------------------------
# Materials: one colour family per group of bodies.

MATERIALS = [
    # name, rgba, comment
    ("mount_olive", (0.33, 0.36, 0.20, 1.0), "vehicle mount"),
    ("gimbal_grey", (0.55, 0.55, 0.57, 1.0), "outer gimbal ring"),
    ("gimbal_grey_light", (0.76, 0.76, 0.78, 1.0), "middle gimbal ring"),
    ("platform_blue", (0.12, 0.42, 0.95, 0.85), "platform Pi (a little translucent)"),
    ("platform_fitting_blue", (0.08, 0.22, 0.60, 1.0), "shaft, posts and brackets of Pi"),
    ("gyro_12_red", (0.80, 0.10, 0.10, 1.0), "housings 1, 2"),
    ("rotor_12_red", (1.00, 0.45, 0.40, 1.0), "rotors 1, 2"),
    ("gyro_34_green", (0.10, 0.62, 0.15, 1.0), "housings 3, 4"),
    ("rotor_34_green", (0.45, 0.92, 0.45, 1.0), "rotors 3, 4"),
    ("gyro_56_gold", (0.85, 0.65, 0.05, 1.0), "housings 5, 6"),
    ("rotor_56_gold", (1.00, 0.88, 0.30, 1.0), "rotors 5, 6"),
    ("pendulum_magenta", (0.90, 0.10, 0.75, 1.0), "pendulum rods 7, 8"),
    ("pendulum_bob_magenta", (0.60, 0.02, 0.50, 1.0), "pendulum bobs 7, 8"),
    ("integrator_orange", (1.00, 0.50, 0.00, 1.0), "integrators 9, 10"),
    ("corrector_cyan", (0.00, 0.80, 0.85, 1.0), "correction electromagnets 11, 12"),
    ("constant_moment_violet", (0.48, 0.30, 0.95, 1.0), "constant-moment devices 13, 14"),
]

# ------------------------------------------------------------------------------------------
# Dimensions (metres).

R_OUTER = 0.225          # outer ring mean radius (0.45 m across)
R_MIDDLE = 0.200         # middle ring mean radius (0.40 m across)
RING_THICK = 0.012       # radial thickness of a ring band
RING_WIDTH = 0.025       # width of a ring band (along the ring's normal)
RING_SEGMENTS = 32       # a ring is drawn as this many boxes

PLATFORM_R = 0.150       # platform disc radius (0.30 m across)
PLATFORM_T = 0.012       # platform disc thickness
TOP = 0.5 * PLATFORM_T   # z of the platform's upper face
BOTTOM = -TOP            # z of its lower face

ROTOR_R = 0.025          # rotor radius (5 cm across)
ROTOR_L = 0.025          # rotor length along the spin axis
HOUSING_HALF = 0.030     # half size of a housing frame across the spin axis
PLATE_OFF = 0.020        # side plates of a housing, offset along the spin axis
PLATE_T = 0.004
BAR_T = 0.006
HOUSING_RISE = 0.040     # housings 1-4: housing centre above their pivot on the platform

# Housings: pivot point on Pi, precession (joint) axis, spin axis at zero deviation.
# Spin axes from (2.7), (2.12), (2.17) at delta = gamma = epsilon = pi/2:
#   H1 = ( cos d,  sin d, 0)       H2 = ( cos d, -sin d, 0)
#   H3 = ( sin g, -cos g, 0)       H4 = (-sin g, -cos g, 0)
#   H5 = (0,  sin e, -cos e)       H6 = (0, -sin e, -cos e)
# With d = pi/2 + e1 and the joint angle e1 about +z, H1 = Rz(e1) (0, 1, 0); housing 2 turns by
# -e1 and H2 = Rz(-e1) (0, -1, 0). Likewise H3 = Rz(e3) (1, 0, 0), H4 = Rz(-e3) (-1, 0, 0),
# H5 = Rx(e5) (0, 1, 0), H6 = Rx(-e5) (0, -1, 0): positive joint axes +z, +z, +x and
# multiplier -1 reproduce the seed's projections for every deviation.
PIVOT_Z_56 = TOP + HOUSING_RISE  # housings 5, 6 pivot about an axis through their centre
HOUSINGS = [
    # n, pivot on Pi, joint axis, spin at zero, master (None: independent), pair
    (1, (0.085, 0.050, TOP), Z, Y, None, "12"),
    (2, (0.085, -0.050, TOP), Z, neg(Y), 1, "12"),
    (3, (-0.085, 0.050, TOP), Z, X, None, "34"),
    (4, (-0.085, -0.050, TOP), Z, neg(X), 3, "34"),
    (5, (0.0, 0.095, PIVOT_Z_56), X, Y, None, "56"),
    (6, (0.0, -0.095, PIVOT_Z_56), X, neg(Y), 5, "56"),
]
HOUSING_TEXT = {
    1: "Gyro 1 of the x pair 1-2: precession angle delta about an axis parallel to z of Pi; "
       "spin H1 = (cos delta, sin delta, 0), +y at delta = pi/2 (2.7).",
    2: "Gyro 2 of the x pair 1-2: turns by minus housing 1's deviation (anti-parallelogram, "
       "mimic of 1); spin H2 = (cos delta, -sin delta, 0), -y at delta = pi/2 (2.7).",
    3: "Gyro 3 of the y pair 3-4: precession angle gamma about an axis parallel to z of Pi; "
       "spin H3 = (sin gamma, -cos gamma, 0), +x at gamma = pi/2 (2.12).",
    4: "Gyro 4 of the y pair 3-4: turns by minus housing 3's deviation (anti-parallelogram, "
       "mimic of 3); spin H4 = (-sin gamma, -cos gamma, 0), -x at gamma = pi/2 (2.12).",
    5: "Gyro 5 of the z pair 5-6: precession angle epsilon about an axis parallel to x of Pi; "
       "spin H5 = (0, sin eps, -cos eps), +y at eps = pi/2 (2.17).",
    6: "Gyro 6 of the z pair 5-6: turns by minus housing 5's deviation (anti-parallelogram, "
       "mimic of 5); spin H6 = (0, -sin eps, -cos eps), -y at eps = pi/2 (2.17).",
}

PENDULUM_LEN = 0.075     # pivot to bob centre
PENDULUMS = [
    # n, pivot on Pi (below it), swing axis, bracket offset along the axis
    (7, (0.0, -0.090, BOTTOM - 0.016), X),
    (8, (-0.090, 0.0, BOTTOM - 0.016), Y),
]

LIMITS = {
    "gimbal": (50.0, 10.0),      # effort N m, velocity rad/s
    "housing": (1.0, 5.0),
    "pendulum": (0.1, 10.0),
}
HOUSING_LIMIT = 0.5
PENDULUM_LIMIT = 0.5


# ------------------------------------------------------------------------------------------
# XML writer.


def check_comment(text):
    if "--" in text or text.endswith("-"):
        raise ValueError("XML comment must not contain '--': %r" % text)
    return text


class Writer:
    def __init__(self, prefix):
        self.prefix = prefix
        self.lines = []

    def n(self, name):
        return self.prefix + name

    def line(self, indent, text):
        self.lines.append("  " * indent + text)

    def blank(self):
        self.lines.append("")

    def comment(self, indent, text):
        self.line(indent, "<!-- %s -->" % check_comment(text))

    def text(self):
        return "\n".join(self.lines) + "\n"


def origin_xml(xyz, rpy):
    return '<origin xyz="%s" rpy="%s"/>' % (fvec(xyz), fvec(rpy))


class Visual:
    def __init__(self, geometry, material, xyz=ZERO, rpy=ZERO, name=None):
        self.geometry = geometry  # ("box", (sx, sy, sz)) | ("cylinder", r, l) | ("sphere", r)
        self.material = material
        self.xyz = xyz
        self.rpy = rpy
        self.name = name


def box(size, material, xyz=ZERO, rpy=ZERO, name=None):
    return Visual(("box", size), material, xyz, rpy, name)


def cylinder(radius, length, material, xyz=ZERO, axis=Z, name=None):
    """A cylinder whose axis is the unit vector `axis` of the link frame."""
    rpy = ZERO if axis == Z else z_to_rpy(axis)
    return Visual(("cylinder", radius, length), material, xyz, rpy, name)


def sphere(radius, material, xyz=ZERO, name=None):
    return Visual(("sphere", radius), material, xyz, ZERO, name)


def write_link(w, name, visuals):
    w.line(1, '<link name="%s">' % w.n(name))
    for v in visuals:
        w.line(2, "<visual>" if v.name is None else '<visual name="%s">' % v.name)
        w.line(3, origin_xml(v.xyz, v.rpy))
        w.line(3, "<geometry>")
        g = v.geometry
        if g[0] == "box":
            w.line(4, '<box size="%s"/>' % fvec(g[1]))
        elif g[0] == "cylinder":
            w.line(4, '<cylinder radius="%s" length="%s"/>' % (fmt(g[1]), fmt(g[2])))
        elif g[0] == "sphere":
            w.line(4, '<sphere radius="%s"/>' % fmt(g[1]))
        else:
            raise ValueError(g)
        w.line(3, "</geometry>")
        w.line(3, '<material name="%s"/>' % v.material)
        w.line(2, "</visual>")
    w.line(1, "</link>")


def write_joint(w, name, jtype, parent, child, xyz=ZERO, rpy=ZERO, axis=None, limit=None,
                mimic=None):
    w.line(1, '<joint name="%s" type="%s">' % (w.n(name), jtype))
    w.line(2, '<parent link="%s"/>' % w.n(parent))
    w.line(2, '<child link="%s"/>' % w.n(child))
    w.line(2, origin_xml(xyz, rpy))
    if axis is not None:
        w.line(2, '<axis xyz="%s"/>' % fvec(axis))
    if limit is not None:
        lower, upper, effort, velocity = limit
        if lower is None:
            w.line(2, '<limit effort="%s" velocity="%s"/>' % (fmt(effort), fmt(velocity)))
        else:
            w.line(2, '<limit lower="%s" upper="%s" effort="%s" velocity="%s"/>'
                   % (fmt(lower), fmt(upper), fmt(effort), fmt(velocity)))
    if mimic is not None:
        master, multiplier = mimic
        w.line(2, '<mimic joint="%s" multiplier="%s" offset="0"/>'
               % (w.n(master), fmt(multiplier)))
    w.line(1, "</joint>")


# ------------------------------------------------------------------------------------------
# Geometry of the bodies.


def ring_visuals(radius, u, v, normal, material):
    """A ring of boxes in the plane spanned by unit vectors u, v (normal = u x v)."""
    out = []
    seg_len = 2.0 * radius * math.tan(PI / RING_SEGMENTS) + 0.002
    for k in range(RING_SEGMENTS):
        a = 2.0 * PI * k / RING_SEGMENTS
        radial = add(scale(u, math.cos(a)), scale(v, math.sin(a)))
        centre = scale(radial, radius)
        out.append(box((RING_THICK, seg_len, RING_WIDTH), material, centre,
                       frame_rpy(radial, normal)))
    return out


def base_visuals():
    m = "mount_olive"
    pillar_x = R_OUTER + 0.040
    plate_z = -0.310
    out = [box((0.60, 0.32, 0.020), m, (0.0, 0.0, plate_z))]
    for s in (1.0, -1.0):
        # pillar from the plate up to the outer axis, and the bearing boss on it
        out.append(box((0.030, 0.060, -plate_z), m, (s * pillar_x, 0.0, 0.5 * plate_z)))
        out.append(cylinder(0.022, 0.030, m, (s * pillar_x, 0.0, 0.0), X))
    return out


def outer_visuals():
    m = "gimbal_grey"
    out = ring_visuals(R_OUTER, X, Y, Z, m)  # ring in the xy plane at q = 0
    for s in (1.0, -1.0):
        # trunnions of the outer axis (x) into the mount's pillars
        out.append(cylinder(0.008, 0.050, m, (s * (R_OUTER + 0.025), 0.0, 0.0), X))
        # bosses carrying the middle axis (y)
        out.append(cylinder(0.016, 0.020, m, (0.0, s * R_OUTER, 0.0), Y))
    return out


def middle_visuals():
    m = "gimbal_grey_light"
    out = ring_visuals(R_MIDDLE, Y, Z, X, m)  # ring in the yz plane at q = 0
    for s in (1.0, -1.0):
        # trunnions of the middle axis (y) into the outer ring
        out.append(cylinder(0.008, 0.030, m, (0.0, s * (R_MIDDLE + 0.015), 0.0), Y))
        # bosses carrying the inner axis (z)
        out.append(cylinder(0.014, 0.024, m, (0.0, 0.0, s * R_MIDDLE), Z))
    return out


def platform_visuals():
    mb, mf = "platform_blue", "platform_fitting_blue"
    out = [cylinder(PLATFORM_R, PLATFORM_T, mb, name="platform_disc")]
    # the inner-axis shaft, from bearing to bearing in the middle ring
    out.append(cylinder(0.006, 2.0 * R_MIDDLE, mf, name="inner_shaft"))
    # posts carrying the x-parallel pivots of housings 5 and 6
    post_h = PIVOT_Z_56 + 0.006 - TOP
    for n, pivot, axis, spin, master, pair in HOUSINGS:
        if axis != X:
            continue
        for s in (1.0, -1.0):
            out.append(box((0.006, 0.016, post_h), mf,
                           (pivot[0] + s * (HOUSING_HALF + 0.013), pivot[1], TOP + 0.5 * post_h)))
    # brackets of the pendulum pivots
    for n, pivot, axis in PENDULUMS:
        low = pivot[2] - 0.006                  # the bracket reaches a little below the pivot
        height = BOTTOM - low
        across = 0.006 if axis == X else 0.012  # thin along the swing axis
        size = (across, 0.018 - across, height)
        centre = add(pivot, scale(axis, 0.016))
        out.append(box(size, mf, (centre[0], centre[1], 0.5 * (BOTTOM + low))))
    return out


def housing_visuals(axis, spin, pair):
    """Open housing frame around the rotor, in the housing frame (x, y, z = the platform's at
    zero deviation). Housings 1-4 stand on a pivot on Pi with their centre HOUSING_RISE above
    it; housings 5, 6 have their centre on the pivot axis."""
    m = "gyro_%s_%s" % (pair, {"12": "red", "34": "green", "56": "gold"}[pair])
    centre = scale(axis, HOUSING_RISE) if axis == Z else ZERO
    rpy = frame_rpy(spin, axis)     # box axes: x along spin, y along t, z along the pivot
    out = []
    for s in (1.0, -1.0):
        # side plates carrying the rotor bearings
        out.append(box((PLATE_T, 2 * HOUSING_HALF, 2 * HOUSING_HALF), m,
                       add(centre, scale(spin, s * PLATE_OFF)), rpy))
        # end bars joining the plates where the pivot axis meets the frame (narrow, so the
        # rotor stays visible)
        out.append(box((2 * PLATE_OFF + PLATE_T, 2 * BAR_T, BAR_T), m,
                       add(centre, scale(axis, s * HOUSING_HALF)), rpy))
    if axis == Z:
        # pivot pin into the platform
        out.append(cylinder(0.005, HOUSING_RISE - HOUSING_HALF, m,
                            scale(axis, 0.5 * (HOUSING_RISE - HOUSING_HALF)), axis))
    else:
        for s in (1.0, -1.0):
            out.append(cylinder(0.004, 0.018, m, scale(axis, s * (HOUSING_HALF + 0.008)), axis))
    # bearing bosses of the spin axis on the side plates
    for s in (1.0, -1.0):
        out.append(cylinder(0.006, 0.006, m, add(centre, scale(spin, s * (PLATE_OFF + 0.004))),
                            spin))
    return out, centre


def rotor_visuals(pair):
    m = "rotor_%s_%s" % (pair, {"12": "red", "34": "green", "56": "gold"}[pair])
    # In the rotor frame the spin axis is z.
    return [cylinder(ROTOR_R, ROTOR_L, m, name="rotor_wheel"),
            cylinder(0.003, 2 * PLATE_OFF + 0.004, m, name="spin_axle")]


def pendulum_visuals(axis):
    mr, mb = "pendulum_magenta", "pendulum_bob_magenta"
    return [cylinder(0.004, 0.026, mr, ZERO, axis, name="pivot_pin"),
            cylinder(0.003, PENDULUM_LEN, mr, (0.0, 0.0, -0.5 * PENDULUM_LEN), Z, name="rod"),
            sphere(0.012, mb, (0.0, 0.0, -PENDULUM_LEN), name="bob")]


# Fixed instruments on the platform: n, link, joint origin on Pi, visuals, comment.
def instruments():
    zc = BOTTOM - 0.015
    h1 = HOUSINGS[0][1]
    h3 = HOUSINGS[2][1]
    return [
        ("integrator_9", (0.060, -0.070, BOTTOM - 0.018),
         [box((0.040, 0.030, 0.036), "integrator_orange")],
         "9: integrating device of pendulum 7: forms N12 = k int theta dt for corrector 11."),
        ("integrator_10", (-0.065, -0.070, BOTTOM - 0.018),
         [box((0.030, 0.040, 0.036), "integrator_orange")],
         "10: integrating device of pendulum 8: forms N34 = -k int psi dt for corrector 12."),
        ("corrector_11", (h1[0], h1[1], zc),
         [cylinder(0.014, 0.030, "corrector_cyan")],
         "11: correction electromagnet on the precession axis of housing 1 (coaxial with it, "
         "under Pi): applies N12 + N3."),
        ("corrector_12", (h3[0], h3[1], zc),
         [cylinder(0.014, 0.030, "corrector_cyan")],
         "12: correction electromagnet on the precession axis of housing 3 (coaxial with it, "
         "under Pi): applies N34 + N4."),
        ("constant_moment_13", (0.095, -0.005, BOTTOM - 0.016),
         [cylinder(0.016, 0.032, "constant_moment_violet", axis=Y)],
         "13: device feeding the constant moment N3 (2.45), (2.61) to corrector 11."),
        ("constant_moment_14", (-0.030, 0.090, BOTTOM - 0.016),
         [cylinder(0.016, 0.032, "constant_moment_violet", axis=X)],
         "14: device feeding the constant moment N4 (2.45), (2.61) to corrector 12."),
    ]


# ------------------------------------------------------------------------------------------


def build(prefix):
    w = Writer(prefix)
    w.line(0, '<?xml version="1.0"?>')
    w.comment(0, "Generated by scripts/make_urdf.py of the free_azimuth_ins package. Do not edit: "
                 "regenerate with  scripts/make_urdf.py urdf/free_azimuth_platform.urdf")
    w.comment(0, "A. Yu. Ishlinsky's free-azimuth gyro platform, Fig. 3 of chapter II of the "
                 "seed. Numbers 1 to 14 are the seed's; Pi is the platform.")
    w.comment(0, "Link and joint name prefix: %s" % ('"%s"' % prefix if prefix else "none"))
    w.line(0, '<robot name="free_azimuth_platform">')
    w.blank()
    w.comment(1, "Materials: one colour family per group of bodies.")
    for name, rgba, text in MATERIALS:
        w.line(1, '<material name="%s"><color rgba="%s"/></material>  <!-- %s -->'
               % (name, fvec(rgba), check_comment(text)))
    w.blank()

    w.comment(1, "Vehicle mount, the vehicle body: REP 103 axes x forward, y left, z up. Its "
                 "origin is the suspension point (the gimbal axes' common centre).")
    write_link(w, "base_link", base_visuals())
    w.blank()

    w.comment(1, "Outer gimbal ring: turns about the body x axis, angle q1.")
    write_joint(w, "outer_gimbal_joint", "continuous", "base_link", "outer_gimbal",
                axis=X, limit=(None, None) + LIMITS["gimbal"])
    write_link(w, "outer_gimbal", outer_visuals())
    w.blank()

    w.comment(1, "Middle gimbal ring: turns about the outer ring's y axis, angle q2 "
                 "(gimbal lock at +-pi/2).")
    write_joint(w, "middle_gimbal_joint", "revolute", "outer_gimbal", "middle_gimbal",
                axis=Y, limit=(-HALF_PI, HALF_PI) + LIMITS["gimbal"])
    write_link(w, "middle_gimbal", middle_visuals())
    w.blank()

    w.comment(1, "Platform Pi: turns about the middle ring's z axis, angle q3, so that "
                 "C_platform_to_body = Rx(q1) Ry(q2) Rz(q3). x, y in its plane, z its normal.")
    write_joint(w, "inner_gimbal_joint", "continuous", "middle_gimbal", "platform",
                axis=Z, limit=(None, None) + LIMITS["gimbal"])
    write_link(w, "platform", platform_visuals())
    w.blank()

    for n, pivot, axis, spin, master, pair in HOUSINGS:
        w.comment(1, HOUSING_TEXT[n])
        w.comment(1, "Joint angle: deviation e = precession angle - pi/2; limits +-%s rad."
                  % fmt(HOUSING_LIMIT))
        write_joint(w, "housing_%d_joint" % n, "revolute", "platform", "housing_%d" % n,
                    xyz=pivot, axis=axis,
                    limit=(-HOUSING_LIMIT, HOUSING_LIMIT) + LIMITS["housing"],
                    mimic=None if master is None else ("housing_%d_joint" % master, -1.0))
        visuals, centre = housing_visuals(axis, spin, pair)
        write_link(w, "housing_%d" % n, visuals)
        w.comment(1, "Rotor %d: the rotor frame's z axis is the spin axis of gyro %d." % (n, n))
        write_joint(w, "rotor_%d_joint" % n, "fixed", "housing_%d" % n, "rotor_%d" % n,
                    xyz=centre, rpy=z_to_rpy(spin))
        write_link(w, "rotor_%d" % n, rotor_visuals(pair))
        w.blank()

    for n, pivot, axis in PENDULUMS:
        if n == 7:
            w.comment(1, "Pendulum 7: swings about the x axis of Pi, angle theta (positive "
                         "about +x, in the yz plane); hangs along -z at theta = 0, toward +y for "
                         "theta > 0. Equilibrium theta = atan2(-f_y, f_z).")
        else:
            w.comment(1, "Pendulum 8: swings about the y axis of Pi, angle psi (positive "
                         "about +y, in the xz plane); hangs along -z at psi = 0, toward -x for "
                         "psi > 0. Equilibrium psi = atan2(f_x, f_z).")
        write_joint(w, "pendulum_%d_joint" % n, "revolute", "platform", "pendulum_%d" % n,
                    xyz=pivot, axis=axis,
                    limit=(-PENDULUM_LIMIT, PENDULUM_LIMIT) + LIMITS["pendulum"])
        write_link(w, "pendulum_%d" % n, pendulum_visuals(axis))
        w.blank()

    for link, xyz, visuals, text in instruments():
        w.comment(1, text)
        write_joint(w, link + "_joint", "fixed", "platform", link, xyz=xyz)
        write_link(w, link, visuals)
        w.blank()

    w.line(0, "</robot>")
    return w.text()


PREFIX_RE = re.compile(r"^([A-Za-z_][A-Za-z0-9_]*(/[A-Za-z_][A-Za-z0-9_]*)*[/_]?)?$")


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("output", help="path of the URDF to write ('-' for stdout)")
    ap.add_argument("--prefix", default="",
                    help="prefix for every link and joint name, e.g. 'fai_' or 'vehicle1/' "
                         "(default: none)")
    args = ap.parse_args(argv)
    if not PREFIX_RE.match(args.prefix):
        ap.error("invalid --prefix %r: letters, digits, '_' and '/' separators only" % args.prefix)
    data = build(args.prefix).encode("ascii")
    if args.output == "-":
        sys.stdout.buffer.write(data)
    else:
        with open(args.output, "wb") as f:
            f.write(data)
    return 0


if __name__ == "__main__":
    sys.exit(main())
