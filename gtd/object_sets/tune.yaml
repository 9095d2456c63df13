# The object-level split's tune set: what planner development may look at.
# Procedural meshes and pybullet_data's (pb_*.obj, zlib licence), made by
# docs/results/objects/make_split_objects.py; grasp types mostly `auto`.
# Metres, kilograms, quaternions (w, x, y, z); object z up, z = 0 its lowest point.
version: 1
objects:
  - name: soda_bottle
    mass: 0.4
    friction: 0.6
    parts:
      - name: body
        mesh: meshes/soda_bottle.obj
        rgba: [0.3, 0.7, 0.35, 1]
        grasp_types: auto
      - name: cap
        geom: cylinder
        size: [0.013, 0.009]
        pos: [0, 0, 0.189]
        rgba: [0.9, 0.1, 0.1, 1]
        grasp_types: auto
  - name: tea_cup
    mass: 0.2
    friction: 0.6
    parts:
      - name: body
        mesh: meshes/tea_cup.obj
        rgba: [0.95, 0.95, 0.9, 1]
        grasp_types: [large_wrap]
      - name: handle
        geom: capsule
        size: [0.006, 0.0175]
        pos: [0.053, 0, 0.035]
        rgba: [0.95, 0.95, 0.9, 1]
        grasp_types: [small_wrap, pinch]
      - name: handle_top
        geom: capsule
        size: [0.006, 0.01]
        pos: [0.043, 0, 0.0525]
        quat: [0.707107, 0, 0.707107, 0]
        rgba: [0.95, 0.95, 0.9, 1]
        grasp_types: [small_wrap, pinch]
      - name: handle_bottom
        geom: capsule
        size: [0.006, 0.01]
        pos: [0.043, 0, 0.0175]
        quat: [0.707107, 0, 0.707107, 0]
        rgba: [0.95, 0.95, 0.9, 1]
        grasp_types: [small_wrap, pinch]
  - name: juice_box
    mass: 0.25
    friction: 0.5
    parts:
      - name: body
        mesh: meshes/juice_box.obj
        texture: meshes/juice_box.png
        grasp_types: auto
  - name: pear
    mass: 0.18
    friction: 0.8
    parts:
      - name: body
        mesh: meshes/pear.obj
        rgba: [0.7, 0.8, 0.25, 1]
        grasp_types: auto
      - name: stem
        geom: capsule
        size: [0.003, 0.008]
        pos: [0, 0, 0.108]
        rgba: [0.4, 0.3, 0.1, 1]
        grasp_types: [pinch]
  - name: domino
    mass: 0.02
    friction: 0.5
    parts:
      - name: body
        geom: box
        size: [0.025, 0.0125, 0.005]
        pos: [0, 0, 0.005]
        rgba: [0.95, 0.95, 0.95, 1]
        grasp_types: auto
  - name: glue_stick
    mass: 0.04
    friction: 0.5
    parts:
      - name: body
        geom: cylinder
        size: [0.013, 0.05]
        pos: [0, 0, 0.05]
        rgba: [0.9, 0.6, 0.1, 1]
        grasp_types: auto
  - name: bunny
    mass: 0.2
    friction: 0.7
    parts:
      - name: body
        mesh: meshes/pb_bunny.obj
        scale: 0.06
        quat: [0.707107, 0.707107, 0, 0]
        rgba: [0.8, 0.75, 0.7, 1]
        grasp_types: auto
  - name: blob_009
    mass: 0.1
    friction: 0.8
    parts:
      - name: body
        mesh: meshes/pb_blob_009.obj
        scale: 0.015
        rgba: [0.8, 0.2, 0.6, 1]
        grasp_types: auto
  - name: blob_014
    mass: 0.1
    friction: 0.8
    parts:
      - name: body
        mesh: meshes/pb_blob_014.obj
        scale: 0.015
        rgba: [0.3, 0.3, 0.9, 1]
        grasp_types: auto
