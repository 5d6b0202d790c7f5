#!/usr/bin/env python3
"""Write models/robots/biped.urdf and models/robots/quadruped.urdf from their dimensions.

Run by hand (not by the build), python3 standard library only:

    python3 models/robots/generate_robots.py            # writes both URDFs next to this script
    python3 models/robots/generate_robots.py --check    # fails if the files on disk differ

Every link is a union of solid primitives (box, cylinder, sphere) with a mass each. The link's
mass, centre of mass and rotational inertia about the centre of mass are computed from those
primitives (parallel-axis theorem), so the inertial data is consistent with the geometry: a sum
of physically realisable solids is positive definite and satisfies Ixx + Iyy >= Izz and its
permutations. Collision shapes are the primitives marked `collide`; every primitive is also
drawn as visual geometry.

Inertia tensors are written in the link frame's axes (inertial origin rpy = 0), so a consumer
that ignores the inertial rotation still reads the right tensor.

After generating, the script prints the nominal-stance figures (total mass, CoM height) that
models/robots/README.md and walk::robots (models/src/robots.cpp) quote.
"""

import argparse
import math
import os
import sys

HERE = os.path.dirname(os.path.abspath(__file__))

# --------------------------------------------------------------------------------------------
# Primitives and rigid-body maths
# --------------------------------------------------------------------------------------------


class Box:
    def __init__(self, size, mass, xyz=(0.0, 0.0, 0.0), collide=True):
        self.size, self.mass, self.xyz, self.collide = tuple(size), mass, tuple(xyz), collide

    def inertia(self):
        # Solid cuboid about its centre: I_xx = m (b^2 + c^2) / 12, ...
        a, b, c = self.size
        m = self.mass
        return diag(m * (b * b + c * c) / 12, m * (a * a + c * c) / 12, m * (a * a + b * b) / 12)

    def geometry(self):
        return '<box size="%s"/>' % fmt_vec(self.size), "0 0 0"


class Cylinder:
    """Solid cylinder of radius r and length L along the link axis `axis` ('x', 'y' or 'z')."""

    def __init__(self, radius, length, axis, mass, xyz=(0.0, 0.0, 0.0), collide=True):
        self.radius, self.length, self.axis = radius, length, axis
        self.mass, self.xyz, self.collide = mass, tuple(xyz), collide

    def inertia(self):
        # About the centre: I_axis = m r^2 / 2, I_perp = m (3 r^2 + L^2) / 12.
        m, r, length = self.mass, self.radius, self.length
        along = m * r * r / 2
        perp = m * (3 * r * r + length * length) / 12
        return diag(*[along if a == self.axis else perp for a in "xyz"])

    def geometry(self):
        # URDF cylinders lie along the z axis of their origin frame.
        rpy = {"z": "0 0 0", "x": "0 %s 0" % fmt(math.pi / 2), "y": "%s 0 0" % fmt(math.pi / 2)}
        return ('<cylinder radius="%s" length="%s"/>' % (fmt(self.radius), fmt(self.length)),
                rpy[self.axis])


class Sphere:
    def __init__(self, radius, mass, xyz=(0.0, 0.0, 0.0), collide=True):
        self.radius, self.mass, self.xyz, self.collide = radius, mass, tuple(xyz), collide

    def inertia(self):
        # Solid ball: I = 2 m r^2 / 5.
        i = 0.4 * self.mass * self.radius ** 2
        return diag(i, i, i)

    def geometry(self):
        return '<sphere radius="%s"/>' % fmt(self.radius), "0 0 0"


def diag(a, b, c):
    return [[a, 0.0, 0.0], [0.0, b, 0.0], [0.0, 0.0, c]]


def mat_add(a, b):
    return [[a[i][j] + b[i][j] for j in range(3)] for i in range(3)]


def mat_mul(a, b):
    return [[sum(a[i][k] * b[k][j] for k in range(3)) for j in range(3)] for i in range(3)]


def mat_vec(a, v):
    return [sum(a[i][k] * v[k] for k in range(3)) for i in range(3)]


def vec_add(a, b):
    return [a[i] + b[i] for i in range(3)]


def rot_axis(axis, angle):
    """Rotation matrix about a unit axis (Rodrigues)."""
    x, y, z = axis
    c, s, t = math.cos(angle), math.sin(angle), 1 - math.cos(angle)
    return [[t * x * x + c, t * x * y - s * z, t * x * z + s * y],
            [t * x * y + s * z, t * y * y + c, t * y * z - s * x],
            [t * x * z - s * y, t * y * z + s * x, t * z * z + c]]


