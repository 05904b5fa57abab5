#!/usr/bin/env python3
"""Generates the Attaché robot: resources/robot/attache_arm.urdf and meshes/*.obj.

A 7-DOF arm with the link lengths, joint layout, limits and speeds of a KUKA LBR iiwa 7 R800,
a two-finger parallel gripper held open, on a mobile base. Every link's collision mesh is one
or more convex hulls of sampled profile points (closed, outward oriented, welded), about 2400
triangles in total like the paper's robot. Standard library only; the generated files are
committed, so building never needs this script.

    python3 resources/robot/generate_robot.py            # rewrite the URDF and meshes
    python3 resources/robot/generate_robot.py --check    # fail if the committed files differ
"""

import argparse
import math
import os
import sys

HERE = os.path.dirname(os.path.abspath(__file__))

# --- Dimensions [m] ---------------------------------------------------------------------------
# LBR iiwa 7 R800: base flange -> J2 0.34, J2 -> J4 0.40, J4 -> J6 0.40, J6 -> flange 0.126.
IIWA_J1_Z = 0.150  # base flange -> J1 (J1 + 0.190 = 0.340 to the shoulder J2)
IIWA_J2_Z = 0.190
IIWA_J3_Z = 0.210
IIWA_J4_Z = 0.190
IIWA_J5_Z = 0.210
IIWA_J6_Z = 0.190
IIWA_J7_Z = 0.081
IIWA_FLANGE_Z = 0.045  # J7 -> flange (0.081 + 0.045 = 0.126)

BASE_SIZE_X = 0.60
BASE_SIZE_Y = 0.60
BASE_TOP_Z = 0.40
BASE_GROUND_CLEARANCE = 0.02  # keeps the body off a floor with a 1 cm safety distance
BASE_CORNER_RADIUS = 0.06
PEDESTAL_RADIUS = 0.10
PEDESTAL_HEIGHT = 0.06  # arm base flange at 0.46 m, shoulder (J2) at 0.80 m
ARM_MOUNT_X = 0.20  # near the front edge (x = +0.30) so tables in front and at the sides are in reach

GRIPPER_ADAPTER_RADIUS = 0.040
GRIPPER_BODY_X = 0.080
GRIPPER_BODY_Y = 0.150
GRIPPER_BODY_Z0 = 0.012
GRIPPER_BODY_Z1 = 0.075
GRIPPER_OPENING = 0.090  # between the finger pads: 6-8 cm objects with clearance
FINGER_THICKNESS = 0.015
FINGER_WIDTH = 0.024
FINGER_LENGTH = 0.070
TOOL_BACK_FROM_TIP = 0.020  # tool0 sits between the pads, 2 cm behind the fingertips

# Tessellation: chosen so the whole robot has about 2400 collision triangles like the paper's.
ARM_RING_SEGMENTS = 28  # rings around the z-joints' columns
HOUSING_SEGMENTS = 26  # rings around the y-joints' housings
# Both links at a y-joint carry the same housing (the collision meshes must each cover it), so the
# two coincide and z-fight on screen. The display meshes of the links that end in a housing
# (joint_2, 4, 6) have it this much smaller, so the next link's housing shows; collision is unchanged.
VISUAL_HOUSING_INSET = 0.002
BASE_CORNER_SEGMENTS = 8

DEG = math.pi / 180.0
# name, axis, limit [deg], velocity [deg/s], effort [Nm] (iiwa 7 R800 data sheet)
ARM_JOINTS = [
    ("joint_1", (0, 0, 1), 170, 98, 176),
    ("joint_2", (0, 1, 0), 120, 98, 176),
    ("joint_3", (0, 0, 1), 170, 100, 110),
    ("joint_4", (0, -1, 0), 120, 130, 110),
    ("joint_5", (0, 0, 1), 170, 140, 110),
    ("joint_6", (0, 1, 0), 120, 180, 40),
    ("joint_7", (0, 0, 1), 175, 180, 40),
]
ARM_JOINT_Z = [IIWA_J1_Z, IIWA_J2_Z, IIWA_J3_Z, IIWA_J4_Z, IIWA_J5_Z, IIWA_J6_Z, IIWA_J7_Z]

