#!/usr/bin/env python3
"""Generates the paper's two scenes: scenes/tables.yaml, scenes/dexterity.yaml,
scenes/dexterity_board.yaml and the meshes they use under scenes/meshes/.

Every dimension is a named parameter below. They are assumed values: the paper gives only the
cube size (60 cm), the hole diameter (15 cm), the small cubes (about 8 cm) and the triangle
counts (robot 2400, tables scene 2500, dexterity scene 8000), and the NIST drawings are not
public. docs/scenes.md explains each choice.

The parameters are written into each scene's `parameters:` block, and the scene entries refer
to them by name, so most dimensions can also be changed in the YAML directly. Parameters marked
"baked" shape a mesh file; change those here and re-run:

    python3 scenes/generate_scenes.py            # rewrite the scenes and meshes
    python3 scenes/generate_scenes.py --check    # fail if the committed files differ

Standard library only; the outputs are committed, so building never needs this script.
"""

import argparse
import math
import os
import sys

HERE = os.path.dirname(os.path.abspath(__file__))
MESH_DIR = "meshes"

# Parameters: (name, value or expression over earlier names, comment, baked?). Expressions use
# the scene-file syntax (docs/formats.md); the ones evaluated here are also valid Python.
COMMON = [
    ("gripper_opening", "0.09", "between the pads of the (fixed open) gripper in resources/robot",
     False),
    ("grasp_clearance", "0.01", "kept between each pad and the object (the safety distance)",
     False),
    ("grasp_max_width", "gripper_opening - 2 * grasp_clearance",
     "widest object side the fingers may close across", False),
    ("grasp_top_depth", "0.03",
     "top grasps: tool point below the top (fingertips 2 cm deeper, palm 2 cm above)", False),
    ("grasp_side_depth", "0.03",
     "side grasps of deep objects: tool point inside the near face (palm stays 2 cm off)", False),
    ("grasp_approach", "0.08", "pre-grasp / retreat distance along the approach", False),
    ("safety_distance", "0.01", "clearance every valid configuration keeps", False),
    ("floor_size", "4.0", "square floor slab under everything; its top is z = 0", False),
    ("floor_thickness", "0.02", "", False),
]

TABLES = COMMON + [
    ("table_height", "0.72", "floor to table top", False),
    ("table_top_thickness", "0.03", "", False),
    ("table_leg_radius", "0.025", "", False),
    ("table_leg_segments", "24", "tessellation, chosen for about 2500 environment triangles",
     False),
    ("table_leg_inset", "0.06", "leg axis to the table's edges", False),
    ("front_table_gap", "0.46",
     "base centre to the front table's near edge (the base ends at x = 0.30)", False),
    ("front_table_depth", "0.45", "along x", False),
    ("front_table_width", "0.60", "along y; fits between the side tables", False),
    ("side_table_gap", "0.31",
     "base centre to the near edge of the left/right tables (the base ends at y = 0.30)", False),
    ("side_table_depth", "0.40", "away from the robot (along y)", False),
    ("side_table_width", "0.60", "along x", False),
    ("side_table_x", "0.20", "centre of the side tables along x (the arm stands at x = 0.20)",
     False),
    ("front_table_x", "front_table_gap + front_table_depth / 2", "derived", False),
    ("side_table_y", "side_table_gap + side_table_depth / 2", "derived", False),
    ("place_near_row", "0.09", "near row of places, from a table's near edge", False),
    ("place_far_row", "0.22", "far row of places, from a table's near edge", False),
    ("front_place_spread", "0.15", "places either side of the front table's centre line", False),
    ("side_place_spread", "0.13", "places either side of a side table's centre line", False),
    ("box_width", "0.06", "red/blue/green/yellow boxes: square footprint", False),
    ("box_height", "0.12", "", False),
    ("cereal_depth", "0.15", "cereal boxes: wide side, along the table edge (y of the place)", False),
    ("cereal_width", "0.06", "cereal boxes: thin side (x of the place), the fingers close across it", False),
    ("cereal_height", "0.20", "low enough for top grasps at every place", False),
    ("bottle_radius", "0.033", "body radius", True),
    ("bottle_height", "0.20", "a 0.5 l bottle; low enough for top grasps at every place", True),
    ("bottle_neck_radius", "0.0145", "", True),
    ("bottle_segments", "24", "tessellation around", True),
    ("bottle_grasp_height", "0.10",
     "for side grasps around the body (the bundled grasp sets use top grasps only)", False),
]