def link_inertial(primitives):
    """Mass, CoM and inertia about the CoM (link axes) of a union of primitives."""
    mass = sum(p.mass for p in primitives)
    com = [sum(p.mass * p.xyz[i] for p in primitives) / mass for i in range(3)]
    inertia = diag(0.0, 0.0, 0.0)
    for p in primitives:
        d = [p.xyz[i] - com[i] for i in range(3)]
        dd = sum(x * x for x in d)
        # Parallel-axis theorem: I_c = I_p + m (|d|^2 E - d d^T).
        shift = [[p.mass * ((dd if i == j else 0.0) - d[i] * d[j]) for j in range(3)]
                 for i in range(3)]
        inertia = mat_add(inertia, mat_add(p.inertia(), shift))
    return mass, com, inertia


# --------------------------------------------------------------------------------------------
# URDF writing
# --------------------------------------------------------------------------------------------


def fmt(x):
    if abs(x) < 1e-15:
        return "0"
    return "%.9g" % x


def fmt_vec(v):
    return " ".join(fmt(x) for x in v)


class Link:
    def __init__(self, name, primitives, comment=None):
        self.name, self.primitives, self.comment = name, primitives, comment

    def xml(self):
        mass, com, inertia = link_inertial(self.primitives)
        out = []
        if self.comment:
            out.append("  <!-- %s -->" % self.comment)
        out.append('  <link name="%s">' % self.name)
        out.append("    <inertial>")
        out.append('      <origin xyz="%s" rpy="0 0 0"/>' % fmt_vec(com))
        out.append('      <mass value="%s"/>' % fmt(mass))
        out.append('      <inertia ixx="%s" ixy="%s" ixz="%s" iyy="%s" iyz="%s" izz="%s"/>' % (
            fmt(inertia[0][0]), fmt(inertia[0][1]), fmt(inertia[0][2]), fmt(inertia[1][1]),
            fmt(inertia[1][2]), fmt(inertia[2][2])))
        out.append("    </inertial>")
        for p in self.primitives:
            geometry, rpy = p.geometry()
            out.append("    <visual>")
            out.append('      <origin xyz="%s" rpy="%s"/>' % (fmt_vec(p.xyz), rpy))
            out.append("      <geometry>%s</geometry>" % geometry)
            out.append("    </visual>")
        for p in self.primitives:
            if not p.collide:
                continue
            geometry, rpy = p.geometry()
            out.append("    <collision>")
            out.append('      <origin xyz="%s" rpy="%s"/>' % (fmt_vec(p.xyz), rpy))
            out.append("      <geometry>%s</geometry>" % geometry)
            out.append("    </collision>")
        out.append("  </link>")
        return "\n".join(out)


class Joint:
    def __init__(self, name, kind, parent, child, xyz, axis=None, lower=None, upper=None,
                 effort=None, velocity=None, damping=None):
        self.name, self.kind, self.parent, self.child = name, kind, parent, child
        self.xyz, self.axis = tuple(xyz), axis
        self.lower, self.upper, self.effort, self.velocity = lower, upper, effort, velocity
        self.damping = damping

    def xml(self):
        out = ['  <joint name="%s" type="%s">' % (self.name, self.kind)]
        out.append('    <parent link="%s"/>' % self.parent)
        out.append('    <child link="%s"/>' % self.child)
        out.append('    <origin xyz="%s" rpy="0 0 0"/>' % fmt_vec(self.xyz))
        if self.kind != "fixed":
            out.append('    <axis xyz="%s"/>' % fmt_vec(self.axis))
            out.append('    <limit lower="%s" upper="%s" effort="%s" velocity="%s"/>' % (
                fmt(self.lower), fmt(self.upper), fmt(self.effort), fmt(self.velocity)))
            if self.damping is not None:
                out.append('    <dynamics damping="%s" friction="0"/>' % fmt(self.damping))
        out.append("  </joint>")
        return "\n".join(out)


def write_urdf(name, header, items):
    lines = ['<?xml version="1.0"?>']
    lines.append("<!-- Generated by models/robots/generate_robots.py; edit the script, not this"
                 " file. -->")
    for h in header:
        lines.append("<!-- %s -->" % h)
    lines.append('<robot name="%s">' % name)
    for item in items:
        if isinstance(item, str):
            lines.append("")
            lines.append("  <!-- %s -->" % item)
        else:
            lines.append(item.xml())
    lines.append("</robot>")
    return "\n".join(lines) + "\n"