COLOURS = {
    "base_grey": (0.30, 0.33, 0.38, 1.0),
    "iiwa_dark": (0.22, 0.22, 0.24, 1.0),
    "iiwa_orange": (1.00, 0.42, 0.05, 1.0),
    "iiwa_grey": (0.78, 0.78, 0.80, 1.0),
    "gripper_black": (0.10, 0.10, 0.11, 1.0),
    "finger_steel": (0.62, 0.66, 0.70, 1.0),
}

# --- Convex hull -----------------------------------------------------------------------------


def sub(a, b):
    return (a[0] - b[0], a[1] - b[1], a[2] - b[2])


def cross(a, b):
    return (a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0])


def dot(a, b):
    return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]


def convex_hull(points, eps=1e-9):
    """Incremental 3-D hull. Returns (vertices, triangles) with outward counter-clockwise faces."""
    pts = [tuple(p) for p in points]
    n = len(pts)
    # Initial tetrahedron from four affinely independent points.
    i0 = 0
    i1 = max(range(n), key=lambda i: dot(sub(pts[i], pts[i0]), sub(pts[i], pts[i0])))
    d01 = sub(pts[i1], pts[i0])
    i2 = max(range(n), key=lambda i: dot(cross(d01, sub(pts[i], pts[i0])),
                                          cross(d01, sub(pts[i], pts[i0]))))
    nrm = cross(d01, sub(pts[i2], pts[i0]))
    i3 = max(range(n), key=lambda i: abs(dot(nrm, sub(pts[i], pts[i0]))))
    if abs(dot(nrm, sub(pts[i3], pts[i0]))) < eps:
        raise ValueError("degenerate point set")

    faces = []

    def add_face(a, b, c):
        normal = cross(sub(pts[b], pts[a]), sub(pts[c], pts[a]))
        faces.append((a, b, c, normal, dot(normal, pts[a])))

    tet = [i0, i1, i2, i3]
    centroid = tuple(sum(pts[i][k] for i in tet) / 4.0 for k in range(3))
    for a, b, c in [(i0, i1, i2), (i0, i1, i3), (i0, i2, i3), (i1, i2, i3)]:
        normal = cross(sub(pts[b], pts[a]), sub(pts[c], pts[a]))
        if dot(normal, sub(centroid, pts[a])) > 0:
            b, c = c, b
        add_face(a, b, c)

    for p in range(n):
        if p in tet:
            continue
        P = pts[p]
        visible = []
        for f in faces:
            scale = math.sqrt(dot(f[3], f[3]))
            if dot(f[3], P) - f[4] > eps * scale:
                visible.append(f)
        if not visible:
            continue
        edges = set()
        for a, b, c, _, _ in visible:
            edges.update([(a, b), (b, c), (c, a)])
        horizon = [(a, b) for (a, b) in edges if (b, a) not in edges]
        vis_ids = set(id(f) for f in visible)
        faces = [f for f in faces if id(f) not in vis_ids]
        for a, b in horizon:
            add_face(a, b, p)

    used = sorted(set(i for f in faces for i in f[:3]))
    remap = {old: new for new, old in enumerate(used)}
    vertices = [pts[i] for i in used]
    triangles = [(remap[a], remap[b], remap[c]) for a, b, c, _, _ in faces]
    triangles.sort(key=lambda t: (min(t), t))
    return vertices, triangles


