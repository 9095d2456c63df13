# The object-level split's test set: reported, run once per frozen code version; no change is chosen from it.
# Procedural meshes and pybullet_data's (pb_*.obj, zlib licence), made by
# docs/results/objects/make_split_objects.py; grasp types mostly `auto`.
# Metres, kilograms, quaternions (w, x, y, z); object z up, z = 0 its lowest point.
version: 1
objects:
  - name: vase
    mass: 0.5
    friction: 0.6
    parts:
      - name: body
        mesh: meshes/vase.obj
        rgba: [0.5, 0.3, 0.6, 1]
        grasp_types: auto
  - name: pitcher
    mass: 0.45
    friction: 0.6
    parts:
      - name: body
        mesh: meshes/pitcher.obj
        rgba: [0.9, 0.9, 0.95, 1]
        grasp_types: [large_wrap]
      - name: handle
        geom: capsule
        size: [0.006, 0.035]
        pos: [0.065, 0, 0.08]
        rgba: [0.9, 0.9, 0.95, 1]
        grasp_types: [small_wrap, pinch]
      - name: handle_top
        geom: capsule
        size: [0.006, 0.01]
        pos: [0.055, 0, 0.115]
        quat: [0.707107, 0, 0.707107, 0]
        rgba: [0.9, 0.9, 0.95, 1]
        grasp_types: [small_wrap, pinch]
      - name: handle_bottom
        geom: capsule
        size: [0.006, 0.01]
        pos: [0.055, 0, 0.045]
        quat: [0.707107, 0, 0.707107, 0]
        rgba: [0.9, 0.9, 0.95, 1]
        grasp_types: [small_wrap, pinch]
  - name: flashlight
    mass: 0.2
    friction: 0.6
    parts:
      - name: body
        mesh: meshes/flashlight.obj
        rgba: [0.15, 0.15, 0.15, 1]
        grasp_types: auto
  - name: soap_bar
    mass: 0.1
    friction: 0.4
    parts:
      - name: body
        mesh: meshes/soap_bar.obj
        rgba: [0.9, 0.8, 0.85, 1]
        grasp_types: auto
  - name: toy_ball
    mass: 0.06
    friction: 0.9
    parts:
      - name: body
        mesh: meshes/toy_ball.obj
        rgba: [0.9, 0.2, 0.5, 1]
        grasp_types: auto
  - name: tea_tin
    mass: 0.3
    friction: 0.5
    parts:
      - name: body
        mesh: meshes/tea_tin.obj
        texture: meshes/tea_tin.png
        grasp_types: auto
  - name: blob_002
    mass: 0.1
    friction: 0.8
    parts:
      - name: body
        mesh: meshes/pb_blob_002.obj
        scale: 0.015
        rgba: [0.9, 0.6, 0.1, 1]
        grasp_types: auto
  - name: blob_016
    mass: 0.1
    friction: 0.8
    parts:
      - name: body
        mesh: meshes/pb_blob_016.obj
        scale: 0.015
        rgba: [0.4, 0.7, 0.7, 1]
        grasp_types: auto