def forward_kinematics(links, joints, base, q, base_xyz):
    """World pose (R, p) of every link for joint values q (dict name -> angle), base upright."""
    poses = {base: (diag(1.0, 1.0, 1.0), list(base_xyz))}
    pending = list(joints)
    while pending:
        rest = []
        for j in pending:
            if j.parent not in poses:
                rest.append(j)
                continue
            r, p = poses[j.parent]
            pj = vec_add(p, mat_vec(r, j.xyz))
            rj = r if j.kind == "fixed" else mat_mul(r, rot_axis(j.axis, q.get(j.name, 0.0)))
            poses[j.child] = (rj, pj)
        if len(rest) == len(pending):
            raise RuntimeError("disconnected tree")
        pending = rest
    return poses


def centre_of_mass(links, poses):
    total, moment = 0.0, [0.0, 0.0, 0.0]
    for link in links:
        mass, com, _ = link_inertial(link.primitives)
        r, p = poses[link.name]
        c = vec_add(p, mat_vec(r, com))
        total += mass
        moment = [moment[i] + mass * c[i] for i in range(3)]
    return total, [m / total for m in moment]


# --------------------------------------------------------------------------------------------
# The biped: 12-DoF humanoid lower body with a torso
# --------------------------------------------------------------------------------------------

BIPED = dict(
    hip_y=0.1,          # hip joint centres at y = +-0.1 in the pelvis frame [m]
    hip_z=-0.12,        # and 0.12 m below the pelvis origin [m]
    thigh=0.4,          # hip-pitch axis to knee axis [m]
    shank=0.4,          # knee axis to ankle axes [m]
    ankle_height=0.08,  # ankle axes above the sole's bottom face [m]
    sole=(0.19, 0.095, 0.02),  # sole plate length x width x thickness [m]
    nominal_knee=0.85,   # knee angle of the nominal stance [rad], see walk::robots
)

# Per leg joint: name, axis, (lower, upper) for the RIGHT leg, effort [N m], velocity [rad/s].
# The left leg mirrors the yaw and roll ranges (lower_L = -upper_R, upper_L = -lower_R).
BIPED_JOINTS = [
    ("hip_yaw", (0, 0, 1), (-0.7, 0.7), 80.0, 10.0),
    ("hip_roll", (1, 0, 0), (-0.6, 0.35), 160.0, 10.0),
    ("hip_pitch", (0, 1, 0), (-2.0, 0.6), 160.0, 12.0),
    ("knee", (0, 1, 0), (0.0, 2.4), 200.0, 12.0),
    ("ankle_pitch", (0, 1, 0), (-1.0, 0.7), 120.0, 12.0),
    ("ankle_roll", (1, 0, 0), (-0.4, 0.4), 80.0, 10.0),
]


def biped_model(torso_x):
    d = BIPED
    links, joints, items = [], [], []

    pelvis = Link("pelvis", [Box((0.18, 0.26, 0.10), 7.0)],
                  "base link; frame between the hips, hip centres at (0, +-0.1, -0.12)")
    links.append(pelvis)
    items.append(pelvis)

    for side, s in (("r", -1.0), ("l", 1.0)):
        items.append("%s leg" % ("right" if side == "r" else "left"))
        leg_links = [
            Link(side + "_hip_yaw_link",
                 [Cylinder(0.045, 0.05, "z", 1.0, (0, 0, 0.085), collide=False)]),
            Link(side + "_hip_roll_link", [Box((0.12, 0.08, 0.06), 1.2, collide=False)]),
            Link(side + "_thigh", [Cylinder(0.06, 0.10, "y", 1.5),
                                   Box((0.07, 0.07, 0.30), 2.5, (0, 0, -0.20))]),
            Link(side + "_shank", [Cylinder(0.05, 0.09, "y", 1.0),
                                   Box((0.06, 0.06, 0.30), 1.6, (0, 0, -0.20))]),
            Link(side + "_ankle_pitch_link", [Cylinder(0.035, 0.06, "y", 0.4, collide=False)]),
            Link(side + "_foot", [Box((0.10, 0.07, 0.04), 0.8, (0, 0, -0.04), collide=False)]),
        ]
        origins = [(0, s * d["hip_y"], d["hip_z"]), (0, 0, 0), (0, 0, 0), (0, 0, -d["thigh"]),
                   (0, 0, -d["shank"]), (0, 0, 0)]
        parent = "pelvis"
        for (name, axis, (lo, hi), effort, velocity), link, xyz in zip(BIPED_JOINTS, leg_links,
                                                                       origins):
            if side == "l" and name in ("hip_yaw", "hip_roll", "ankle_roll"):
                lo, hi = -hi, -lo
            joint = Joint(side + "_" + name, "revolute", parent, link.name, xyz, axis, lo, hi,
                          effort, velocity)
            joints.append(joint)
            links.append(link)
            items += [joint, link]
            parent = link.name
        t = d["sole"][2]
        sole = Link(side + "_sole", [Box(d["sole"], 0.6, (0, 0, t / 2))],
                    "sole plate; frame at the centre of its bottom face, z up, x forward")
        joint = Joint(side + "_sole_joint", "fixed", parent, sole.name, (0, 0, -d["ankle_height"]))
        joints.append(joint)
        links.append(sole)
        items += [joint, sole]

    items.append("torso and IMU (fixed to the pelvis)")
    torso = Link("torso", [Box((0.22, 0.32, 0.40), 13.0, (torso_x, 0, 0.20))],
                 "upper body; frame 0.05 m above the pelvis origin")
    imu = Link("imu", [Box((0.02, 0.02, 0.01), 0.01)],
               "IMU; frame coincides with the pelvis frame")
    for joint, link in ((Joint("torso_joint", "fixed", "pelvis", "torso", (0, 0, 0.05)), torso),
                        (Joint("imu_joint", "fixed", "pelvis", "imu", (0, 0, 0)), imu)):
        joints.append(joint)
        links.append(link)
        items += [joint, link]
    return links, joints, items