class Mesh:
    """A union of closed convex shells."""

    def __init__(self):
        self.vertices = []
        self.triangles = []

    def add_hull(self, points):
        v, t = convex_hull(points)
        base = len(self.vertices)
        self.vertices.extend(v)
        self.triangles.extend((a + base, b + base, c + base) for a, b, c in t)
        return self

    def volume(self):
        return sum(dot(self.vertices[a], cross(self.vertices[b], self.vertices[c]))
                   for a, b, c in self.triangles) / 6.0

    def obj_text(self, name):
        lines = ["# Generated by resources/robot/generate_robot.py - do not edit.",
                 "# %s: %d vertices, %d triangles, link frame, metres" %
                 (name, len(self.vertices), len(self.triangles)), "o %s" % name]
        for v in self.vertices:
            lines.append("v %s %s %s" % tuple(fmt(x) for x in v))
        for a, b, c in self.triangles:
            lines.append("f %d %d %d" % (a + 1, b + 1, c + 1))
        return "\n".join(lines) + "\n"


def fmt(x):
    s = "%.6f" % x
    return "0.000000" if s == "-0.000000" else s


# --- Profile point generators ----------------------------------------------------------------


def ring_z(r, z, n, cx=0.0, cy=0.0, phase=0.0):
    return [(cx + r * math.cos(phase + 2 * math.pi * i / n),
             cy + r * math.sin(phase + 2 * math.pi * i / n), z) for i in range(n)]


def ring_y(r, y, n, cz=0.0, cx=0.0):
    """Ring around an axis parallel to y through (cx, *, cz)."""
    return [(cx + r * math.cos(2 * math.pi * i / n), y, cz + r * math.sin(2 * math.pi * i / n))
            for i in range(n)]


def housing_y(r, half_width, bevel, cz, n):
    """Joint housing: a bevelled cylinder around an axis parallel to y at height cz."""
    pts = []
    for y, rr in [(-half_width, r - bevel), (-half_width + bevel, r),
                  (half_width - bevel, r), (half_width, r - bevel)]:
        pts += ring_y(rr, y, n, cz)
    return pts


def rounded_box(x0, x1, y0, y1, z0, z1, corner, bevel, n_corner):
    """Box with vertical edges rounded by `corner` and top/bottom edges bevelled by `bevel`."""
    pts = []
    centres = [(x1 - corner, y1 - corner, 0.0), (x0 + corner, y1 - corner, 0.5 * math.pi),
               (x0 + corner, y0 + corner, math.pi), (x1 - corner, y0 + corner, 1.5 * math.pi)]
    for z, inset in [(z0, bevel), (z0 + bevel, 0.0), (z1 - bevel, 0.0), (z1, bevel)]:
        for cx, cy, a0 in centres:
            for k in range(n_corner):
                a = a0 + 0.5 * math.pi * k / (n_corner - 1)
                r = corner - inset
                pts.append((cx + r * math.cos(a), cy + r * math.sin(a), z))
    return pts


# --- Links -----------------------------------------------------------------------------------


def base_mesh():
    m = Mesh()
    hx, hy = BASE_SIZE_X / 2, BASE_SIZE_Y / 2
    m.add_hull(rounded_box(-hx, hx, -hy, hy, BASE_GROUND_CLEARANCE, BASE_TOP_Z,
                           BASE_CORNER_RADIUS, 0.015, BASE_CORNER_SEGMENTS))
    # Pedestal the arm stands on; it dips into the body so the two shells overlap.
    ped = []
    for r, z in [(PEDESTAL_RADIUS, BASE_TOP_Z - 0.01), (PEDESTAL_RADIUS, BASE_TOP_Z + PEDESTAL_HEIGHT)]:
        ped += ring_z(r, z, ARM_RING_SEGMENTS, cx=ARM_MOUNT_X)
    m.add_hull(ped)
    return m


def link0_mesh():
    pts = []
    for r, z in [(0.100, 0.0), (0.105, 0.008), (0.105, 0.030), (0.090, 0.045), (0.080, 0.120),
                 (0.072, IIWA_J1_Z)]:
        pts += ring_z(r, z, ARM_RING_SEGMENTS)
    return Mesh().add_hull(pts)