DEXTERITY = COMMON + [
    ("cube_size", "0.60", "outer edge of the apparatus cubes (paper: 60 cm)", True),
    ("cube_wall", "0.018", "wall thickness (18 mm plywood)", True),
    ("hole_diameter", "0.15", "one hole through the middle of every side (paper: 15 cm)", True),
    ("hole_segments", "80",
     "polygon approximating each hole; chosen for about 8000 environment triangles", True),
    ("small_cube", "0.07",
     "movable cubes (paper: about 8 cm; 7 cm leaves 1 cm per side in the 9 cm gripper)", False),
    ("frame_bar", "0.04", "square steel section of the rear compartment's frame", False),
    ("frame_clearance", "0.02", "gap between the rear cube and its frame's posts", False),
    ("rear_frame_height", "1.20",
     "rear frame: posts and top bars (the board hangs from them) 0.6 m above the cube", False),
    ("panel_thickness", "0.02", "the board", False),
    ("front_gap", "0.55",
     "base centre to the front cube's robot-facing side: its top hole (at the cube's centre) "
     "is 0.65 m from the arm's axis, within reach of a vertical top grasp", False),
    ("side_gap", "0.35",
     "base centre to the left/right cubes' robot-facing sides (the base ends at y = 0.30): their "
     "top holes are 0.65 m from the arm's axis", False),
    ("side_x", "0.20", "centre of the left/right compartments along x: on the arm's axis", False),
    ("rear_gap", "0.42", "base centre to the rear compartment's robot-facing side", False),
    ("top_place_inset", "0.08", "top places: from a cube's robot-facing edge", False),
    ("front_place_spread", "0.15", "front top places: either side of the cube's centre line",
     False),
    ("side_place_spread", "0.225",
     "left/right top places: in the robot-facing corners, 7.5 cm from the side edges", False),
    ("rear_place_spread", "0.10", "rear top places: either side of the cube's centre line", False),
    ("hole_drop_depth", "0.015",
     "a cube put into a top hole: its bottom this far below the rim, the fingertips still above "
     "it; released there it drops into the apparatus cube", False),
    ("side_grasp_height", "small_cube - 0.005",
     "rear cubes' side grasp: tool point 5 mm below the top, so the wrist passes 1.5 cm over "
     "the surface the cube stands on", False),
    ("side_grasp_approach", "0.15",
     "rear cubes' side grasp: pre-grasp and withdrawal distance, long enough to bring a rear "
     "cube out from under the board", False),
    ("rear_place_turn", "30*deg",
     "rear top places turned this far, so that side_0 reaches under the board diagonally from "
     "outside and withdraws without the wrist coming near the shoulder", False),
    ("staging_turn", "32.5*deg",
     "left/right top2: their x axis turned this far from the cube's outward direction towards "
     "the front, so that the side grasp puts a cube down there from behind and inside, with "
     "the wrist 0.44 m from the shoulder and off the top", False),
    ("rear_board_gap", "0.20",
     "board variant: opening between the rear cube's top and the board's lower edge", False),
    ("frame_half", "cube_size / 2 + frame_clearance + frame_bar / 2",
     "derived: frame post axes from the compartment centre", False),
    ("front_x", "front_gap + cube_size / 2", "derived: compartment centres", False),
    ("side_y", "side_gap + cube_size / 2", "derived", False),
    ("rear_x", "-(rear_gap + cube_size / 2)", "derived", False),
]


