# Small fuzz seed: a derived file (extends) overriding a parameter and adding objects.
name: extends_small
extends: small_table.yaml
parameters:
  table_height: 0.8
statics:
  - name: wall
    geometry: {capsule: {radius: 0.05, length: 0.5}}
    pose: {xyz: [0, 0.8, 0.5], quat: [0, 0, 0, 1]}
movables:
  - name: blue_box
    place: t_p2
    geometry: {sphere: {radius: 0.03}}
    grasps: [box]
