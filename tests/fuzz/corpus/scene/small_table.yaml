# Small fuzz seed: every section of the format, a table, a box and a bottle-sized cylinder (no mesh files: assimp's OBJ reader alone costs ~0.15 s per input under ASan; the mesh target covers meshes).
name: small_table
parameters:
  table_height: 0.72
  box: 0.06
  gripper_opening: 0.09
  clearance: 0.01
  max_width: gripper_opening - 2 * clearance
robot:
  urdf: robot/attache_arm.urdf
  base_pose: {xyz: [0, 0, 0], rpy: [0, 0, 0]}
  initial_configuration: [0, -30*deg, 0, 90*deg, 0, -60*deg, 0]
options:
  safety_distance: clearance
  default_goal: "(on red_box t_p2)"
grasp_sets:
  box:
    - {generate: top, count: 2, depth: 0.03, max_width: max_width, approach_distance: 0.08}
    - {generate: side, count: 2, height_fraction: 0.5, max_width: max_width, approach_distance: 0.08}
statics:
  - name: floor
    geometry: {box: [2, 2, 0.02]}
    pose: {xyz: [0, 0, -0.01]}
  - name: t
    pose: {xyz: [0.7, 0, 0]}
    color: [0.6, 0.4, 0.3, 1]
    parts:
      - geometry: {box: [0.6, 1.0, 0.03]}
        pose: {xyz: [0, 0, table_height - 0.015]}
      - geometry: {cylinder: {radius: 0.025, length: table_height - 0.03, segments: 8}}
        pose: {xyz: [0.24, 0.44, (table_height - 0.03) / 2]}
places:
  - {name: t_p1, support: t, xyz: [-0.18, 0.2, table_height]}
  - {name: t_p2, support: t, xyz: [-0.18, -0.2, table_height]}
  - {name: t_p3, support: t, xyz: [0.1, 0, table_height]}
movables:
  - name: red_box
    place: t_p1
    geometry: {box: [box, box, 0.12]}
    color: [0.85, 0.12, 0.10, 1]
    grasps: [box]
  - name: bottle
    place: t_p3
    geometry: {cylinder: {radius: 0.033, length: 0.24, segments: 12}}
    grasps:
      - {generate: side, count: 3, height: 0.09, max_width: max_width, approach_distance: 0.08}
cameras:
  - {name: overview, eye: [-1.6, -1.5, 2.1], target: [0.35, 0, 0.6], fov: 50}