def evaluate(params):
    """Values of the parameters (Python evaluates the scene-file expressions used here)."""
    env = {"pi": math.pi, "deg": math.pi / 180, "sqrt": math.sqrt}
    for name, expr, _, _ in params:
        if expr is not None:
            env[name] = float(eval(expr, {"__builtins__": {}}, env))  # noqa: S307 - own strings
    return env


def fmt(x):
    s = "%.6f" % x
    s = s.rstrip("0").rstrip(".")
    return "0" if s in ("-0", "") else s


# --- meshes ------------------------------------------------------------------------------------

class Mesh:
    def __init__(self):
        self.v = []
        self.t = []

    def add(self, p):
        self.v.append(tuple(p))
        return len(self.v) - 1

    def tri(self, a, b, c):
        self.t.append((a, b, c))

    def check_closed(self, name):
        edges = {}
        for t in self.t:
            for k in range(3):
                e = (t[k], t[(k + 1) % 3])
                edges[e] = edges.get(e, 0) + 1
        for (a, b), n in edges.items():
            # Closed and consistently oriented: every directed edge once, its reverse once.
            if n != 1 or edges.get((b, a), 0) != 1:
                sys.exit("generate_scenes: %s is not a closed oriented mesh at edge %d-%d"
                         % (name, a, b))
        if self.volume() <= 0:
            sys.exit("generate_scenes: %s is oriented inwards" % name)

    def volume(self):
        vol = 0.0
        for a, b, c in self.t:
            (ax, ay, az), (bx, by, bz), (cx, cy, cz) = self.v[a], self.v[b], self.v[c]
            vol += (ax * (by * cz - bz * cy) - ay * (bx * cz - bz * cx) + az * (bx * cy - by * cx))
        return vol / 6.0

    def obj_text(self, name, comment):
        lines = ["# Generated by scenes/generate_scenes.py - do not edit.",
                 "# %s: %d vertices, %d triangles, metres; %s" % (name, len(self.v), len(self.t),
                                                                 comment),
                 "o %s" % name]
        lines += ["v %s %s %s" % tuple(fmt(c) for c in p) for p in self.v]
        lines += ["f %d %d %d" % (a + 1, b + 1, c + 1) for a, b, c in self.t]
        return "\n".join(lines) + "\n"


def lathe(profile, segments):
    """Solid of revolution about z from (r, z) pairs, bottom to top; r = 0 ends close it."""
    m = Mesh()
    rings = []
    for r, z in profile:
        if r == 0:
            rings.append([m.add((0, 0, z))])
        else:
            rings.append([m.add((r * math.cos(2 * math.pi * i / segments),
                                 r * math.sin(2 * math.pi * i / segments), z))
                          for i in range(segments)])
    for lo, hi in zip(rings, rings[1:]):
        for i in range(segments):
            j = (i + 1) % segments
            if len(lo) == 1:
                m.tri(lo[0], hi[j], hi[i])
            elif len(hi) == 1:
                m.tri(lo[i], lo[j], hi[0])
            else:
                m.tri(lo[i], lo[j], hi[j])
                m.tri(lo[i], hi[j], hi[i])
    return m


def bottle_mesh(p):
    """A PET bottle standing on its base centre (the movable-object origin)."""
    r, h, rn = p["bottle_radius"], p["bottle_height"], p["bottle_neck_radius"]
    profile = [(0, 0), (r - 0.003, 0), (r, 0.008), (r, 0.625 * h), (r - 0.003, 0.73 * h),
               (0.6 * r, 0.81 * h), (rn, 0.855 * h), (rn, 0.94 * h), (rn + 0.001, 0.945 * h),
               (rn + 0.001, h), (0, h)]
    return lathe(profile, int(p["bottle_segments"]))