def biped_stance():
    k = BIPED["nominal_knee"]
    q = {}
    for side in ("r", "l"):
        q[side + "_hip_pitch"] = -k / 2
        q[side + "_knee"] = k
        q[side + "_ankle_pitch"] = -k / 2
    height = (-BIPED["hip_z"] + (BIPED["thigh"] + BIPED["shank"]) * math.cos(k / 2)
              + BIPED["ankle_height"])
    return q, height


def build_biped():
    # Place the torso's CoM so that the whole-body CoM is above the sole centres in the stance.
    q, height = biped_stance()
    links, joints, _ = biped_model(0.0)
    poses = forward_kinematics(links, joints, "pelvis", q, (0, 0, height))
    mass, com = centre_of_mass(links, poses)
    torso_x = round(-com[0] * mass / 13.0 / 0.005) * 0.005
    links, joints, items = biped_model(torso_x)
    poses = forward_kinematics(links, joints, "pelvis", q, (0, 0, height))
    mass, com = centre_of_mass(links, poses)
    header = [
        "walk biped: 12-DoF humanoid lower body with torso.",
        "Legs in document order: right (r_*) then left (l_*); per leg hip yaw (z), hip roll (x),",
        "hip pitch (y), knee (y), ankle pitch (y), ankle roll (x). Hip axes meet at one point,",
        "ankle axes meet at one point. Zero configuration: legs straight down, soles flat.",
        "Positive pitch/knee angles rotate about +y: knee > 0 bends the knee forward.",
        "Total mass %.3f kg; nominal stance (knee %.2f rad, hip and ankle pitch -knee/2):"
        % (mass, BIPED["nominal_knee"]),
        "pelvis origin %.4f m above the soles, CoM %.4f m above the soles." % (height, com[2]),
    ]
    return write_urdf("walk_biped", header, items), mass, com, height


# --------------------------------------------------------------------------------------------
# The quadruped: mini-cheetah class, 12 DoF
# --------------------------------------------------------------------------------------------

QUAD = dict(
    abad_x=0.19,     # ab/ad joints at (+-0.19, +-0.049, 0) in the body frame [m]
    abad_y=0.049,
    abad_link=0.062,  # ab/ad axis to the hip/thigh plane, lateral, outward [m]
    thigh=0.209,     # hip axis to knee axis [m]
    shank=0.195,     # knee axis to foot-sphere centre [m]
    foot_radius=0.02,
    base_height=0.30,  # nominal body height above the ground [m], see walk::robots
)

QUAD_JOINTS = [
    ("abad", (1, 0, 0), (-0.8, 0.8), 18.0, 40.0),
    ("hip", (0, 1, 0), (-1.6, 2.6), 18.0, 40.0),
    ("knee", (0, 1, 0), (-2.6, 0.0), 24.0, 26.0),
]