def column_and_housing(r_col, z_col, housing_r, housing_half, housing_z, n_col=ARM_RING_SEGMENTS,
                       n_h=HOUSING_SEGMENTS):
    """Cylindrical segment from a z-joint plus the housing of the next y-joint (or the reverse)."""
    pts = []
    for r, z in zip(r_col, z_col):
        pts += ring_z(r, z, n_col)
    pts += housing_y(housing_r, housing_half, 0.012, housing_z, n_h)
    return Mesh().add_hull(pts)


def link1_mesh(inset=0.0):  # J1 (z) at 0 -> housing of J2 (y) at 0.19
    return column_and_housing([0.068, 0.070], [0.004, 0.090], 0.068 - inset, 0.075 - inset,
                              IIWA_J2_Z)


def link2_mesh():  # housing of J2 at 0 -> column up to J3 at 0.21
    return column_and_housing([0.066, 0.064], [0.120, IIWA_J3_Z - 0.004], 0.068, 0.075, 0.0)


def link3_mesh(inset=0.0):  # J3 at 0 -> housing of J4 at 0.19
    return column_and_housing([0.064, 0.066], [0.004, 0.090], 0.066 - inset, 0.072 - inset,
                              IIWA_J4_Z)


def link4_mesh():  # housing of J4 at 0 -> column up to J5 at 0.21
    return column_and_housing([0.064, 0.062], [0.120, IIWA_J5_Z - 0.004], 0.066, 0.072, 0.0)


def link5_mesh(inset=0.0):  # J5 at 0 -> housing of J6 at 0.19 (flatter wrist link)
    return column_and_housing([0.062, 0.060], [0.004, 0.090], 0.062 - inset, 0.066 - inset,
                              IIWA_J6_Z)


def link6_mesh():  # housing of J6 at 0 -> J7 at 0.081
    pts = housing_y(0.062, 0.066, 0.012, 0.0, HOUSING_SEGMENTS)
    for r, z in [(0.056, 0.055), (0.052, IIWA_J7_Z - 0.003)]:
        pts += ring_z(r, z, ARM_RING_SEGMENTS)
    return Mesh().add_hull(pts)


def link7_mesh():  # J7 at 0 -> tool flange at 0.045
    pts = []
    for r, z in [(0.050, 0.002), (0.050, 0.025), (0.045, 0.038), (0.040, IIWA_FLANGE_Z)]:
        pts += ring_z(r, z, ARM_RING_SEGMENTS)
    return Mesh().add_hull(pts)


def gripper_base_mesh():
    pts = (ring_z(GRIPPER_ADAPTER_RADIUS, 0.0, ARM_RING_SEGMENTS) +
           ring_z(GRIPPER_ADAPTER_RADIUS, GRIPPER_BODY_Z0, ARM_RING_SEGMENTS))
    hx, hy = GRIPPER_BODY_X / 2, GRIPPER_BODY_Y / 2
    pts += rounded_box(-hx, hx, -hy, hy, GRIPPER_BODY_Z0, GRIPPER_BODY_Z1, 0.012, 0.006, 5)
    return Mesh().add_hull(pts)


def finger_mesh():
    """Finger in its own frame: pad face at y = 0 facing -y, extending +y and +z."""
    hx = FINGER_WIDTH / 2
    t = FINGER_THICKNESS
    pts = []
    # Slight taper to the tip so the outside edge of the fingertip is chamfered.
    for z, x_half, y_out in [(-0.004, hx, t), (FINGER_LENGTH - 0.012, hx, t),
                             (FINGER_LENGTH, hx - 0.003, t - 0.006)]:
        for x in (-x_half, x_half):
            for y in (0.0, y_out):
                pts.append((x, y, z))
    return Mesh().add_hull(pts)


# --- URDF ------------------------------------------------------------------------------------


def xyz(v):
    return " ".join(fmt(x) for x in v)


def inertial(mass, radius, length):
    """Solid-cylinder inertia about the link origin's axes (rough, for simulators)."""
    ixx = mass * (3 * radius * radius + length * length) / 12.0
    izz = mass * radius * radius / 2.0
    return ('    <inertial>\n      <origin xyz="0 0 %s"/>\n      <mass value="%s"/>\n'
            '      <inertia ixx="%s" ixy="0" ixz="0" iyy="%s" iyz="0" izz="%s"/>\n'
            '    </inertial>\n') % (fmt(length / 2), fmt(mass), fmt(ixx), fmt(ixx), fmt(izz))