def holed_square(m, corners, ring, outward):
    """Triangulates a square face minus a polygonal hole. corners: 4 vertex ids at 45, 135, 225
    and 315 degrees of the face's (u, v) frame; ring: n vertex ids at 360 i / n degrees, n % 4 == 0.
    outward: whether (u, v, normal) is right-handed for the solid's outside."""
    n = len(ring)
    q = n // 4

    def tri(a, b, c):
        if outward:
            m.tri(a, b, c)
        else:
            m.tri(a, c, b)

    for k in range(4):
        c = corners[k]
        for j in range(k * q, (k + 1) * q):  # fan from corner k over its quarter of the hole
            tri(c, ring[(j + 1) % n], ring[j])
        tri(c, corners[(k + 1) % 4], ring[((k + 1) * q) % n])


def holed_cube_mesh(p):
    """Hollow cube centred at the origin: walls of thickness `cube_wall`, and a polygonal hole
    through the middle of each of its six walls. One closed, outward-oriented mesh."""
    s, t = p["cube_size"] / 2, p["cube_wall"]
    r, n = p["hole_diameter"] / 2, int(p["hole_segments"])
    if n % 4:
        sys.exit("generate_scenes: hole_segments must be a multiple of 4")
    m = Mesh()
    # Six faces: outward normal axis, and (u, v) axes with u x v = normal.
    faces = [((1, 0, 0), (0, 1, 0), (0, 0, 1)), ((-1, 0, 0), (0, 0, 1), (0, 1, 0)),
             ((0, 1, 0), (0, 0, 1), (1, 0, 0)), ((0, -1, 0), (1, 0, 0), (0, 0, 1)),
             ((0, 0, 1), (1, 0, 0), (0, 1, 0)), ((0, 0, -1), (0, 1, 0), (1, 0, 0))]
    corner_ids = {}

    def corner(h, nrm, u, v, su, sv):
        key = (h, tuple(h * nrm[i] + h * su * u[i] + h * sv * v[i] for i in range(3)))
        if key not in corner_ids:
            corner_ids[key] = m.add(key[1])
        return corner_ids[key]

    for nrm, u, v in faces:
        rings = []
        for h, outward in ((s, True), (s - t, False)):
            cs = [corner(h, nrm, u, v, su, sv) for su, sv in ((1, 1), (-1, 1), (-1, -1), (1, -1))]
            ring = [m.add(tuple(h * nrm[i] + r * math.cos(2 * math.pi * j / n) * u[i] +
                                r * math.sin(2 * math.pi * j / n) * v[i] for i in range(3)))
                    for j in range(n)]
            holed_square(m, cs, ring, outward)
            rings.append(ring)
        outer, inner = rings
        for j in range(n):  # the tunnel through the wall, facing the hole's axis
            k = (j + 1) % n
            m.tri(outer[j], inner[k], inner[j])
            m.tri(outer[j], outer[k], inner[k])
    return m


# --- YAML --------------------------------------------------------------------------------------

def parameter_block(params, values):
    out = ["parameters:"]
    for name, expr, comment, baked in params:
        value = expr if expr is not None else fmt(values[name])
        note = "baked: edit scenes/generate_scenes.py" if baked else ""
        text = "; ".join(x for x in (comment, note) if x)
        out.append("  %-22s %s" % (name + ":", value) + ("  # " + text if text else ""))
    return "\n".join(out) + "\n"


def header(title, extra=""):
    return ("# %s\n# Generated by scenes/generate_scenes.py. Dimensions are named parameters "
            "(assumed values, see\n# docs/scenes.md); edit them here or in the generator, which "
            "also writes the meshes.\n%s" % (title, extra))


ROBOT = """robot:
  urdf: robot/attache_arm.urdf          # resolved against resources/ (docs/formats.md)
  base_pose: {xyz: [0, 0, 0], rpy: [0, 0, 0]}
  # Arm folded up over the base, clear of everything around it.
  initial_configuration: [0, -30*deg, 0, 90*deg, 0, -60*deg, 0]
"""

