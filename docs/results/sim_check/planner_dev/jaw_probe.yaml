# Development objects for the jaw hands' rules: primitives that reach the branches of
# sim_check.grasp.jaw_rules the tune objects do not (a part taller than the gripper's jaws
# reach, parts wider than its opening across or along their axis). Not a test set.
version: 1
objects:
  - name: probe_tall_cylinder     # upright, 22 cm: the gripper takes it from the side
    mass: 0.3
    friction: 0.8
    parts:
      - name: body
        geom: cylinder
        size: [0.035, 0.11]
        pos: [0, 0, 0.11]
        rgba: [0.2, 0.5, 0.8, 1]
        grasp_types: [large_wrap]
  - name: probe_tall_box          # upright, 20 cm, 5 x 5 cm
    mass: 0.25
    friction: 0.8
    parts:
      - name: body
        geom: box
        size: [0.025, 0.025, 0.1]
        pos: [0, 0, 0.1]
        rgba: [0.8, 0.5, 0.2, 1]
        grasp_types: [large_wrap]
  - name: probe_long_box          # lying, 13 x 7 x 5 cm: across its 7 cm width
    mass: 0.2
    friction: 0.8
    parts:
      - name: body
        geom: box
        size: [0.065, 0.035, 0.025]
        pos: [0, 0, 0.025]
        rgba: [0.3, 0.8, 0.3, 1]
        grasp_types: [power, large_wrap]
  - name: probe_wide_disc         # 12 cm across, 4 cm high: wider than the gripper opens
    mass: 0.2
    friction: 0.8
    parts:
      - name: body
        geom: cylinder
        size: [0.06, 0.02]
        pos: [0, 0, 0.02]
        rgba: [0.7, 0.2, 0.7, 1]
        grasp_types: [power, precision]
