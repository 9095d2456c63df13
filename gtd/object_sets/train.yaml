# The object-level split's train set: what vision models render.
# Procedural meshes and pybullet_data's (pb_*.obj, zlib licence), made by
# docs/results/objects/make_split_objects.py; grasp types mostly `auto`.
# Metres, kilograms, quaternions (w, x, y, z); object z up, z = 0 its lowest point.
version: 1
objects:
  - name: water_bottle
    mass: 0.45
    friction: 0.6
    parts:
      - name: body
        mesh: meshes/water_bottle.obj
        rgba: [0.5, 0.75, 0.95, 1]
        grasp_types: auto
      - name: cap
        geom: cylinder
        size: [0.015, 0.01]
        pos: [0, 0, 0.225]
        rgba: [0.1, 0.3, 0.8, 1]
        grasp_types: auto
  - name: coffee_mug
    mass: 0.33
    friction: 0.6
    parts:
      - name: body
        mesh: meshes/coffee_mug.obj
        rgba: [0.85, 0.3, 0.25, 1]
        grasp_types: [large_wrap]
      - name: handle
        geom: capsule
        size: [0.006, 0.025]
        pos: [0.06, 0, 0.05]
        rgba: [0.85, 0.3, 0.25, 1]
        grasp_types: [small_wrap, pinch]
      - name: handle_top
        geom: capsule
        size: [0.006, 0.01]
        pos: [0.05, 0, 0.075]
        quat: [0.707107, 0, 0.707107, 0]
        rgba: [0.85, 0.3, 0.25, 1]
        grasp_types: [small_wrap, pinch]
      - name: handle_bottom
        geom: capsule
        size: [0.006, 0.01]
        pos: [0.05, 0, 0.025]
        quat: [0.707107, 0, 0.707107, 0]
        rgba: [0.85, 0.3, 0.25, 1]
        grasp_types: [small_wrap, pinch]
  - name: cereal_box
    mass: 0.35
    friction: 0.5
    parts:
      - name: body
        mesh: meshes/cereal_box.obj
        texture: meshes/cereal_box.png
        grasp_types: auto
  - name: deep_bowl
    mass: 0.3
    friction: 0.6
    parts:
      - name: body
        mesh: meshes/deep_bowl.obj
        rgba: [0.3, 0.55, 0.7, 1]
        grasp_types: auto
  - name: marker
    mass: 0.015
    friction: 0.5
    parts:
      - name: body
        mesh: meshes/marker.obj
        rgba: [0.1, 0.5, 0.2, 1]
        grasp_types: auto
  - name: lemon
    mass: 0.1
    friction: 0.8
    parts:
      - name: body
        mesh: meshes/lemon.obj
        rgba: [0.95, 0.9, 0.2, 1]
        grasp_types: auto
  - name: tape_roll
    mass: 0.15
    friction: 0.7
    parts:
      - name: body
        mesh: meshes/tape_roll.obj
        rgba: [0.8, 0.75, 0.6, 1]
        grasp_types: auto
  - name: spray_can
    mass: 0.3
    friction: 0.5
    parts:
      - name: body
        mesh: meshes/spray_can.obj
        rgba: [0.7, 0.7, 0.75, 1]
        grasp_types: auto
      - name: nozzle
        geom: cylinder
        size: [0.012, 0.01]
        pos: [0, 0, 0.185]
        rgba: [0.9, 0.9, 0.9, 1]
        grasp_types: auto
  - name: jar
    mass: 0.4
    friction: 0.6
    parts:
      - name: body
        mesh: meshes/jar.obj
        rgba: [0.8, 0.5, 0.3, 1]
        grasp_types: auto
      - name: lid
        geom: cylinder
        size: [0.04, 0.008]
        pos: [0, 0, 0.118]
        rgba: [0.9, 0.8, 0.2, 1]
        grasp_types: auto
  - name: blob_001
    mass: 0.1
    friction: 0.8
    parts:
      - name: body
        mesh: meshes/pb_blob_001.obj
        scale: 0.015
        rgba: [0.2, 0.6, 0.8, 1]
        grasp_types: auto
  - name: blob_023
    mass: 0.1
    friction: 0.8
    parts:
      - name: body
        mesh: meshes/pb_blob_023.obj
        scale: 0.015
        rgba: [0.8, 0.4, 0.2, 1]
        grasp_types: auto