FLOOR = """  - name: floor
    geometry: {box: [floor_size, floor_size, floor_thickness]}
    pose: {xyz: [0, 0, -floor_thickness / 2]}
    color: [0.55, 0.55, 0.52, 1]
"""


def table_static(name, pose, prefix, color):
    d, w = prefix + "_depth", prefix + "_width"
    leg_len = "table_height - table_top_thickness"
    legs = []
    for sx, sy in ((1, 1), (-1, 1), (-1, -1), (1, -1)):
        legs.append("      - geometry: {cylinder: {radius: table_leg_radius, length: %s, "
                    "segments: table_leg_segments}}\n"
                    "        pose: {xyz: [%s(%s / 2 - table_leg_inset), %s(%s / 2 - table_leg_inset),"
                    " (%s) / 2]}\n" % (leg_len, "" if sx > 0 else "-", d, "" if sy > 0 else "-",
                                       w, leg_len))
    return ("  - name: %s\n    pose: %s\n    color: %s\n    parts:\n"
            "      - geometry: {box: [%s, %s, table_top_thickness]}\n"
            "        pose: {xyz: [0, 0, table_height - table_top_thickness / 2]}\n%s"
            % (name, pose, color, d, w, "".join(legs)))


def tables_yaml(values):
    tables = [("table1", "front_table", "{xyz: [front_table_x, 0, 0]}", "front"),
              ("table2", "side_table", "{xyz: [side_table_x, side_table_y, 0], rpy: [0, 0, pi/2]}",
               "side"),
              ("table3", "side_table",
               "{xyz: [side_table_x, -side_table_y, 0], rpy: [0, 0, -pi/2]}", "side")]
    wood = "[0.62, 0.45, 0.28, 1]"
    statics = FLOOR + "".join(table_static(n, pose, prefix, wood) for n, prefix, pose, _ in tables)
    # Places in each table's frame: x points away from the robot, rows from the near edge.
    places = []
    for name, prefix, _, kind in tables:
        spread = kind + "_place_spread"
        for i, (row, side) in enumerate((("place_near_row", ""), ("place_near_row", "-"),
                                         ("place_far_row", ""), ("place_far_row", "-"))):
            places.append("  - {name: %s_p%d, support: %s, xyz: [-%s_depth / 2 + %s, %s%s, "
                          "table_height]}\n" % (name, i + 1, name, prefix, row, side, spread))
    movables = """  - name: red_box
    place: table1_p1
    geometry: {box: [box_width, box_width, box_height]}
    color: [0.85, 0.12, 0.10, 1]
    grasps: [box]
  - name: blue_box
    place: table2_p2
    geometry: {box: [box_width, box_width, box_height]}
    color: [0.12, 0.25, 0.85, 1]
    grasps: [box]
  - name: green_box
    place: table3_p1
    geometry: {box: [box_width, box_width, box_height]}
    color: [0.10, 0.65, 0.20, 1]
    grasps: [box]
  - name: yellow_box
    place: table3_p4
    geometry: {box: [box_width, box_width, box_height]}
    color: [0.95, 0.80, 0.10, 1]
    grasps: [box]
  - name: bottle1
    place: table1_p2
    geometry: {mesh: meshes/bottle.obj}
    color: [0.55, 0.80, 0.90, 1]
    grasps: [bottle]
  - name: bottle2
    place: table2_p3
    geometry: {mesh: meshes/bottle.obj}
    color: [0.55, 0.80, 0.90, 1]
    grasps: [bottle]
  - name: bottle3
    place: table3_p3
    geometry: {mesh: meshes/bottle.obj}
    color: [0.40, 0.70, 0.45, 1]
    grasps: [bottle]
  - name: cereal1
    place: table1_p3
    geometry: {box: [cereal_width, cereal_depth, cereal_height]}
    color: [0.95, 0.60, 0.15, 1]
    grasps: [cereal]
  - name: cereal2
    place: table3_p2
    geometry: {box: [cereal_width, cereal_depth, cereal_height]}
    color: [0.80, 0.20, 0.50, 1]
    grasps: [cereal]
"""
    grasp_sets = """grasp_sets:
  # Top grasps only: in this layout they reach every object at every place, while side grasps
  # (horizontal, the wrist 25 cm behind the tool and level with the table top) found a
  # collision-free configuration at only 0-2 of 4 directions per place for boxes, 1-2 of 8 for
  # bottles (scene_reach_survey --matrix); each such grasp costs the planner failed geometric
  # calls in every state. Boxes: the fingers fit across either side.
  box:
    - {generate: top, count: 4, depth: grasp_top_depth, max_width: grasp_max_width,
       approach_distance: grasp_approach}
  # Bottles: from above by the neck.
  bottle:
    - {generate: top, count: 4, depth: grasp_top_depth, max_width: grasp_max_width,
       approach_distance: grasp_approach}
  # Cereal boxes: only across the thin side (max_width drops the other directions).
  cereal:
    - {generate: top, count: 4, depth: grasp_top_depth, max_width: grasp_max_width,
       approach_distance: grasp_approach}
"""
    return (header("Tables scene (paper, Sec. V and Fig. 4): the robot between three tables with "
                   "boxes, bottles and\n# cereal boxes on them, four places per table.") +
            "name: tables\n\n" + parameter_block(TABLES, values) + "\n" + ROBOT + "\n" +
            "options:\n  safety_distance: safety_distance\n"
            "  default_goal: \"(on red_box table2_p1)\"\n\n" +
            grasp_sets + "\nstatics:\n" + statics + "\nplaces:\n" + "".join(places) +
            "\nmovables:\n" + movables +
            "\ncameras:\n"
            "  - {name: overview, eye: [-1.6, -1.5, 2.1], target: [0.35, 0, 0.6], fov: 50}\n"
            "  - {name: top, eye: [0.25, 0, 3.4], target: [0.25, 0, 0.7], up: [1, 0, 0], "
            "fov: 50}\n"
            "  - {name: front, eye: [2.4, 0.4, 1.5], target: [0.3, 0, 0.7], fov: 45}\n")


