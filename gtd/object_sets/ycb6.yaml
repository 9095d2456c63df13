# The six YCB objects of the paper's grasping experiment at their YCB sizes and masses,
# in the paper's order; the set the planner was tuned on. Metres, kilograms, quaternions (w, x, y, z).
version: 1
objects:
  - name: tomato_soup_can
    mass: 0.349
    friction: 0.5
    parts:
      - name: body
        geom: cylinder
        size: [0.033, 0.0485]
        pos: [0, 0, 0.0485]
        rgba: [0.75, 0.1, 0.1, 1]
        grasp_types: [large_wrap]
      - name: lid
        geom: cylinder
        size: [0.0297, 0.002]
        pos: [0, 0, 0.099]
        rgba: [0.75, 0.1, 0.1, 1]
        grasp_types: [precision, tripod]
  - name: tuna_fish_can
    mass: 0.171
    friction: 0.5
    parts:
      - name: body
        geom: cylinder
        size: [0.0425, 0.0145]
        pos: [0, 0, 0.0145]
        rgba: [0.7, 0.7, 0.75, 1]
        grasp_types: [power, precision]
      - name: lid
        geom: cylinder
        size: [0.038250000000000006, 0.002]
        pos: [0, 0, 0.031]
        rgba: [0.7, 0.7, 0.75, 1]
        grasp_types: [precision]
  - name: banana
    mass: 0.066
    friction: 0.7
    parts:
      - name: body_0
        geom: capsule
        size: [0.013499999999999998, 0.015384414273548983]
        pos: [-0.06222877391052654, -0.015515375918491406, 0.013499999999999998]
        quat: [0.6861026878060833, -0.171064612896029, 0.6861026878060832, 0.17106461289602903]
        rgba: [0.95, 0.85, 0.2, 1]
        grasp_types: [small_wrap]
      - name: body_1
        geom: capsule
        size: [0.018, 0.015384414273548983]
        pos: [-0.03206691126496101, -0.003937321619180645, 0.018]
        quat: [0.7018361144661901, -0.08617463914053183, 0.70183611446619, 0.08617463914053185]
        rgba: [0.95, 0.85, 0.2, 1]
        grasp_types: [small_wrap]
      - name: body_2
        geom: capsule
        size: [0.018, 0.015384414273548983]
        pos: [0, 0, 0.018]
        quat: [0.7071067811865476, 0, 0.7071067811865475, 0]
        rgba: [0.95, 0.85, 0.2, 1]
        grasp_types: [small_wrap]
      - name: body_3
        geom: capsule
        size: [0.018, 0.015384414273548983]
        pos: [0.03206691126496101, -0.003937321619180645, 0.018]
        quat: [0.7018361144661901, 0.08617463914053183, 0.70183611446619, -0.08617463914053185]
        rgba: [0.95, 0.85, 0.2, 1]
        grasp_types: [small_wrap]
      - name: body_4
        geom: capsule
        size: [0.013499999999999998, 0.015384414273548983]
        pos: [0.06222877391052655, -0.015515375918491406, 0.013499999999999998]
        quat: [0.6861026878060833, 0.17106461289602903, 0.6861026878060832, -0.17106461289602906]
        rgba: [0.95, 0.85, 0.2, 1]
        grasp_types: [small_wrap]
      - name: stem
        geom: capsule
        size: [0.005, 0.012]
        pos: [0.08585777000763095, -0.030854436365804164, 0.013499999999999998]
        quat: [0.6743797232066279, 0.21263110997159387, 0.6743797232066278, -0.2126311099715939]
        rgba: [0.95, 0.85, 0.2, 1]
        grasp_types: [pinch]
  - name: apple
    mass: 0.068
    friction: 0.8
    parts:
      - name: body
        geom: sphere
        size: [0.0375]
        pos: [0, 0, 0.0375]
        rgba: [0.8, 0.1, 0.1, 1]
        grasp_types: [power, precision]
      - name: stem
        geom: capsule
        size: [0.002, 0.006]
        pos: [0, 0, 0.078]
        rgba: [0.8, 0.1, 0.1, 1]
        grasp_types: [pinch]
  - name: orange
    mass: 0.047
    friction: 0.8
    parts:
      - name: body
        geom: sphere
        size: [0.0365]
        pos: [0, 0, 0.0365]
        rgba: [1, 0.55, 0, 1]
        grasp_types: [power, precision]
  - name: chips_can
    mass: 0.205
    friction: 0.5
    parts:
      - name: body
        geom: cylinder
        size: [0.0375, 0.123]
        pos: [0, 0, 0.123]
        rgba: [0.9, 0.2, 0.1, 1]
        grasp_types: [large_wrap]
      - name: lid
        geom: cylinder
        size: [0.03375, 0.002]
        pos: [0, 0, 0.248]
        rgba: [0.9, 0.2, 0.1, 1]
        grasp_types: [precision, tripod]
