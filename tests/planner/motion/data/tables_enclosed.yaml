# The tables scene with red_box shut in a solid crate (a closed box 3 cm larger on every side):
# no grasp of it can be reached, so `attache-cli move ... --pick red_box GRASP` must fail quickly
# with a no-solution reason (goal_in_collision / no_ik_solution / no_path), never a time-out.
# Parameters are the base scene's (extends merges them before evaluation).
name: tables_enclosed
extends: ../../../../scenes/tables.yaml

statics:
  - name: crate
    pose: {xyz: [front_table_x - front_table_depth / 2 + place_near_row, front_place_spread,
                 table_height + 0.001 + (box_height + 0.03) / 2]}
    geometry: {box: [box_width + 0.06, box_width + 0.06, box_height + 0.03]}
    color: [0.45, 0.35, 0.25, 1]