def compartment_frame(height):
    """Posts at the four corners and bars along the top, in the compartment's frame (origin on
    the floor under the cube centres, x away from the robot)."""
    parts = []
    for sx, sy in ((1, 1), (-1, 1), (-1, -1), (1, -1)):
        parts.append("      - geometry: {box: [frame_bar, frame_bar, %s]}\n"
                     "        pose: {xyz: [%sframe_half, %sframe_half, %s / 2]}\n"
                     % (height, "" if sx > 0 else "-", "" if sy > 0 else "-", height))
    for axis, sign in (("x", ""), ("x", "-"), ("y", ""), ("y", "-")):
        size = ("[2 * frame_half + frame_bar, frame_bar, frame_bar]" if axis == "x"
                else "[frame_bar, 2 * frame_half + frame_bar, frame_bar]")
        xyz = ("[0, %sframe_half, %s - frame_bar / 2]" % (sign, height) if axis == "x"
               else "[%sframe_half, 0, %s - frame_bar / 2]" % (sign, height))
        parts.append("      - geometry: {box: %s}\n        pose: {xyz: %s}\n" % (size, xyz))
    return "".join(parts)


def dexterity_yaml(values):
    steel, wood = "[0.35, 0.37, 0.40, 1]", "[0.80, 0.68, 0.48, 1]"
    # (name, centre, yaw, sign): each compartment's frame has x away from the robot. `sign`
    # mirrors the top places so that top1 is where a cube starts and top2 the free one; on the
    # left and right cubes top2 is the corner facing the rear (see the places below).
    comps = [("front", "[front_x, 0, %s]", "0", "front_place_spread", 1),
             ("left", "[side_x, side_y, %s]", "pi/2", "side_place_spread", -1),
             ("right", "[side_x, -side_y, %s]", "-pi/2", "side_place_spread", 1),
             ("rear", "[rear_x, 0, %s]", "pi", "rear_place_spread", 1)]
    statics = [FLOOR]
    for name, xyz, yaw, _, _ in comps:
        statics.append("  - name: %s_lower\n    geometry: {mesh: meshes/dexterity_cube.obj}\n"
                       "    pose: {xyz: %s, rpy: [0, 0, %s]}\n    color: %s\n"
                       % (name, xyz % "cube_size / 2", yaw, wood))
        if name == "rear":
            # Only the rear compartment has a frame: its top bars carry the board
            # (dexterity_board.yaml). Frames around the front, left and right cubes would keep
            # them beyond the reach of a top grasp at their top holes.
            statics.append("  - name: %s_frame\n    pose: {xyz: %s, rpy: [0, 0, %s]}\n"
                           "    color: %s\n    parts:\n%s"
                           % (name, xyz % "0", yaw, steel, compartment_frame("rear_frame_height")))
    places = []
    for name, _, _, spread, sign in comps:
        for i, side in enumerate((1, -1)):
            y = ("" if side * sign > 0 else "-") + spread
            # The left/right top2 (the rear-facing corner) is the staging place for a rear cube
            # held from the side (with the board only side_0 reaches it): its x axis is turned
            # towards the front, so side_0 comes in diagonally past the corner, from behind and
            # from the robot's side, and the wrist stays off the top. In the left frame (yaw
            # pi/2) the front is -y, in the right one +y.
            rpy = ""
            if name in ("left", "right") and i == 1:
                rpy = ", rpy: [0, 0, %sstaging_turn]" % ("-" if name == "left" else "")
            if name == "rear":
                # The rear cubes stand turned so that side_0 comes from the outer side.
                rpy = ", rpy: [0, 0, %srear_place_turn]" % ("-" if side > 0 else "")
            places.append("  - {name: %s_top%d, support: %s_lower, xyz: [-cube_size / 2 + "
                          "top_place_inset, %s, cube_size / 2]%s}\n"
                          % (name, i + 1, name, y, rpy))
        if name != "rear":
            # Into the hole in the cube's top face: the put-down lowers the cube vertically
            # until its bottom is hole_drop_depth below the rim (a top grasp's fingertips stay
            # above it); released there, it drops into the apparatus cube.
            places.append("  - {name: %s_hole, support: %s_lower, xyz: [0, 0, cube_size / 2 - "
                          "hole_drop_depth]}\n" % (name, name))
    movables = []
    for cube, place, grasps in (("cube_front", "front_top1", "small_cube"),
                                ("cube_left", "left_top1", "small_cube"),
                                ("cube_right", "right_top1", "small_cube"),
                                ("cube_rear1", "rear_top1", "rear_cube"),
                                ("cube_rear2", "rear_top2", "rear_cube")):
        movables.append("  - {name: %s, place: %s, geometry: {box: [small_cube, small_cube, "
                        "small_cube]},\n     color: [0.90, 0.15, 0.12, 1], grasps: [%s]}\n"
                        % (cube, place, grasps))
    grasp_sets = """grasp_sets:
  # Small cubes: from above (the only grasps that put a cube into a top hole). Side grasps of
  # the front, left and right cubes would only cost the planner failed calls: the palm comes
  # too close to the surface the cube stands on in most directions.
  small_cube:
    - {generate: top, count: 4, depth: grasp_top_depth, max_width: grasp_max_width,
       approach_distance: grasp_approach}
  # Rear cubes: also from the robot's side (side_0), the one grasp that reaches them under
  # the board; it cannot put a cube into a hole, so with the board a rear cube is put down on
  # a free top with side_0 and picked again from above (a regrasp).
  rear_cube:
    - {use: small_cube}
    - {generate: side, count: 1, height: side_grasp_height, max_width: grasp_max_width,
       approach_distance: side_grasp_approach}
"""
    return (header("Manipulator dexterity scene (paper, Sec. V, Fig. 1 and 3): the NIST "
                   "apparatus reconstructed\n# around the robot. Holed 60 cm cubes in front, "
                   "left and right of the robot and behind it; small\n# cubes on their tops go "
                   "into the top holes; dexterity_board.yaml adds the board.") +
            "name: dexterity\n\n" + parameter_block(DEXTERITY, values) + "\n" + DEXTERITY_ROBOT +
            "\n" +
            "options:\n  safety_distance: safety_distance\n"
            "  default_goal: \"(on cube_front front_hole)\"\n\n" + grasp_sets +
            "\nstatics:\n" + "".join(statics) + "\nplaces:\n" + "".join(places) +
            "\nmovables:\n" + "".join(movables) +
            "\ncameras:\n"
            "  - {name: overview, eye: [-2.2, -1.9, 2.6], target: [0.2, 0, 0.7], fov: 50}\n"
            "  - {name: top, eye: [0, 0, 4.0], target: [0, 0, 0.6], up: [1, 0, 0], fov: 55}\n"
            "  - {name: rear, eye: [0.9, -1.0, 1.9], target: [-0.7, 0, 0.8], fov: 50}\n")