def link_xml(name, mesh_file, colour, mass=None, radius=0.05, length=0.1, visual_file=None):
    s = '  <link name="%s">\n' % name
    if mesh_file:
        s += ('    <visual>\n      <geometry><mesh filename="meshes/%s"/></geometry>\n'
              '      <material name="%s"/>\n    </visual>\n'
              '    <collision>\n      <geometry><mesh filename="meshes/%s"/></geometry>\n'
              '    </collision>\n') % (visual_file or mesh_file, colour, mesh_file)
    if mass:
        s += inertial(mass, radius, length)
    return s + "  </link>\n"


def fixed_joint_xml(name, parent, child, origin, rpy=(0, 0, 0)):
    return ('  <joint name="%s" type="fixed">\n    <parent link="%s"/>\n    <child link="%s"/>\n'
            '    <origin xyz="%s" rpy="%s"/>\n  </joint>\n') % (name, parent, child, xyz(origin),
                                                           xyz(rpy))


def revolute_joint_xml(name, parent, child, z, axis, limit_deg, vel_deg, effort):
    return ('  <joint name="%s" type="revolute">\n    <parent link="%s"/>\n    <child link="%s"/>\n'
            '    <origin xyz="0 0 %s" rpy="0 0 0"/>\n    <axis xyz="%s"/>\n'
            '    <limit lower="%s" upper="%s" velocity="%s" effort="%s"/>\n  </joint>\n') % (
                name, parent, child, fmt(z), xyz(axis), fmt(-limit_deg * DEG),
                fmt(limit_deg * DEG), fmt(vel_deg * DEG), fmt(effort))


