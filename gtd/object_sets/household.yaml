# The 12 household objects (the GTD-like set), built from MuJoCo primitives.
# Metres, kilograms, quaternions (w, x, y, z); object z up, z = 0 its lowest point.
version: 1
objects:
  - name: mug
    mass: 0.35
    friction: 0.6
    parts:
      - name: body
        geom: cylinder
        size: [0.04, 0.05]
        pos: [0, 0, 0.05]
        rgba: [0.9, 0.9, 0.85, 1]
        grasp_types: [large_wrap]
      - name: handle
        geom: capsule
        size: [0.007, 0.026]
        pos: [0.062, 0, 0.05]
        rgba: [0.9, 0.9, 0.85, 1]
        grasp_types: [small_wrap, pinch]
      - name: handle_top
        geom: capsule
        size: [0.007, 0.011]
        pos: [0.051000000000000004, 0, 0.076]
        quat: [0.7071067811865476, 0, 0.7071067811865475, 0]
        rgba: [0.9, 0.9, 0.85, 1]
        grasp_types: [small_wrap, pinch]
      - name: handle_bottom
        geom: capsule
        size: [0.007, 0.011]
        pos: [0.051000000000000004, 0, 0.024000000000000004]
        quat: [0.7071067811865476, 0, 0.7071067811865475, 0]
        rgba: [0.9, 0.9, 0.85, 1]
        grasp_types: [small_wrap, pinch]
  - name: bottle
    mass: 0.5
    friction: 0.5
    parts:
      - name: body
        geom: cylinder
        size: [0.035, 0.08]
        pos: [0, 0, 0.08]
        rgba: [0.3, 0.6, 0.9, 1]
        grasp_types: [large_wrap]
      - name: shoulder
        geom: ellipsoid
        size: [0.035, 0.035, 0.03]
        pos: [0, 0, 0.16]
        rgba: [0.3, 0.6, 0.9, 1]
        grasp_types: [large_wrap]
      - name: neck
        geom: cylinder
        size: [0.014, 0.0175]
        pos: [0, 0, 0.1975]
        rgba: [0.3, 0.6, 0.9, 1]
        grasp_types: [small_wrap, pinch]
      - name: cap
        geom: cylinder
        size: [0.016, 0.01]
        pos: [0, 0, 0.222]
        rgba: [0.3, 0.6, 0.9, 1]
        grasp_types: [precision, tripod]
  - name: soda_can
    mass: 0.35
    friction: 0.5
    parts:
      - name: body
        geom: cylinder
        size: [0.033, 0.059]
        pos: [0, 0, 0.059]
        rgba: [0.8, 0.1, 0.1, 1]
        grasp_types: [large_wrap]
      - name: lid
        geom: cylinder
        size: [0.0297, 0.002]
        pos: [0, 0, 0.12]
        rgba: [0.8, 0.1, 0.1, 1]
        grasp_types: [precision, tripod]
  - name: small_ball
    mass: 0.046
    friction: 0.8
    parts:
      - name: body
        geom: sphere
        size: [0.021]
        pos: [0, 0, 0.021]
        rgba: [1, 1, 1, 1]
        grasp_types: [precision, tripod]
  - name: large_ball
    mass: 0.2
    friction: 0.9
    parts:
      - name: body
        geom: sphere
        size: [0.05]
        pos: [0, 0, 0.05]
        rgba: [0.2, 0.5, 0.9, 1]
        grasp_types: [power]
  - name: tea_box
    mass: 0.12
    friction: 0.5
    parts:
      - name: body
        geom: box
        size: [0.035, 0.07, 0.04]
        pos: [0, 0, 0.04]
        rgba: [0.3, 0.7, 0.3, 1]
        grasp_types: [large_wrap, precision]
  - name: pen
    mass: 0.012
    friction: 0.4
    parts:
      - name: body
        geom: capsule
        size: [0.0055, 0.06]
        pos: [0, 0, 0.0065]
        quat: [0.7071067811865476, 0, 0.7071067811865475, 0]
        rgba: [0.1, 0.1, 0.6, 1]
        grasp_types: [pinch, tripod]
      - name: cap
        geom: cylinder
        size: [0.0065, 0.022]
        pos: [0.058, 0, 0.0065]
        quat: [0.7071067811865476, 0, 0.7071067811865475, 0]
        rgba: [0.1, 0.1, 0.6, 1]
        grasp_types: [pinch]
  - name: bowl
    mass: 0.3
    friction: 0.6
    parts:
      - name: base
        geom: cylinder
        size: [0.045, 0.003]
        pos: [0, 0, 0.003]
        rgba: [0.95, 0.75, 0.4, 1]
        grasp_types: [power]
      - name: wall_00
        geom: box
        size: [0.003, 0.017588697747562842, 0.03]
        pos: [0.06220729309053138, 0, 0.02629529063772289]
        quat: [0.9537169507482269, 0, 0.3007057995042731, 0]
        rgba: [0.95, 0.75, 0.4, 1]
        grasp_types: [pinch, precision]
      - name: wall_01
        geom: box
        size: [0.003, 0.017588697747562842, 0.03]
        pos: [0.05387309611706436, 0.031103646545265685, 0.02629529063772289]
        quat: [0.9212198336973718, -0.07782838788448602, 0.29045949785607994, 0.2468401104907439]
        rgba: [0.95, 0.75, 0.4, 1]
        grasp_types: [pinch, precision]
      - name: wall_02
        geom: box
        size: [0.003, 0.017588697747562842, 0.03]
        pos: [0.031103646545265696, 0.053873096117064354, 0.02629529063772289]
        quat: [0.8259431073677969, -0.15035289975213653, 0.2604188614360106, 0.4768584753741134]
        rgba: [0.95, 0.75, 0.4, 1]
        grasp_types: [pinch, precision]
      - name: wall_03
        geom: box
        size: [0.003, 0.017588697747562842, 0.03]
        pos: [3.8090981183470256e-18, 0.06220729309053138, 0.02629529063772289]
        quat: [0.6743797232066279, -0.21263110997159387, 0.2126311099715939, 0.6743797232066278]
        rgba: [0.95, 0.75, 0.4, 1]
        grasp_types: [pinch, precision]
      - name: wall_04
        geom: box
        size: [0.003, 0.017588697747562842, 0.03]
        pos: [-0.031103646545265675, 0.05387309611706436, 0.02629529063772289]
        quat: [0.4768584753741136, -0.26041886143601056, 0.1503528997521366, 0.8259431073677967]
        rgba: [0.95, 0.75, 0.4, 1]
        grasp_types: [pinch, precision]
      - name: wall_05
        geom: box
        size: [0.003, 0.017588697747562842, 0.03]
        pos: [-0.05387309611706436, 0.031103646545265685, 0.02629529063772289]
        quat: [0.2468401104907439, -0.29045949785607994, 0.07782838788448602, 0.9212198336973718]
        rgba: [0.95, 0.75, 0.4, 1]
        grasp_types: [pinch, precision]
      - name: wall_06
        geom: box
        size: [0.003, 0.017588697747562842, 0.03]
        pos: [-0.06220729309053138, 7.618196236694051e-18, 0.02629529063772289]
        quat: [5.83983205513195e-17, -0.3007057995042731, 1.841291974239769e-17, 0.9537169507482269]
        rgba: [0.95, 0.75, 0.4, 1]
        grasp_types: [pinch, precision]
      - name: wall_07
        geom: box
        size: [0.003, 0.017588697747562842, 0.03]
        pos: [-0.05387309611706437, -0.03110364654526567, 0.02629529063772289]
        quat: [-0.24684011049074378, -0.29045949785607994, -0.07782838788448598, 0.9212198336973718]
        rgba: [0.95, 0.75, 0.4, 1]
        grasp_types: [pinch, precision]
      - name: wall_08
        geom: box
        size: [0.003, 0.017588697747562842, 0.03]
        pos: [-0.031103646545265717, -0.05387309611706434, 0.02629529063772289]
        quat: [-0.47685847537411324, -0.2604188614360106, -0.1503528997521365, 0.8259431073677969]
        rgba: [0.95, 0.75, 0.4, 1]
        grasp_types: [pinch, precision]
      - name: wall_09
        geom: box
        size: [0.003, 0.017588697747562842, 0.03]
        pos: [-1.1427294355041077e-17, -0.06220729309053138, 0.02629529063772289]
        quat: [-0.6743797232066278, -0.2126311099715939, -0.21263110997159387, 0.6743797232066279]
        rgba: [0.95, 0.75, 0.4, 1]
        grasp_types: [pinch, precision]
      - name: wall_10
        geom: box
        size: [0.003, 0.017588697747562842, 0.03]
        pos: [0.031103646545265696, -0.053873096117064354, 0.02629529063772289]
        quat: [-0.8259431073677969, -0.15035289975213653, -0.2604188614360106, 0.4768584753741134]
        rgba: [0.95, 0.75, 0.4, 1]
        grasp_types: [pinch, precision]
      - name: wall_11
        geom: box
        size: [0.003, 0.017588697747562842, 0.03]
        pos: [0.05387309611706434, -0.031103646545265717, 0.02629529063772289]
        quat: [-0.9212198336973717, -0.07782838788448611, -0.2904594978560799, 0.24684011049074417]
        rgba: [0.95, 0.75, 0.4, 1]
        grasp_types: [pinch, precision]
  - name: knife
    mass: 0.08
    friction: 0.4
    parts:
      - name: handle
        geom: box
        size: [0.05, 0.011, 0.008]
        pos: [-0.05, 0, 0.008]
        rgba: [0.2, 0.2, 0.2, 1]
        grasp_types: [small_wrap]
      - name: blade
        geom: box
        size: [0.065, 0.012, 0.0012]
        pos: [0.065, 0, 0.0012]
        rgba: [0.2, 0.2, 0.2, 1]
        grasp_types: [pinch]
  - name: screwdriver
    mass: 0.1
    friction: 0.6
    parts:
      - name: handle
        geom: cylinder
        size: [0.015, 0.05]
        pos: [-0.04, 0, 0.015]
        quat: [0.7071067811865476, 0, 0.7071067811865475, 0]
        rgba: [0.9, 0.3, 0.1, 1]
        grasp_types: [small_wrap, power]
      - name: shaft
        geom: cylinder
        size: [0.0035, 0.055]
        pos: [0.065, 0, 0.015]
        quat: [0.7071067811865476, 0, 0.7071067811865475, 0]
        rgba: [0.9, 0.3, 0.1, 1]
        grasp_types: [pinch]
  - name: mouse
    mass: 0.09
    friction: 0.5
    parts:
      - name: body
        geom: ellipsoid
        size: [0.032, 0.055, 0.02]
        pos: [0, 0, 0.02]
        rgba: [0.15, 0.15, 0.15, 1]
        grasp_types: [power, precision]
  - name: sponge
    mass: 0.01
    friction: 1
    parts:
      - name: body
        geom: box
        size: [0.045, 0.03, 0.015]
        pos: [0, 0, 0.015]
        rgba: [0.95, 0.9, 0.2, 1]
        grasp_types: [pinch, precision]
