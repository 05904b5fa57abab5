#!/usr/bin/env python3
"""Writes the paper's problem sets (Tables I and II) with `attache-cli problem`, so every
problem's objects and numeric fluents come from the scene file exactly as the planner encodes
them. Re-run after editing a scene or this list:

    python3 scenes/generate_problems.py build/app/attache-cli

Tables scene (scenes/tables.yaml): nine objects on twelve places, three of them free
(table1_p4, table2_p1, table2_p4).
  class I   one object to a free place;
  class II  the goal place is taken by another object, which must be moved first (the planner
            learns this only from the geometric put-down check);
  class III several objects must move (swaps and rotations need a free place in between).
Every pick and put-down these problems need was checked in the scene (2026-12-16, second
half) with `build/tests/bench/scene_reach_survey scenes/tables.yaml [--at OBJECT=PLACE]...`
(one roadmap for all queries; `attache-cli move` checks single ones): every object can be
picked from its start and put down on each of the three free places, and each intermediate
state of the class II/III problems below admits the next pick and put-down.
Dexterity scene (scenes/dexterity.yaml, and the same problems against dexterity_board.yaml):
small cubes into the top holes of the front, left and right cubes and onto free tops; 03-05, 10
and 11 involve the rear cubes, 11 puts both rear cubes into the left and right holes. Checked
with scene_reach_survey (2026-12-16, evening): without the board every pick and put-down these
problems need is reachable with top grasps; with the board the rear cubes are reached only by
the side grasp side_0, which cannot go into a hole or onto front_top2, so 03, 05, 10 and 11
need a regrasp on the staging tops left_top2/right_top2 (side_0 put-down, top-grasp pick-up)
and 04 (onto right_top2) is a side_0 put-down (docs/scenes.md).
"""

import os
import re
import subprocess
import sys

HERE = os.path.dirname(os.path.abspath(__file__))

TABLES = {
    # Class I: simple pick-and-place to a free place.
    "class1-01": "(on red_box table2_p1)",
    "class1-02": "(on red_box table1_p4)",
    "class1-03": "(on blue_box table2_p1)",
    "class1-04": "(on blue_box table2_p4)",
    "class1-05": "(on green_box table2_p4)",
    "class1-06": "(on yellow_box table2_p1)",
    "class1-07": "(on bottle1 table1_p4)",
    "class1-08": "(on bottle2 table2_p1)",
    "class1-09": "(on bottle3 table1_p4)",
    "class1-10": "(on cereal1 table1_p4)",
    "class1-11": "(on cereal2 table2_p1)",
    "class1-12": "(on green_box table2_p1)",
    "class1-13": "(on bottle1 table2_p1)",
    # Class II: the goal place is occupied.
    "class2-01": "(on red_box table2_p2)",     # blue_box stands there (the paper's Fig. 4)
    "class2-02": "(on green_box table1_p2)",   # bottle1 stands there
    "class2-03": "(on blue_box table3_p1)",    # green_box stands there
    "class2-04": "(on bottle2 table1_p1)",     # red_box stands there
    # Class III: several objects move.
    "class3-01": "(and (on red_box table2_p2) (on blue_box table1_p1))",  # swap
    "class3-02": "(and (on red_box table3_p1) (on green_box table3_p4))",  # chain via yellow_box
    "class3-03": "(and (on bottle1 table2_p3) (on bottle2 table3_p3) (on bottle3 table1_p2))",
}

DEXTERITY = {
    "dexterity-01": "(on cube_front front_hole)",
    "dexterity-02": "(on cube_left left_hole)",
    "dexterity-03": "(on cube_rear1 front_top2)",
    "dexterity-04": "(on cube_rear2 right_top2)",
    "dexterity-05": "(on cube_rear1 front_hole)",
    "dexterity-06": "(on cube_right right_hole)",
    "dexterity-07": "(on cube_front left_hole)",
    "dexterity-08": "(and (on cube_front front_hole) (on cube_left left_hole))",
    "dexterity-09": "(and (on cube_left left_hole) (on cube_right right_hole))",
    "dexterity-10": "(and (on cube_rear1 front_hole) (on cube_front front_top2))",
    "dexterity-11": "(and (on cube_rear1 left_hole) (on cube_rear2 right_hole))",
}


# Extra module options per problem set. Dexterity: no roadmap at init (nodes=0); the first query
# whose direct segment does not connect grows it by 100 nodes (grow=100). The front, left and
# right cubes' moves are all direct, so those problems never build one: one seeded run each,
# 2026-12-16 22:16-22:35 UTC, load 6-8, one core: 0.4-0.8 s CPU instead of 0.7-1.2 s with
# nodes=100; with the board the rear-cube problems 1.3-2.4 s instead of 1.5-2.8 s; without the
# board the rear-cube problems 03/05/10 are slower for some seeds (up to 5.8 s instead of 2.0 s:
# on the empty roadmap the motion planner's trees, tried before growth, can use up a call's work
# budget). docs/benchmarks.md, Table II.
MODULE_OPTIONS = {"dexterity": "nodes=0 grow=100"}


def add_module_options(path, options):
    with open(path) as f:
        text = f.read()
    text, n = re.subn(r"(\(initManipulation@\S+ [^)]*)\)", r"\1 " + options + ")", text, count=1)
    if n != 1:
        sys.exit("generate_problems: no (initManipulation ...) in " + path)
    with open(path, "w") as f:
        f.write(text)


def generate(cli, scene, folder, problems):
    os.makedirs(os.path.join(HERE, folder), exist_ok=True)
    for name, goal in problems.items():
        out = os.path.join(HERE, folder, name + ".pddl")
        comment = (f"{name}: {goal}\nGenerated by scenes/generate_problems.py from {scene}; "
                   "edit there, not here.")
        subprocess.run([cli, "problem", os.path.join(HERE, scene), "--goal", goal,
                        "--name", name, "--comment", comment, "-o", out], check=True)
        if folder in MODULE_OPTIONS:
            add_module_options(out, MODULE_OPTIONS[folder])
        print(out)


def main():
    if len(sys.argv) != 2:
        sys.exit("usage: generate_problems.py PATH/TO/attache-cli")
    cli = sys.argv[1]
    generate(cli, "tables.yaml", "tables", TABLES)
    generate(cli, "dexterity.yaml", "dexterity", DEXTERITY)


if __name__ == "__main__":
    main()