def build():
    meshes = {
        "base_link.obj": base_mesh(),
        "link_0.obj": link0_mesh(),
        "link_1.obj": link1_mesh(),
        "link_2.obj": link2_mesh(),
        "link_3.obj": link3_mesh(),
        "link_4.obj": link4_mesh(),
        "link_5.obj": link5_mesh(),
        "link_6.obj": link6_mesh(),
        "link_7.obj": link7_mesh(),
        "gripper_base.obj": gripper_base_mesh(),
        "gripper_finger.obj": finger_mesh(),
    }
    # Display only (see VISUAL_HOUSING_INSET); not counted with the collision triangles.
    visual_meshes = {
        "visual/link_1.obj": link1_mesh(VISUAL_HOUSING_INSET),
        "visual/link_3.obj": link3_mesh(VISUAL_HOUSING_INSET),
        "visual/link_5.obj": link5_mesh(VISUAL_HOUSING_INSET),
    }

    u = ['<?xml version="1.0"?>\n',
         "<!-- Generated by resources/robot/generate_robot.py - do not edit; rerun the script. -->\n",
         "<!-- 7-DOF arm with KUKA LBR iiwa 7 R800 kinematics and limits, parallel gripper held\n"
         "     open at %.0f mm, on a %.2f x %.2f x %.2f m mobile base. Shoulder (joint_2) at\n"
         "     %.3f m. Frames: every link frame sits on the joint that moves it; z up at q = 0,\n"
         "     x forward. tool0: between the fingertips, z pointing out of the gripper. -->\n" %
         (GRIPPER_OPENING * 1000, BASE_SIZE_X, BASE_SIZE_Y, BASE_TOP_Z,
          BASE_TOP_Z + PEDESTAL_HEIGHT + IIWA_J1_Z + IIWA_J2_Z),
         '<robot name="attache_arm">\n']
    for name, rgba in COLOURS.items():
        u.append('  <material name="%s"><color rgba="%s"/></material>\n' % (name, xyz(rgba)))

    u.append(link_xml("base_link", "base_link.obj", "base_grey", 60.0, 0.3, BASE_TOP_Z))
    u.append(link_xml("link_0", "link_0.obj", "iiwa_dark", 3.4, 0.1, IIWA_J1_Z))
    masses = [3.4, 3.4, 2.8, 2.7, 1.7, 1.8, 0.3]
    colours = ["iiwa_orange", "iiwa_grey", "iiwa_orange", "iiwa_grey", "iiwa_orange",
               "iiwa_grey", "iiwa_dark"]
    for i in range(7):
        visual = "visual/link_%d.obj" % (i + 1)
        u.append(link_xml("link_%d" % (i + 1), "link_%d.obj" % (i + 1), colours[i], masses[i],
                          0.065, 0.2, visual if visual in visual_meshes else None))
    u.append(link_xml("gripper_base", "gripper_base.obj", "gripper_black", 0.6, 0.05, 0.07))
    u.append(link_xml("gripper_finger_left", "gripper_finger.obj", "finger_steel", 0.05, 0.01,
                      FINGER_LENGTH))
    u.append(link_xml("gripper_finger_right", "gripper_finger.obj", "finger_steel", 0.05, 0.01,
                      FINGER_LENGTH))
    u.append('  <link name="tool0"/>\n')

    u.append(fixed_joint_xml("base_to_arm", "base_link", "link_0",
                             (ARM_MOUNT_X, 0, BASE_TOP_Z + PEDESTAL_HEIGHT)))
    parent = "link_0"
    for i, (name, axis, lim, vel, eff) in enumerate(ARM_JOINTS):
        child = "link_%d" % (i + 1)
        u.append(revolute_joint_xml(name, parent, child, ARM_JOINT_Z[i], axis, lim, vel, eff))
        parent = child
    u.append(fixed_joint_xml("flange", "link_7", "gripper_base", (0, 0, IIWA_FLANGE_Z)))
    # Fingers held open: pads at +-opening/2; the right finger is the left one turned about z.
    u.append(fixed_joint_xml("finger_left_joint", "gripper_base", "gripper_finger_left",
                             (0, GRIPPER_OPENING / 2, GRIPPER_BODY_Z1)))
    u.append(fixed_joint_xml("finger_right_joint", "gripper_base", "gripper_finger_right",
                             (0, -GRIPPER_OPENING / 2, GRIPPER_BODY_Z1), (0, 0, math.pi)))
    u.append(fixed_joint_xml("tool0_joint", "gripper_base", "tool0",
                             (0, 0, GRIPPER_BODY_Z1 + FINGER_LENGTH - TOOL_BACK_FROM_TIP)))
    u.append("</robot>\n")

    files = {"attache_arm.urdf": "".join(u)}
    for fname, mesh in list(meshes.items()) + list(visual_meshes.items()):
        files[os.path.join("meshes", fname)] = mesh.obj_text(
            os.path.splitext(os.path.basename(fname))[0])
    return files, meshes


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--check", action="store_true",
                        help="compare with the files on disk instead of writing them")
    parser.add_argument("--out", default=HERE, help="output folder (default: beside this script)")
    args = parser.parse_args()
    files, meshes = build()

    total = 0
    uses = {"gripper_finger.obj": 2}
    for fname, mesh in meshes.items():
        count = len(mesh.triangles) * uses.get(fname, 1)
        total += count
        print("%-20s %5d triangles%s  volume %.4f m^3" %
              (fname, len(mesh.triangles), " x2" if fname in uses else "   ", mesh.volume()))
    print("%-20s %5d triangles" % ("total", total))

    stale = []
    for rel, text in files.items():
        path = os.path.join(args.out, rel)
        if args.check:
            try:
                with open(path) as f:
                    if f.read() != text:
                        stale.append(rel)
            except OSError:
                stale.append(rel)
        else:
            os.makedirs(os.path.dirname(path), exist_ok=True)
            with open(path, "w") as f:
                f.write(text)
    if stale:
        print("out of date: " + ", ".join(stale), file=sys.stderr)
        return 1
    return 0


if __name__ == "__main__":
    sys.exit(main())