def quadruped_model():
    d = QUAD
    links, joints, items = [], [], []
    body = Link("body", [Box((0.38, 0.098, 0.10), 3.3)], "base link (trunk)")
    links.append(body)
    items.append(body)
    for leg, sx, sy in (("FR", 1, -1), ("FL", 1, 1), ("HR", -1, -1), ("HL", -1, 1)):
        items.append("%s leg" % leg)
        leg_links = [
            Link(leg + "_abad_link", [Cylinder(0.048, 0.04, "y", 0.6, (0, sy * 0.02, 0))],
                 "carries the hip motor"),
            Link(leg + "_thigh", [Cylinder(0.045, 0.04, "y", 0.45),
                                  Box((0.025, 0.03, 0.14), 0.25, (0, 0, -0.115))],
                 "carries the knee motor (coaxial with the hip)"),
            Link(leg + "_shank", [Cylinder(0.01, 0.17, "z", 0.095, (0, 0, -0.10))]),
        ]
        origins = [(sx * d["abad_x"], sy * d["abad_y"], 0), (0, sy * d["abad_link"], 0),
                   (0, 0, -d["thigh"])]
        parent = "body"
        for (name, axis, (lo, hi), effort, velocity), link, xyz in zip(QUAD_JOINTS, leg_links,
                                                                       origins):
            joint = Joint(leg + "_" + name, "revolute", parent, link.name, xyz, axis, lo, hi,
                          effort, velocity)
            joints.append(joint)
            links.append(link)
            items += [joint, link]
            parent = link.name
        foot = Link(leg + "_foot", [Sphere(d["foot_radius"], 0.03)],
                    "spherical foot; frame at the sphere centre")
        joint = Joint(leg + "_foot_joint", "fixed", parent, foot.name, (0, 0, -d["shank"]))
        joints.append(joint)
        links.append(foot)
        items += [joint, foot]
    items.append("IMU (fixed to the body)")
    imu = Link("imu", [Box((0.02, 0.02, 0.01), 0.01)], "IMU; frame coincides with the body frame")
    joint = Joint("imu_joint", "fixed", "body", "imu", (0, 0, 0))
    joints.append(joint)
    links.append(imu)
    items += [joint, imu]
    return links, joints, items


def quadruped_stance():
    # Foot sphere centre under the hip axis, foot_radius above the ground, abad = 0.
    a, b = QUAD["thigh"], QUAD["shank"]
    h = QUAD["base_height"] - QUAD["foot_radius"]
    knee = -math.acos((h * h - a * a - b * b) / (2 * a * b))
    hip = math.acos((a * a + h * h - b * b) / (2 * a * h))
    q = {}
    for leg in ("FR", "FL", "HR", "HL"):
        q[leg + "_hip"] = hip
        q[leg + "_knee"] = knee
    return q, QUAD["base_height"]


def build_quadruped():
    links, joints, items = quadruped_model()
    q, height = quadruped_stance()
    poses = forward_kinematics(links, joints, "body", q, (0, 0, height))
    mass, com = centre_of_mass(links, poses)
    header = [
        "walk quadruped: mini-cheetah class, 12 DoF.",
        "Legs in document order FR, FL, HR, HL (F front, H hind, R right y<0, L left y>0);",
        "per leg ab/ad (axis x), hip (axis y), knee (axis y). Zero configuration: legs straight",
        "down. Knees bend backward: hip > 0, knee < 0 in the stance.",
        "Total mass %.3f kg; nominal stance (hip %.4f rad, knee %.4f rad): body origin %.3f m,"
        % (mass, q["FR_hip"], q["FR_knee"], height),
        "CoM %.4f m above the ground." % com[2],
    ]
    return write_urdf("walk_quadruped", header, items), mass, com, height


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--check", action="store_true",
                        help="compare with the files on disk instead of writing them")
    args = parser.parse_args()
    biped, bm, bcom, bh = build_biped()
    quad, qm, qcom, qh = build_quadruped()
    status = 0
    for name, text in (("biped.urdf", biped), ("quadruped.urdf", quad)):
        path = os.path.join(HERE, name)
        if args.check:
            with open(path) as f:
                if f.read() != text:
                    print("%s differs from the generator's output" % path)
                    status = 1
        else:
            with open(path, "w") as f:
                f.write(text)
            print("wrote", path)
    print("biped: mass %.4f kg, pelvis height %.4f m, CoM (%.4f, %.4f, %.4f) m" % (
        bm, bh, bcom[0], bcom[1], bcom[2]))
    print("quadruped: mass %.4f kg, body height %.4f m, CoM (%.4f, %.4f, %.4f) m" % (
        qm, qh, qcom[0], qcom[1], qcom[2]))
    return status


if __name__ == "__main__":
    sys.exit(main())