# The problems in scenes/dexterity start the arm where the scene does and run against both
# scenes, so both start folded forward: folded back over the base, the arm would pass through
# the rear board.
DEXTERITY_ROBOT = ROBOT.replace(
    "  # Arm folded up over the base, clear of everything around it.\n"
    "  initial_configuration: [0, -30*deg, 0, 90*deg, 0, -60*deg, 0]\n",
    "  # Arm folded forward over the base, clear of everything (and of the board in\n"
    "  # dexterity_board.yaml).\n"
    "  initial_configuration: [0, 30*deg, 0, -90*deg, 0, 60*deg, 0]\n")


def dexterity_board_yaml():
    return (header("Manipulator dexterity scene with the vertical board (paper, Fig. 3): the "
                   "board hangs from the\n# rear frame's top bars over the robot-facing side of "
                   "the upper rear compartment, leaving\n# `rear_board_gap` above the rear cube "
                   "to reach the two rear cubes through.") +
            "name: dexterity_board\nextends: dexterity.yaml\n\n"
            "statics:\n"
            "  - name: rear_board\n    pose: {xyz: [rear_x, 0, 0], rpy: [0, 0, pi]}\n"
            "    color: [0.78, 0.70, 0.56, 1]\n    parts:\n"
            "      - geometry: {box: [panel_thickness, 2 * frame_half + frame_bar, "
            "rear_frame_height - cube_size - rear_board_gap]}\n"
            "        pose: {xyz: [-(frame_half + frame_bar / 2 + panel_thickness / 2), 0,\n"
            "                     (rear_frame_height + cube_size + rear_board_gap) / 2]}\n")


def build():
    t = evaluate(TABLES)
    d = evaluate([p for p in DEXTERITY if p[1] is not None])
    bottle = bottle_mesh(t)
    bottle.check_closed("bottle")
    cube = holed_cube_mesh(d)
    cube.check_closed("dexterity_cube")
    return {
        os.path.join(MESH_DIR, "bottle.obj"): bottle.obj_text(
            "bottle", "origin at the centre of its base, z up"),
        os.path.join(MESH_DIR, "dexterity_cube.obj"): cube.obj_text(
            "dexterity_cube", "centred, a hole through each of the six walls"),
        "tables.yaml": tables_yaml(t),
        "dexterity.yaml": dexterity_yaml(d),
        "dexterity_board.yaml": dexterity_board_yaml(),
    }


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--check", action="store_true",
                        help="compare with the committed files instead of writing them")
    args = parser.parse_args()
    stale = []
    for rel, text in build().items():
        path = os.path.join(HERE, rel)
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
            print("wrote scenes/%s" % rel)
    if stale:
        sys.exit("generate_scenes: out of date (re-run without --check): " + ", ".join(stale))


if __name__ == "__main__":
    main()
