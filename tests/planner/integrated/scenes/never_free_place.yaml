# Test scene (tests/planner/integrated): the tables scene's front table with two places, one of
# them under a cover that stands there at an explicit pose. covered_place is neither free nor
# anybody's initial place, so with the informed domain nothing is ever put down there
# (ModuleOptions::informed, FailureMemo::set_freeable_places); goal_place is free. Every object
# starts at an explicit pose (an implicit <object>_start place), so the two are the only places.
name: never_free_place

parameters:
  table_height:        0.72
  table_top_thickness: 0.03
  table_depth:         0.45
  table_width:         0.60
  table_x:             0.685  # the tables scene's front table
  near_row:            0.55   # world x of the places (the tables scene's near row)
  far_row:             0.68   # world x of where the target and the blocker start
  spread:              0.15
  box_width:           0.06
  box_height:          0.12

robot:
  urdf: robot/attache_arm.urdf
  base_pose: {xyz: [0, 0, 0], rpy: [0, 0, 0]}
  initial_configuration: [0, -30*deg, 0, 90*deg, 0, -60*deg, 0]

options:
  safety_distance: 0.01
  default_goal: "(on target goal_place)"

grasp_sets:
  box:
    - {generate: top, count: 4, depth: 0.03, max_width: 0.07, approach_distance: 0.08}

statics:
  - name: floor
    geometry: {box: [4.0, 4.0, 0.02]}
    pose: {xyz: [0, 0, -0.01]}
  - name: table1
    pose: {xyz: [table_x, 0, 0]}
    parts:
      - geometry: {box: [table_depth, table_width, table_top_thickness]}
        pose: {xyz: [0, 0, table_height - table_top_thickness / 2]}

places:
  - {name: goal_place, support: table1, xyz: [near_row - table_x, spread, table_height]}
  - {name: covered_place, support: table1, xyz: [near_row - table_x, -spread, table_height]}

movables:
  - name: target
    pose: {xyz: [far_row, spread, table_height]}
    geometry: {box: [box_width, box_width, box_height]}
    grasps: [box]
  - name: cover
    pose: {xyz: [near_row, -spread, table_height]}
    geometry: {box: [box_width, box_width, box_height]}
    grasps: [box]
  - name: blocker
    pose: {xyz: [far_row, -spread, table_height]}
    geometry: {box: [box_width, box_width, box_height]}
    grasps: [box]
