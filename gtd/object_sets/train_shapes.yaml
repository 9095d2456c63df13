# Generated vision-training shapes: random primitive objects of fifteen everyday families, every
# part `grasp_types: auto`. Written by docs/results/vision/shapes/make_train_shapes.py (do not edit
# by hand; rerun it). Rendered by the `sim` recipe beside train.yaml; never tune or test objects.
# Metres, kilograms, quaternions (w, x, y, z); object z up, z = 0 its lowest point.
version: 1
objects:
- name: shape_000_can
  mass: 0.202
  friction: 0.8
  parts:
  - name: body
    geom: cylinder
    size: [0.0335, 0.0338]
    pos: [0.0, 0.0, 0.0338]
    rgba: [0.087, 0.065, 0.782, 1]
    grasp_types: auto
- name: shape_001_bottle
  mass: 0.562
  friction: 0.77
  parts:
  - name: body
    geom: cylinder
    size: [0.0361, 0.0768]
    pos: [0.0, 0.0, 0.0768]
    rgba: [0.08, 0.707, 0.208, 1]
    grasp_types: auto
  - name: neck
    geom: cylinder
    size: [0.0153, 0.0278]
    pos: [0.0, 0.0, 0.1814]
    rgba: [0.08, 0.707, 0.208, 1]
    grasp_types: auto
  - name: cap
    geom: cylinder
    size: [0.0163, 0.0106]
    pos: [0.0, 0.0, 0.2198]
    rgba: [0.08, 0.707, 0.208, 1]
    grasp_types: auto
- name: shape_002_box
  mass: 0.021
  friction: 0.69
  parts:
  - name: body
    geom: box
    size: [0.018, 0.0251, 0.0086]
    pos: [0.0, 0.0, 0.0]
    rgba: [0.162, 0.654, 0.632, 1]
    grasp_types: auto
- name: shape_003_flat_box
  mass: 0.482
  friction: 0.86
  parts:
  - name: body
    geom: box
    size: [0.1492, 0.0964, 0.011]
    pos: [0.0, 0.0, 0.0]
    rgba: [0.635, 0.67, 0.4, 1]
    grasp_types: auto
- name: shape_004_rod
  mass: 0.03
  friction: 0.66
  parts:
  - name: body
    geom: capsule
    size: [0.0105, 0.0603]
    pos: [0.0, 0.0, 0.0105]
    quat: [0.707107, 0.0, 0.707107, 0.0]
    rgba: [0.851, 0.891, 0.372, 1]
    grasp_types: auto
- name: shape_005_ball
  mass: 0.083
  friction: 0.81
  parts:
  - name: body
    geom: sphere
    size: [0.0357]
    pos: [0.0, 0.0, 0.0357]
    rgba: [0.354, 0.402, 0.851, 1]
    grasp_types: auto
- name: shape_006_ellipsoid
  mass: 0.046
  friction: 0.58
  parts:
  - name: body
    geom: ellipsoid
    size: [0.012, 0.0445, 0.041]
    pos: [0.0, 0.0, 0.041]
    rgba: [0.265, 0.839, 0.103, 1]
    grasp_types: auto
- name: shape_007_mug
  mass: 0.231
  friction: 0.84
  parts:
  - name: body
    geom: cylinder
    size: [0.0357, 0.0589]
    pos: [0.0, 0.0, 0.0589]
    rgba: [0.229, 0.132, 0.572, 1]
    grasp_types: auto
  - name: handle
    geom: capsule
    size: [0.0048, 0.0366]
    pos: [0.0483, 0.0, 0.0589]
    rgba: [0.229, 0.132, 0.572, 1]
    grasp_types: auto
  - name: handle_top
    geom: capsule
    size: [0.0048, 0.0111]
    pos: [0.042, 0.0, 0.0955]
    quat: [0.707107, 0.0, 0.707107, 0.0]
    rgba: [0.229, 0.132, 0.572, 1]
    grasp_types: auto
  - name: handle_bottom
    geom: capsule
    size: [0.0048, 0.0111]
    pos: [0.042, 0.0, 0.0223]
    quat: [0.707107, 0.0, 0.707107, 0.0]
    rgba: [0.229, 0.132, 0.572, 1]
    grasp_types: auto
- name: shape_008_tool
  mass: 0.083
  friction: 0.81
  parts:
  - name: handle
    geom: capsule
    size: [0.0075, 0.1037]
    pos: [0.0, 0.0, 0.0075]
    quat: [0.707107, 0.0, 0.707107, 0.0]
    rgba: [0.446, 0.909, 0.5, 1]
    grasp_types: auto
  - name: head
    geom: box
    size: [0.0116, 0.044, 0.0272]
    pos: [0.113, 0.0, 0.0272]
    rgba: [0.446, 0.909, 0.5, 1]
    grasp_types: auto
- name: shape_009_pan
  mass: 1.5
  friction: 0.87
  parts:
  - name: body
    geom: cylinder
    size: [0.1195, 0.0461]
    pos: [0.0, 0.0, 0.0461]
    rgba: [0.498, 0.526, 0.757, 1]
    grasp_types: auto
  - name: handle
    geom: capsule
    size: [0.0099, 0.0739]
    pos: [0.1934, 0.0, 0.0461]
    quat: [0.707107, 0.0, 0.707107, 0.0]
    rgba: [0.498, 0.526, 0.757, 1]
    grasp_types: auto
- name: shape_010_jar
  mass: 0.93
  friction: 0.99
  parts:
  - name: body
    geom: cylinder
    size: [0.0466, 0.0739]
    pos: [0.0, 0.0, 0.0739]
    rgba: [0.885, 0.921, 0.063, 1]
    grasp_types: auto
  - name: lid
    geom: cylinder
    size: [0.0478, 0.0089]
    pos: [0.0, 0.0, 0.1567]
    rgba: [0.885, 0.921, 0.063, 1]
    grasp_types: auto
- name: shape_011_dumbbell
  mass: 0.688
  friction: 0.63
  parts:
  - name: bar
    geom: capsule
    size: [0.0172, 0.0353]
    pos: [0.0, 0.0, 0.0491]
    quat: [0.707107, 0.0, 0.707107, 0.0]
    rgba: [0.482, 0.259, 0.772, 1]
    grasp_types: auto
  - name: end_a
    geom: cylinder
    size: [0.0491, 0.0237]
    pos: [-0.0353, 0.0, 0.0491]
    quat: [0.707107, 0.0, 0.707107, 0.0]
    rgba: [0.482, 0.259, 0.772, 1]
    grasp_types: auto
  - name: end_b
    geom: cylinder
    size: [0.0491, 0.0237]
    pos: [0.0353, 0.0, 0.0491]
    quat: [0.707107, 0.0, 0.707107, 0.0]
    rgba: [0.482, 0.259, 0.772, 1]
    grasp_types: auto
- name: shape_012_plate
  mass: 0.158
  friction: 0.51
  parts:
  - name: body
    geom: cylinder
    size: [0.0786, 0.0061]
    pos: [0.0, 0.0, 0.0061]
    rgba: [0.888, 0.086, 0.709, 1]
    grasp_types: auto
- name: shape_013_stacked
  mass: 0.134
  friction: 0.72
  parts:
  - name: base
    geom: box
    size: [0.0542, 0.0204, 0.0194]
    pos: [0.0, 0.0, 0.0194]
    rgba: [0.109, 0.807, 0.11, 1]
    grasp_types: auto
  - name: top
    geom: cylinder
    size: [0.0129, 0.0892]
    pos: [0.0, 0.0, 0.128]
    rgba: [0.109, 0.807, 0.11, 1]
    grasp_types: auto
- name: shape_014_lying_can
  mass: 0.412
  friction: 0.56
  parts:
  - name: body
    geom: cylinder
    size: [0.048, 0.0654]
    pos: [0.0, 0.0, 0.048]
    quat: [0.707107, 0.0, 0.707107, 0.0]
    rgba: [0.283, 0.268, 0.849, 1]
    grasp_types: auto
- name: shape_015_can
  mass: 0.068
  friction: 0.71
  parts:
  - name: body
    geom: cylinder
    size: [0.0191, 0.0626]
    pos: [0.0, 0.0, 0.0626]
    rgba: [0.549, 0.779, 0.554, 1]
    grasp_types: auto
- name: shape_016_bottle
  mass: 0.69
  friction: 0.52
  parts:
  - name: body
    geom: cylinder
    size: [0.0388, 0.0819]
    pos: [0.0, 0.0, 0.0819]
    rgba: [0.813, 0.181, 0.416, 1]
    grasp_types: auto
  - name: neck
    geom: cylinder
    size: [0.0156, 0.0159]
    pos: [0.0, 0.0, 0.1797]
    rgba: [0.813, 0.181, 0.416, 1]
    grasp_types: auto
  - name: cap
    geom: cylinder
    size: [0.0178, 0.0084]
    pos: [0.0, 0.0, 0.204]
    rgba: [0.813, 0.181, 0.416, 1]
    grasp_types: auto
- name: shape_017_box
  mass: 0.764
  friction: 0.64
  parts:
  - name: body
    geom: box
    size: [0.0742, 0.0246, 0.0757]
    pos: [0.0, 0.0, 0.0]
    rgba: [0.059, 0.379, 0.121, 1]
    grasp_types: auto
- name: shape_018_flat_box
  mass: 0.126
  friction: 0.74
  parts:
  - name: body
    geom: box
    size: [0.0824, 0.0899, 0.0038]
    pos: [0.0, 0.0, 0.0]
    rgba: [0.828, 0.104, 0.393, 1]
    grasp_types: auto
- name: shape_019_rod
  mass: 0.277
  friction: 0.67
  parts:
  - name: body
    geom: capsule
    size: [0.0239, 0.1115]
    pos: [0.0, 0.0, 0.0239]
    quat: [0.707107, 0.0, 0.707107, 0.0]
    rgba: [0.293, 0.827, 0.843, 1]
    grasp_types: auto
- name: shape_020_ball
  mass: 1.353
  friction: 0.83
  parts:
  - name: body
    geom: sphere
    size: [0.0743]
    pos: [0.0, 0.0, 0.0743]
    rgba: [0.334, 0.214, 0.842, 1]
    grasp_types: auto
- name: shape_021_ellipsoid
  mass: 0.484
  friction: 0.86
  parts:
  - name: body
    geom: ellipsoid
    size: [0.0821, 0.0525, 0.0382]
    pos: [0.0, 0.0, 0.0382]
    rgba: [0.825, 0.272, 0.177, 1]
    grasp_types: auto
- name: shape_022_mug
  mass: 0.088
  friction: 0.99
  parts:
  - name: body
    geom: cylinder
    size: [0.0285, 0.0419]
    pos: [0.0, 0.0, 0.0419]
    rgba: [0.225, 0.523, 0.521, 1]
    grasp_types: auto
  - name: handle
    geom: capsule
    size: [0.0084, 0.0282]
    pos: [0.0486, 0.0, 0.0419]
    rgba: [0.225, 0.523, 0.521, 1]
    grasp_types: auto
  - name: handle_top
    geom: capsule
    size: [0.0084, 0.0185]
    pos: [0.0386, 0.0, 0.0701]
    quat: [0.707107, 0.0, 0.707107, 0.0]
    rgba: [0.225, 0.523, 0.521, 1]
    grasp_types: auto
  - name: handle_bottom
    geom: capsule
    size: [0.0084, 0.0185]
    pos: [0.0386, 0.0, 0.0137]
    quat: [0.707107, 0.0, 0.707107, 0.0]
    rgba: [0.225, 0.523, 0.521, 1]
    grasp_types: auto
- name: shape_023_tool
  mass: 0.12
  friction: 0.79
  parts:
  - name: handle
    geom: capsule
    size: [0.0112, 0.0403]
    pos: [0.0, 0.0, 0.0112]
    quat: [0.707107, 0.0, 0.707107, 0.0]
    rgba: [0.338, 0.219, 0.655, 1]
    grasp_types: auto
  - name: head
    geom: cylinder
    size: [0.0392, 0.0258]
    pos: [0.0717, 0.0, 0.0392]
    quat: [0.707107, 0.707107, 0, 0]
    rgba: [0.338, 0.219, 0.655, 1]
    grasp_types: auto
- name: shape_024_pan
  mass: 0.725
  friction: 0.86
  parts:
  - name: body
    geom: cylinder
    size: [0.0847, 0.0471]
    pos: [0.0, 0.0, 0.0471]
    rgba: [0.72, 0.21, 0.399, 1]
    grasp_types: auto
  - name: handle
    geom: capsule
    size: [0.0074, 0.06]
    pos: [0.1447, 0.0, 0.0471]
    quat: [0.707107, 0.0, 0.707107, 0.0]
    rgba: [0.72, 0.21, 0.399, 1]
    grasp_types: auto
- name: shape_025_jar
  mass: 0.084
  friction: 0.54
  parts:
  - name: body
    geom: cylinder
    size: [0.027, 0.0396]
    pos: [0.0, 0.0, 0.0396]
    rgba: [0.871, 0.739, 0.874, 1]
    grasp_types: auto
  - name: lid
    geom: cylinder
    size: [0.0318, 0.0067]
    pos: [0.0, 0.0, 0.0859]
    rgba: [0.871, 0.739, 0.874, 1]
    grasp_types: auto
- name: shape_026_dumbbell
  mass: 0.219
  friction: 0.73
  parts:
  - name: bar
    geom: capsule
    size: [0.0065, 0.0779]
    pos: [0.0, 0.0, 0.0322]
    quat: [0.707107, 0.0, 0.707107, 0.0]
    rgba: [0.197, 0.656, 0.336, 1]
    grasp_types: auto
  - name: end_a
    geom: sphere
    size: [0.0322]
    pos: [-0.0779, 0.0, 0.0322]
    rgba: [0.197, 0.656, 0.336, 1]
    grasp_types: auto
  - name: end_b
    geom: sphere
    size: [0.0322]
    pos: [0.0779, 0.0, 0.0322]
    rgba: [0.197, 0.656, 0.336, 1]
    grasp_types: auto
- name: shape_027_plate
  mass: 0.301
  friction: 0.74
  parts:
  - name: body
    geom: cylinder
    size: [0.0755, 0.0107]
    pos: [0.0, 0.0, 0.0107]
    rgba: [0.133, 0.571, 0.228, 1]
    grasp_types: auto
- name: shape_028_stacked
  mass: 0.557
  friction: 0.96
  parts:
  - name: base
    geom: box
    size: [0.0788, 0.0258, 0.0281]
    pos: [0.0, 0.0, 0.0281]
    rgba: [0.483, 0.782, 0.593, 1]
    grasp_types: auto
  - name: top
    geom: sphere
    size: [0.0436]
    pos: [0.0, 0.0, 0.0998]
    rgba: [0.483, 0.782, 0.593, 1]
    grasp_types: auto
- name: shape_029_lying_can
  mass: 0.121
  friction: 0.74
  parts:
  - name: body
    geom: cylinder
    size: [0.0162, 0.0955]
    pos: [0.0, 0.0, 0.0162]
    quat: [0.707107, 0.0, 0.707107, 0.0]
    rgba: [0.394, 0.343, 0.945, 1]
    grasp_types: auto
- name: shape_030_can
  mass: 0.303
  friction: 0.66
  parts:
  - name: body
    geom: cylinder
    size: [0.0237, 0.1103]
    pos: [0.0, 0.0, 0.1103]
    rgba: [0.128, 0.688, 0.76, 1]
    grasp_types: auto
- name: shape_031_bottle
  mass: 0.457
  friction: 0.57
  parts:
  - name: body
    geom: cylinder
    size: [0.0382, 0.0597]
    pos: [0.0, 0.0, 0.0597]
    rgba: [0.416, 0.05, 0.72, 1]
    grasp_types: auto
  - name: neck
    geom: cylinder
    size: [0.0103, 0.0169]
    pos: [0.0, 0.0, 0.1363]
    rgba: [0.416, 0.05, 0.72, 1]
    grasp_types: auto
  - name: cap
    geom: cylinder
    size: [0.0124, 0.0055]
    pos: [0.0, 0.0, 0.1587]
    rgba: [0.416, 0.05, 0.72, 1]
    grasp_types: auto
- name: shape_032_box
  mass: 1.5
  friction: 0.75
  parts:
  - name: body
    geom: box
    size: [0.0538, 0.0739, 0.1142]
    pos: [0.0, 0.0, 0.0]
    rgba: [0.809, 0.432, 0.932, 1]
    grasp_types: auto
- name: shape_033_flat_box
  mass: 0.349
  friction: 0.79
  parts:
  - name: body
    geom: box
    size: [0.0913, 0.0849, 0.0074]
    pos: [0.0, 0.0, 0.0]
    rgba: [0.827, 0.681, 0.315, 1]
    grasp_types: auto
- name: shape_034_rod
  mass: 0.01
  friction: 0.56
  parts:
  - name: body
    geom: capsule
    size: [0.0048, 0.0671]
    pos: [0.0, 0.0, 0.0048]
    quat: [0.707107, 0.0, 0.707107, 0.0]
    rgba: [0.479, 0.436, 0.431, 1]
    grasp_types: auto
- name: shape_035_ball
  mass: 0.797
  friction: 0.52
  parts:
  - name: body
    geom: sphere
    size: [0.0664]
    pos: [0.0, 0.0, 0.0664]
    rgba: [0.666, 0.791, 0.857, 1]
    grasp_types: auto
- name: shape_036_ellipsoid
  mass: 0.124
  friction: 0.59
  parts:
  - name: body
    geom: ellipsoid
    size: [0.0477, 0.0277, 0.0439]
    pos: [0.0, 0.0, 0.0439]
    rgba: [0.529, 0.782, 0.947, 1]
    grasp_types: auto
- name: shape_037_mug
  mass: 0.35
  friction: 0.78
  parts:
  - name: body
    geom: cylinder
    size: [0.034, 0.0568]
    pos: [0.0, 0.0, 0.0568]
    rgba: [0.704, 0.302, 0.222, 1]
    grasp_types: auto
  - name: handle
    geom: capsule
    size: [0.0057, 0.0306]
    pos: [0.0546, 0.0, 0.0568]
    rgba: [0.704, 0.302, 0.222, 1]
    grasp_types: auto
  - name: handle_top
    geom: capsule
    size: [0.0057, 0.016]
    pos: [0.0443, 0.0, 0.0874]
    quat: [0.707107, 0.0, 0.707107, 0.0]
    rgba: [0.704, 0.302, 0.222, 1]
    grasp_types: auto
  - name: handle_bottom
    geom: capsule
    size: [0.0057, 0.016]
    pos: [0.0443, 0.0, 0.0262]
    quat: [0.707107, 0.0, 0.707107, 0.0]
    rgba: [0.704, 0.302, 0.222, 1]
    grasp_types: auto
- name: shape_038_tool
  mass: 0.073
  friction: 0.6
  parts:
  - name: handle
    geom: capsule
    size: [0.0102, 0.0993]
    pos: [0.0, 0.0, 0.0102]
    quat: [0.707107, 0.0, 0.707107, 0.0]
    rgba: [0.657, 0.377, 0.347, 1]
    grasp_types: auto
  - name: head
    geom: ellipsoid
    size: [0.0322, 0.017, 0.0064]
    pos: [0.1251, 0.0, 0.0064]
    rgba: [0.657, 0.377, 0.347, 1]
    grasp_types: auto
- name: shape_039_pan
  mass: 0.276
  friction: 0.51
  parts:
  - name: body
    geom: cylinder
    size: [0.0783, 0.0104]
    pos: [0.0, 0.0, 0.0104]
    rgba: [0.76, 0.551, 0.25, 1]
    grasp_types: auto
  - name: handle
    geom: capsule
    size: [0.0079, 0.0819]
    pos: [0.1602, 0.0, 0.0104]
    quat: [0.707107, 0.0, 0.707107, 0.0]
    rgba: [0.76, 0.551, 0.25, 1]
    grasp_types: auto
- name: shape_040_jar
  mass: 0.488
  friction: 1.0
  parts:
  - name: body
    geom: cylinder
    size: [0.0467, 0.0575]
    pos: [0.0, 0.0, 0.0575]
    rgba: [0.116, 0.272, 0.567, 1]
    grasp_types: auto
  - name: lid
    geom: cylinder
    size: [0.0499, 0.0078]
    pos: [0.0, 0.0, 0.1228]
    rgba: [0.116, 0.272, 0.567, 1]
    grasp_types: auto
- name: shape_041_dumbbell
  mass: 0.127
  friction: 0.62
  parts:
  - name: bar
    geom: capsule
    size: [0.0166, 0.0355]
    pos: [0.0, 0.0, 0.0376]
    quat: [0.707107, 0.0, 0.707107, 0.0]
    rgba: [0.331, 0.694, 0.861, 1]
    grasp_types: auto
  - name: end_a
    geom: cylinder
    size: [0.0376, 0.0096]
    pos: [-0.0355, 0.0, 0.0376]
    quat: [0.707107, 0.0, 0.707107, 0.0]
    rgba: [0.331, 0.694, 0.861, 1]
    grasp_types: auto
  - name: end_b
    geom: cylinder
    size: [0.0376, 0.0096]
    pos: [0.0355, 0.0, 0.0376]
    quat: [0.707107, 0.0, 0.707107, 0.0]
    rgba: [0.331, 0.694, 0.861, 1]
    grasp_types: auto
- name: shape_042_plate
  mass: 0.189
  friction: 0.79
  parts:
  - name: body
    geom: cylinder
    size: [0.112, 0.0077]
    pos: [0.0, 0.0, 0.0077]
    rgba: [0.479, 0.281, 0.115, 1]
    grasp_types: auto
- name: shape_043_stacked
  mass: 0.105
  friction: 0.54
  parts:
  - name: base
    geom: box
    size: [0.0261, 0.0773, 0.0061]
    pos: [0.0, 0.0, 0.0061]
    rgba: [0.259, 0.724, 0.629, 1]
    grasp_types: auto
  - name: top
    geom: cylinder
    size: [0.0137, 0.0377]
    pos: [0.0, 0.0, 0.0499]
    rgba: [0.259, 0.724, 0.629, 1]
    grasp_types: auto
- name: shape_044_lying_can
  mass: 0.176
  friction: 0.58
  parts:
  - name: body
    geom: cylinder
    size: [0.0229, 0.0617]
    pos: [0.0, 0.0, 0.0229]
    quat: [0.707107, 0.0, 0.707107, 0.0]
    rgba: [0.434, 0.087, 0.225, 1]
    grasp_types: auto
- name: shape_045_can
  mass: 0.986
  friction: 0.92
  parts:
  - name: body
    geom: cylinder
    size: [0.0473, 0.099]
    pos: [0.0, 0.0, 0.099]
    rgba: [0.402, 0.47, 0.792, 1]
    grasp_types: auto
- name: shape_046_bottle
  mass: 0.336
  friction: 0.97
  parts:
  - name: body
    geom: cylinder
    size: [0.037, 0.0862]
    pos: [0.0, 0.0, 0.0862]
    rgba: [0.128, 0.433, 0.407, 1]
    grasp_types: auto
  - name: neck
    geom: cylinder
    size: [0.0151, 0.028]
    pos: [0.0, 0.0, 0.2004]
    rgba: [0.128, 0.433, 0.407, 1]
    grasp_types: auto
  - name: cap
    geom: cylinder
    size: [0.0164, 0.0096]
    pos: [0.0, 0.0, 0.238]
    rgba: [0.128, 0.433, 0.407, 1]
    grasp_types: auto
- name: shape_047_box
  mass: 0.01
  friction: 0.79
  parts:
  - name: body
    geom: box
    size: [0.0103, 0.0081, 0.0192]
    pos: [0.0, 0.0, 0.0]
    rgba: [0.942, 0.288, 0.798, 1]
    grasp_types: auto
- name: shape_048_flat_box
  mass: 0.954
  friction: 0.94
  parts:
  - name: body
    geom: box
    size: [0.1379, 0.0584, 0.0193]
    pos: [0.0, 0.0, 0.0]
    rgba: [0.567, 0.935, 0.803, 1]
    grasp_types: auto
- name: shape_049_rod
  mass: 0.042
  friction: 0.77
  parts:
  - name: body
    geom: cylinder
    size: [0.0127, 0.0641]
    pos: [0.0, 0.0, 0.0127]
    quat: [0.707107, 0.0, 0.707107, 0.0]
    rgba: [0.254, 0.75, 0.203, 1]
    grasp_types: auto
- name: shape_050_ball
  mass: 0.159
  friction: 0.81
  parts:
  - name: body
    geom: sphere
    size: [0.0411]
    pos: [0.0, 0.0, 0.0411]
    rgba: [0.734, 0.149, 0.612, 1]
    grasp_types: auto
- name: shape_051_ellipsoid
  mass: 0.089
  friction: 0.85
  parts:
  - name: body
    geom: ellipsoid
    size: [0.0459, 0.0285, 0.0372]
    pos: [0.0, 0.0, 0.0372]
    rgba: [0.518, 0.467, 0.308, 1]
    grasp_types: auto
- name: shape_052_mug
  mass: 0.208
  friction: 0.58
  parts:
  - name: body
    geom: cylinder
    size: [0.0433, 0.0354]
    pos: [0.0, 0.0, 0.0354]
    rgba: [0.807, 0.488, 0.478, 1]
    grasp_types: auto
  - name: handle
    geom: capsule
    size: [0.0088, 0.0233]
    pos: [0.0655, 0.0, 0.0354]
    rgba: [0.807, 0.488, 0.478, 1]
    grasp_types: auto
  - name: handle_top
    geom: capsule
    size: [0.0088, 0.0199]
    pos: [0.0544, 0.0, 0.0587]
    quat: [0.707107, 0.0, 0.707107, 0.0]
    rgba: [0.807, 0.488, 0.478, 1]
    grasp_types: auto
  - name: handle_bottom
    geom: capsule
    size: [0.0088, 0.0199]
    pos: [0.0544, 0.0, 0.0121]
    quat: [0.707107, 0.0, 0.707107, 0.0]
    rgba: [0.807, 0.488, 0.478, 1]
    grasp_types: auto
- name: shape_053_tool
  mass: 0.168
  friction: 0.95
  parts:
  - name: handle
    geom: capsule
    size: [0.0131, 0.094]
    pos: [0.0, 0.0, 0.0131]
    quat: [0.707107, 0.0, 0.707107, 0.0]
    rgba: [0.893, 0.399, 0.198, 1]
    grasp_types: auto
  - name: head
    geom: box
    size: [0.0167, 0.0411, 0.0168]
    pos: [0.1074, 0.0, 0.0168]
    rgba: [0.893, 0.399, 0.198, 1]
    grasp_types: auto
- name: shape_054_pan
  mass: 0.184
  friction: 0.91
  parts:
  - name: body
    geom: cylinder
    size: [0.0522, 0.0138]
    pos: [0.0, 0.0, 0.0138]
    rgba: [0.596, 0.222, 0.156, 1]
    grasp_types: auto
  - name: handle
    geom: capsule
    size: [0.0114, 0.0758]
    pos: [0.128, 0.0, 0.0138]
    quat: [0.707107, 0.0, 0.707107, 0.0]
    rgba: [0.596, 0.222, 0.156, 1]
    grasp_types: auto
- name: shape_055_jar
  mass: 0.102
  friction: 0.65
  parts:
  - name: body
    geom: cylinder
    size: [0.0302, 0.0273]
    pos: [0.0, 0.0, 0.0273]
    rgba: [0.111, 0.746, 0.789, 1]
    grasp_types: auto
  - name: lid
    geom: cylinder
    size: [0.0329, 0.0049]
    pos: [0.0, 0.0, 0.0595]
    rgba: [0.111, 0.746, 0.789, 1]
    grasp_types: auto
- name: shape_056_dumbbell
  mass: 0.088
  friction: 0.81
  parts:
  - name: bar
    geom: capsule
    size: [0.0081, 0.0446]
    pos: [0.0, 0.0, 0.03]
    quat: [0.707107, 0.0, 0.707107, 0.0]
    rgba: [0.624, 0.658, 0.552, 1]
    grasp_types: auto
  - name: end_a
    geom: cylinder
    size: [0.03, 0.0128]
    pos: [-0.0446, 0.0, 0.03]
    quat: [0.707107, 0.0, 0.707107, 0.0]
    rgba: [0.624, 0.658, 0.552, 1]
    grasp_types: auto
  - name: end_b
    geom: cylinder
    size: [0.03, 0.0128]
    pos: [0.0446, 0.0, 0.03]
    quat: [0.707107, 0.0, 0.707107, 0.0]
    rgba: [0.624, 0.658, 0.552, 1]
    grasp_types: auto
- name: shape_057_plate
  mass: 0.154
  friction: 0.69
  parts:
  - name: body
    geom: cylinder
    size: [0.084, 0.0052]
    pos: [0.0, 0.0, 0.0052]
    rgba: [0.323, 0.541, 0.601, 1]
    grasp_types: auto
- name: shape_058_stacked
  mass: 0.329
  friction: 0.51
  parts:
  - name: base
    geom: box
    size: [0.0438, 0.0784, 0.0108]
    pos: [0.0, 0.0, 0.0108]
    rgba: [0.123, 0.838, 0.898, 1]
    grasp_types: auto
  - name: top
    geom: sphere
    size: [0.0466]
    pos: [0.0, 0.0, 0.0682]
    rgba: [0.123, 0.838, 0.898, 1]
    grasp_types: auto
- name: shape_059_lying_can
  mass: 0.115
  friction: 0.76
  parts:
  - name: body
    geom: cylinder
    size: [0.0268, 0.0386]
    pos: [0.0, 0.0, 0.0268]
    quat: [0.707107, 0.0, 0.707107, 0.0]
    rgba: [0.924, 0.858, 0.915, 1]
    grasp_types: auto
- name: shape_060_can
  mass: 0.717
  friction: 0.75
  parts:
  - name: body
    geom: cylinder
    size: [0.0458, 0.0712]
    pos: [0.0, 0.0, 0.0712]
    rgba: [0.274, 0.891, 0.446, 1]
    grasp_types: auto
- name: shape_061_bottle
  mass: 0.169
  friction: 0.74
  parts:
  - name: body
    geom: cylinder
    size: [0.0232, 0.0631]
    pos: [0.0, 0.0, 0.0631]
    rgba: [0.736, 0.603, 0.342, 1]
    grasp_types: auto
  - name: neck
    geom: cylinder
    size: [0.0119, 0.012]
    pos: [0.0, 0.0, 0.1382]
    rgba: [0.736, 0.603, 0.342, 1]
    grasp_types: auto
  - name: cap
    geom: cylinder
    size: [0.0129, 0.0073]
    pos: [0.0, 0.0, 0.1575]
    rgba: [0.736, 0.603, 0.342, 1]
    grasp_types: auto
- name: shape_062_box
  mass: 1.5
  friction: 0.76
  parts:
  - name: body
    geom: box
    size: [0.1198, 0.0654, 0.0759]
    pos: [0.0, 0.0, 0.0]
    rgba: [0.284, 0.187, 0.229, 1]
    grasp_types: auto
- name: shape_063_flat_box
  mass: 0.179
  friction: 0.57
  parts:
  - name: body
    geom: box
    size: [0.0296, 0.0659, 0.0156]
    pos: [0.0, 0.0, 0.0]
    rgba: [0.334, 0.507, 0.585, 1]
    grasp_types: auto
- name: shape_064_rod
  mass: 0.014
  friction: 0.62
  parts:
  - name: body
    geom: cylinder
    size: [0.0067, 0.1051]
    pos: [0.0, 0.0, 0.0067]
    quat: [0.707107, 0.0, 0.707107, 0.0]
    rgba: [0.86, 0.453, 0.416, 1]
    grasp_types: auto
- name: shape_065_ball
  mass: 0.182
  friction: 0.78
  parts:
  - name: body
    geom: sphere
    size: [0.0395]
    pos: [0.0, 0.0, 0.0395]
    rgba: [0.288, 0.826, 0.294, 1]
    grasp_types: auto
- name: shape_066_ellipsoid
  mass: 0.07
  friction: 0.58
  parts:
  - name: body
    geom: ellipsoid
    size: [0.0398, 0.0497, 0.0136]
    pos: [0.0, 0.0, 0.0136]
    rgba: [0.185, 0.16, 0.119, 1]
    grasp_types: auto
- name: shape_067_mug
  mass: 0.376
  friction: 0.71
  parts:
  - name: body
    geom: cylinder
    size: [0.0472, 0.0306]
    pos: [0.0, 0.0, 0.0306]
    rgba: [0.37, 0.251, 0.304, 1]
    grasp_types: auto
  - name: handle
    geom: capsule
    size: [0.0054, 0.0173]
    pos: [0.0657, 0.0, 0.0306]
    rgba: [0.37, 0.251, 0.304, 1]
    grasp_types: auto
  - name: handle_top
    geom: capsule
    size: [0.0054, 0.0146]
    pos: [0.0565, 0.0, 0.0479]
    quat: [0.707107, 0.0, 0.707107, 0.0]
    rgba: [0.37, 0.251, 0.304, 1]
    grasp_types: auto
  - name: handle_bottom
    geom: capsule
    size: [0.0054, 0.0146]
    pos: [0.0565, 0.0, 0.0133]
    quat: [0.707107, 0.0, 0.707107, 0.0]
    rgba: [0.37, 0.251, 0.304, 1]
    grasp_types: auto
- name: shape_068_tool
  mass: 0.067
  friction: 0.57
  parts:
  - name: handle
    geom: capsule
    size: [0.0092, 0.0742]
    pos: [0.0, 0.0, 0.0092]
    quat: [0.707107, 0.0, 0.707107, 0.0]
    rgba: [0.574, 0.712, 0.766, 1]
    grasp_types: auto
  - name: head
    geom: cylinder
    size: [0.0287, 0.0115]
    pos: [0.0972, 0.0, 0.0287]
    quat: [0.707107, 0.707107, 0, 0]
    rgba: [0.574, 0.712, 0.766, 1]
    grasp_types: auto
- name: shape_069_pan
  mass: 0.232
  friction: 0.85
  parts:
  - name: body
    geom: cylinder
    size: [0.0538, 0.0168]
    pos: [0.0, 0.0, 0.0168]
    rgba: [0.856, 0.464, 0.73, 1]
    grasp_types: auto
  - name: handle
    geom: capsule
    size: [0.0142, 0.0587]
    pos: [0.1125, 0.0, 0.0168]
    quat: [0.707107, 0.0, 0.707107, 0.0]
    rgba: [0.856, 0.464, 0.73, 1]
    grasp_types: auto
- name: shape_070_jar
  mass: 0.365
  friction: 0.79
  parts:
  - name: body
    geom: cylinder
    size: [0.033, 0.0704]
    pos: [0.0, 0.0, 0.0704]
    rgba: [0.699, 0.659, 0.641, 1]
    grasp_types: auto
  - name: lid
    geom: cylinder
    size: [0.0346, 0.004]
    pos: [0.0, 0.0, 0.1448]
    rgba: [0.699, 0.659, 0.641, 1]
    grasp_types: auto
- name: shape_071_dumbbell
  mass: 0.027
  friction: 0.81
  parts:
  - name: bar
    geom: capsule
    size: [0.0068, 0.0626]
    pos: [0.0, 0.0, 0.0151]
    quat: [0.707107, 0.0, 0.707107, 0.0]
    rgba: [0.429, 0.391, 0.157, 1]
    grasp_types: auto
  - name: end_a
    geom: sphere
    size: [0.0151]
    pos: [-0.0626, 0.0, 0.0151]
    rgba: [0.429, 0.391, 0.157, 1]
    grasp_types: auto
  - name: end_b
    geom: sphere
    size: [0.0151]
    pos: [0.0626, 0.0, 0.0151]
    rgba: [0.429, 0.391, 0.157, 1]
    grasp_types: auto
- name: shape_072_plate
  mass: 0.171
  friction: 0.71
  parts:
  - name: body
    geom: cylinder
    size: [0.0642, 0.0094]
    pos: [0.0, 0.0, 0.0094]
    rgba: [0.258, 0.179, 0.724, 1]
    grasp_types: auto
- name: shape_073_stacked
  mass: 0.152
  friction: 0.64
  parts:
  - name: base
    geom: box
    size: [0.0242, 0.0502, 0.0192]
    pos: [0.0, 0.0, 0.0192]
    rgba: [0.67, 0.37, 0.874, 1]
    grasp_types: auto
  - name: top
    geom: sphere
    size: [0.0156]
    pos: [0.0, 0.0, 0.054]
    rgba: [0.67, 0.37, 0.874, 1]
    grasp_types: auto
- name: shape_074_lying_can
  mass: 0.259
  friction: 0.73
  parts:
  - name: body
    geom: cylinder
    size: [0.0464, 0.0311]
    pos: [0.0, 0.0, 0.0464]
    quat: [0.707107, 0.0, 0.707107, 0.0]
    rgba: [0.216, 0.268, 0.709, 1]
    grasp_types: auto
- name: shape_075_can
  mass: 0.092
  friction: 0.94
  parts:
  - name: body
    geom: cylinder
    size: [0.0172, 0.0872]
    pos: [0.0, 0.0, 0.0872]
    rgba: [0.155, 0.273, 0.776, 1]
    grasp_types: auto
- name: shape_076_bottle
  mass: 0.516
  friction: 0.94
  parts:
  - name: body
    geom: cylinder
    size: [0.0326, 0.0932]
    pos: [0.0, 0.0, 0.0932]
    rgba: [0.475, 0.79, 0.206, 1]
    grasp_types: auto
  - name: neck
    geom: cylinder
    size: [0.0091, 0.0149]
    pos: [0.0, 0.0, 0.2013]
    rgba: [0.475, 0.79, 0.206, 1]
    grasp_types: auto
  - name: cap
    geom: cylinder
    size: [0.0108, 0.0077]
    pos: [0.0, 0.0, 0.2239]
    rgba: [0.475, 0.79, 0.206, 1]
    grasp_types: auto
- name: shape_077_box
  mass: 0.01
  friction: 0.74
  parts:
  - name: body
    geom: box
    size: [0.0098, 0.0082, 0.0177]
    pos: [0.0, 0.0, 0.0]
    rgba: [0.411, 0.923, 0.114, 1]
    grasp_types: auto
- name: shape_078_flat_box
  mass: 0.034
  friction: 0.73
  parts:
  - name: body
    geom: box
    size: [0.026, 0.03, 0.0062]
    pos: [0.0, 0.0, 0.0]
    rgba: [0.269, 0.315, 0.428, 1]
    grasp_types: auto
- name: shape_079_rod
  mass: 0.12
  friction: 0.9
  parts:
  - name: body
    geom: capsule
    size: [0.0228, 0.0416]
    pos: [0.0, 0.0, 0.0228]
    quat: [0.707107, 0.0, 0.707107, 0.0]
    rgba: [0.075, 0.649, 0.248, 1]
    grasp_types: auto
- name: shape_080_ball
  mass: 0.017
  friction: 0.54
  parts:
  - name: body
    geom: sphere
    size: [0.022]
    pos: [0.0, 0.0, 0.022]
    rgba: [0.271, 0.703, 0.478, 1]
    grasp_types: auto
- name: shape_081_ellipsoid
  mass: 0.279
  friction: 0.93
  parts:
  - name: body
    geom: ellipsoid
    size: [0.0505, 0.0467, 0.0493]
    pos: [0.0, 0.0, 0.0493]
    rgba: [0.509, 0.188, 0.253, 1]
    grasp_types: auto
- name: shape_082_mug
  mass: 0.321
  friction: 0.7
  parts:
  - name: body
    geom: cylinder
    size: [0.0417, 0.0378]
    pos: [0.0, 0.0, 0.0378]
    rgba: [0.436, 0.803, 0.063, 1]
    grasp_types: auto
  - name: handle
    geom: capsule
    size: [0.0074, 0.03]
    pos: [0.0596, 0.0, 0.0378]
    rgba: [0.436, 0.803, 0.063, 1]
    grasp_types: auto
  - name: handle_top
    geom: capsule
    size: [0.0074, 0.0163]
    pos: [0.0507, 0.0, 0.0678]
    quat: [0.707107, 0.0, 0.707107, 0.0]
    rgba: [0.436, 0.803, 0.063, 1]
    grasp_types: auto
  - name: handle_bottom
    geom: capsule
    size: [0.0074, 0.0163]
    pos: [0.0507, 0.0, 0.0078]
    quat: [0.707107, 0.0, 0.707107, 0.0]
    rgba: [0.436, 0.803, 0.063, 1]
    grasp_types: auto
- name: shape_083_tool
  mass: 0.035
  friction: 0.98
  parts:
  - name: handle
    geom: capsule
    size: [0.0104, 0.0489]
    pos: [0.0, 0.0, 0.0104]
    quat: [0.707107, 0.0, 0.707107, 0.0]
    rgba: [0.823, 0.47, 0.797, 1]
    grasp_types: auto
  - name: head
    geom: ellipsoid
    size: [0.0187, 0.0219, 0.0114]
    pos: [0.0639, 0.0, 0.0114]
    rgba: [0.823, 0.47, 0.797, 1]
    grasp_types: auto
- name: shape_084_pan
  mass: 1.157
  friction: 0.69
  parts:
  - name: body
    geom: cylinder
    size: [0.0936, 0.0434]
    pos: [0.0, 0.0, 0.0434]
    rgba: [0.16, 0.162, 0.605, 1]
    grasp_types: auto
  - name: handle
    geom: capsule
    size: [0.0144, 0.0767]
    pos: [0.1703, 0.0, 0.0434]
    quat: [0.707107, 0.0, 0.707107, 0.0]
    rgba: [0.16, 0.162, 0.605, 1]
    grasp_types: auto
- name: shape_085_jar
  mass: 0.206
  friction: 0.87
  parts:
  - name: body
    geom: cylinder
    size: [0.0291, 0.0607]
    pos: [0.0, 0.0, 0.0607]
    rgba: [0.515, 0.406, 0.761, 1]
    grasp_types: auto
  - name: lid
    geom: cylinder
    size: [0.0337, 0.0046]
    pos: [0.0, 0.0, 0.126]
    rgba: [0.515, 0.406, 0.761, 1]
    grasp_types: auto
- name: shape_086_dumbbell
  mass: 0.127
  friction: 0.82
  parts:
  - name: bar
    geom: capsule
    size: [0.0112, 0.0879]
    pos: [0.0, 0.0, 0.0266]
    quat: [0.707107, 0.0, 0.707107, 0.0]
    rgba: [0.214, 0.754, 0.295, 1]
    grasp_types: auto
  - name: end_a
    geom: cylinder
    size: [0.0266, 0.0139]
    pos: [-0.0879, 0.0, 0.0266]
    quat: [0.707107, 0.0, 0.707107, 0.0]
    rgba: [0.214, 0.754, 0.295, 1]
    grasp_types: auto
  - name: end_b
    geom: cylinder
    size: [0.0266, 0.0139]
    pos: [0.0879, 0.0, 0.0266]
    quat: [0.707107, 0.0, 0.707107, 0.0]
    rgba: [0.214, 0.754, 0.295, 1]
    grasp_types: auto
- name: shape_087_plate
  mass: 0.043
  friction: 0.63
  parts:
  - name: body
    geom: cylinder
    size: [0.0514, 0.0032]
    pos: [0.0, 0.0, 0.0032]
    rgba: [0.938, 0.786, 0.161, 1]
    grasp_types: auto
- name: shape_088_stacked
  mass: 0.339
  friction: 0.87
  parts:
  - name: base
    geom: box
    size: [0.0282, 0.0584, 0.0194]
    pos: [0.0, 0.0, 0.0194]
    rgba: [0.173, 0.723, 0.473, 1]
    grasp_types: auto
  - name: top
    geom: sphere
    size: [0.0468]
    pos: [0.0, 0.0, 0.0856]
    rgba: [0.173, 0.723, 0.473, 1]
    grasp_types: auto
- name: shape_089_lying_can
  mass: 0.241
  friction: 0.91
  parts:
  - name: body
    geom: cylinder
    size: [0.0415, 0.0469]
    pos: [0.0, 0.0, 0.0415]
    quat: [0.707107, 0.0, 0.707107, 0.0]
    rgba: [0.189, 0.943, 0.877, 1]
    grasp_types: auto
- name: shape_090_can
  mass: 0.094
  friction: 0.68
  parts:
  - name: body
    geom: cylinder
    size: [0.0139, 0.1181]
    pos: [0.0, 0.0, 0.1181]
    rgba: [0.747, 0.227, 0.316, 1]
    grasp_types: auto
- name: shape_091_bottle
  mass: 0.58
  friction: 0.62
  parts:
  - name: body
    geom: cylinder
    size: [0.0363, 0.0798]
    pos: [0.0, 0.0, 0.0798]
    rgba: [0.195, 0.368, 0.061, 1]
    grasp_types: auto
  - name: neck
    geom: cylinder
    size: [0.0092, 0.0215]
    pos: [0.0, 0.0, 0.1811]
    rgba: [0.195, 0.368, 0.061, 1]
    grasp_types: auto
  - name: cap
    geom: cylinder
    size: [0.0102, 0.0055]
    pos: [0.0, 0.0, 0.2081]
    rgba: [0.195, 0.368, 0.061, 1]
    grasp_types: auto
- name: shape_092_box
  mass: 0.266
  friction: 0.68
  parts:
  - name: body
    geom: box
    size: [0.0166, 0.0221, 0.1022]
    pos: [0.0, 0.0, 0.0]
    rgba: [0.367, 0.438, 0.319, 1]
    grasp_types: auto
- name: shape_093_flat_box
  mass: 0.065
  friction: 1.0
  parts:
  - name: body
    geom: box
    size: [0.0237, 0.0523, 0.0117]
    pos: [0.0, 0.0, 0.0]
    rgba: [0.385, 0.24, 0.418, 1]
    grasp_types: auto
- name: shape_094_rod
  mass: 0.128
  friction: 0.66
  parts:
  - name: body
    geom: capsule
    size: [0.0193, 0.0909]
    pos: [0.0, 0.0, 0.0193]
    quat: [0.707107, 0.0, 0.707107, 0.0]
    rgba: [0.669, 0.733, 0.118, 1]
    grasp_types: auto
- name: shape_095_ball
  mass: 0.149
  friction: 0.51
  parts:
  - name: body
    geom: sphere
    size: [0.0341]
    pos: [0.0, 0.0, 0.0341]
    rgba: [0.638, 0.213, 0.473, 1]
    grasp_types: auto
- name: shape_096_ellipsoid
  mass: 0.023
  friction: 0.71
  parts:
  - name: body
    geom: ellipsoid
    size: [0.0226, 0.0182, 0.0207]
    pos: [0.0, 0.0, 0.0207]
    rgba: [0.832, 0.444, 0.845, 1]
    grasp_types: auto
- name: shape_097_mug
  mass: 0.296
  friction: 0.95
  parts:
  - name: body
    geom: cylinder
    size: [0.0305, 0.0603]
    pos: [0.0, 0.0, 0.0603]
    rgba: [0.163, 0.868, 0.413, 1]
    grasp_types: auto
  - name: handle
    geom: capsule
    size: [0.0067, 0.0325]
    pos: [0.0451, 0.0, 0.0603]
    rgba: [0.163, 0.868, 0.413, 1]
    grasp_types: auto
  - name: handle_top
    geom: capsule
    size: [0.0067, 0.014]
    pos: [0.0378, 0.0, 0.0928]
    quat: [0.707107, 0.0, 0.707107, 0.0]
    rgba: [0.163, 0.868, 0.413, 1]
    grasp_types: auto
  - name: handle_bottom
    geom: capsule
    size: [0.0067, 0.014]
    pos: [0.0378, 0.0, 0.0278]
    quat: [0.707107, 0.0, 0.707107, 0.0]
    rgba: [0.163, 0.868, 0.413, 1]
    grasp_types: auto
- name: shape_098_tool
  mass: 0.062
  friction: 0.65
  parts:
  - name: handle
    geom: capsule
    size: [0.0077, 0.0413]
    pos: [0.0, 0.0, 0.0077]
    quat: [0.707107, 0.0, 0.707107, 0.0]
    rgba: [0.222, 0.74, 0.481, 1]
    grasp_types: auto
  - name: head
    geom: box
    size: [0.0292, 0.0204, 0.0169]
    pos: [0.0647, 0.0, 0.0169]
    rgba: [0.222, 0.74, 0.481, 1]
    grasp_types: auto
- name: shape_099_pan
  mass: 0.144
  friction: 0.83
  parts:
  - name: body
    geom: cylinder
    size: [0.0746, 0.0108]
    pos: [0.0, 0.0, 0.0108]
    rgba: [0.727, 0.496, 0.809, 1]
    grasp_types: auto
  - name: handle
    geom: capsule
    size: [0.013, 0.0835]
    pos: [0.1581, 0.0, 0.0108]
    quat: [0.707107, 0.0, 0.707107, 0.0]
    rgba: [0.727, 0.496, 0.809, 1]
    grasp_types: auto
- name: shape_100_jar
  mass: 0.28
  friction: 0.6
  parts:
  - name: body
    geom: cylinder
    size: [0.0489, 0.0366]
    pos: [0.0, 0.0, 0.0366]
    rgba: [0.619, 0.321, 0.616, 1]
    grasp_types: auto
  - name: lid
    geom: cylinder
    size: [0.0535, 0.004]
    pos: [0.0, 0.0, 0.0772]
    rgba: [0.619, 0.321, 0.616, 1]
    grasp_types: auto
- name: shape_101_dumbbell
  mass: 0.159
  friction: 0.92
  parts:
  - name: bar
    geom: capsule
    size: [0.0119, 0.0518]
    pos: [0.0, 0.0, 0.0216]
    quat: [0.707107, 0.0, 0.707107, 0.0]
    rgba: [0.545, 0.685, 0.456, 1]
    grasp_types: auto
  - name: end_a
    geom: cylinder
    size: [0.0216, 0.0257]
    pos: [-0.0518, 0.0, 0.0216]
    quat: [0.707107, 0.0, 0.707107, 0.0]
    rgba: [0.545, 0.685, 0.456, 1]
    grasp_types: auto
  - name: end_b
    geom: cylinder
    size: [0.0216, 0.0257]
    pos: [0.0518, 0.0, 0.0216]
    quat: [0.707107, 0.0, 0.707107, 0.0]
    rgba: [0.545, 0.685, 0.456, 1]
    grasp_types: auto
- name: shape_102_plate
  mass: 0.251
  friction: 0.93
  parts:
  - name: body
    geom: cylinder
    size: [0.1042, 0.0044]
    pos: [0.0, 0.0, 0.0044]
    rgba: [0.072, 0.642, 0.42, 1]
    grasp_types: auto
- name: shape_103_stacked
  mass: 0.237
  friction: 0.94
  parts:
  - name: base
    geom: box
    size: [0.0419, 0.0338, 0.0179]
    pos: [0.0, 0.0, 0.0179]
    rgba: [0.808, 0.57, 0.514, 1]
    grasp_types: auto
  - name: top
    geom: cylinder
    size: [0.0222, 0.06]
    pos: [0.0, 0.0, 0.0958]
    rgba: [0.808, 0.57, 0.514, 1]
    grasp_types: auto
- name: shape_104_lying_can
  mass: 0.156
  friction: 0.76
  parts:
  - name: body
    geom: cylinder
    size: [0.0233, 0.0964]
    pos: [0.0, 0.0, 0.0233]
    quat: [0.707107, 0.0, 0.707107, 0.0]
    rgba: [0.504, 0.127, 0.454, 1]
    grasp_types: auto
- name: shape_105_can
  mass: 0.347
  friction: 0.78
  parts:
  - name: body
    geom: cylinder
    size: [0.0474, 0.0284]
    pos: [0.0, 0.0, 0.0284]
    rgba: [0.478, 0.574, 0.743, 1]
    grasp_types: auto
- name: shape_106_bottle
  mass: 0.528
  friction: 0.95
  parts:
  - name: body
    geom: cylinder
    size: [0.0422, 0.0652]
    pos: [0.0, 0.0, 0.0652]
    rgba: [0.398, 0.312, 0.92, 1]
    grasp_types: auto
  - name: neck
    geom: cylinder
    size: [0.0136, 0.026]
    pos: [0.0, 0.0, 0.1564]
    rgba: [0.398, 0.312, 0.92, 1]
    grasp_types: auto
  - name: cap
    geom: cylinder
    size: [0.0157, 0.0058]
    pos: [0.0, 0.0, 0.1882]
    rgba: [0.398, 0.312, 0.92, 1]
    grasp_types: auto
- name: shape_107_box
  mass: 0.043
  friction: 0.67
  parts:
  - name: body
    geom: box
    size: [0.0178, 0.0256, 0.0372]
    pos: [0.0, 0.0, 0.0]
    rgba: [0.369, 0.461, 0.589, 1]
    grasp_types: auto
- name: shape_108_flat_box
  mass: 0.046
  friction: 0.69
  parts:
  - name: body
    geom: box
    size: [0.02, 0.0375, 0.0095]
    pos: [0.0, 0.0, 0.0]
    rgba: [0.134, 0.268, 0.774, 1]
    grasp_types: auto
- name: shape_109_rod
  mass: 0.035
  friction: 0.58
  parts:
  - name: body
    geom: cylinder
    size: [0.0178, 0.0577]
    pos: [0.0, 0.0, 0.0178]
    quat: [0.707107, 0.0, 0.707107, 0.0]
    rgba: [0.541, 0.446, 0.641, 1]
    grasp_types: auto
- name: shape_110_ball
  mass: 0.028
  friction: 0.54
  parts:
  - name: body
    geom: sphere
    size: [0.0206]
    pos: [0.0, 0.0, 0.0206]
    rgba: [0.663, 0.686, 0.663, 1]
    grasp_types: auto
- name: shape_111_ellipsoid
  mass: 0.016
  friction: 0.88
  parts:
  - name: body
    geom: ellipsoid
    size: [0.0126, 0.0463, 0.019]
    pos: [0.0, 0.0, 0.019]
    rgba: [0.562, 0.503, 0.614, 1]
    grasp_types: auto
- name: shape_112_mug
  mass: 0.166
  friction: 0.87
  parts:
  - name: body
    geom: cylinder
    size: [0.0276, 0.0534]
    pos: [0.0, 0.0, 0.0534]
    rgba: [0.384, 0.091, 0.918, 1]
    grasp_types: auto
  - name: handle
    geom: capsule
    size: [0.0055, 0.0375]
    pos: [0.0464, 0.0, 0.0534]
    rgba: [0.384, 0.091, 0.918, 1]
    grasp_types: auto
  - name: handle_top
    geom: capsule
    size: [0.0055, 0.0149]
    pos: [0.037, 0.0, 0.0909]
    quat: [0.707107, 0.0, 0.707107, 0.0]
    rgba: [0.384, 0.091, 0.918, 1]
    grasp_types: auto
  - name: handle_bottom
    geom: capsule
    size: [0.0055, 0.0149]
    pos: [0.037, 0.0, 0.0159]
    quat: [0.707107, 0.0, 0.707107, 0.0]
    rgba: [0.384, 0.091, 0.918, 1]
    grasp_types: auto
- name: shape_113_tool
  mass: 0.057
  friction: 0.61
  parts:
  - name: handle
    geom: capsule
    size: [0.0108, 0.0917]
    pos: [0.0, 0.0, 0.0108]
    quat: [0.707107, 0.0, 0.707107, 0.0]
    rgba: [0.791, 0.663, 0.896, 1]
    grasp_types: auto
  - name: head
    geom: ellipsoid
    size: [0.0172, 0.0239, 0.0064]
    pos: [0.1055, 0.0, 0.0064]
    rgba: [0.791, 0.663, 0.896, 1]
    grasp_types: auto
- name: shape_114_pan
  mass: 0.778
  friction: 0.96
  parts:
  - name: body
    geom: cylinder
    size: [0.0814, 0.0346]
    pos: [0.0, 0.0, 0.0346]
    rgba: [0.64, 0.892, 0.666, 1]
    grasp_types: auto
  - name: handle
    geom: capsule
    size: [0.012, 0.0528]
    pos: [0.1342, 0.0, 0.0346]
    quat: [0.707107, 0.0, 0.707107, 0.0]
    rgba: [0.64, 0.892, 0.666, 1]
    grasp_types: auto
- name: shape_115_jar
  mass: 0.871
  friction: 0.9
  parts:
  - name: body
    geom: cylinder
    size: [0.0516, 0.0676]
    pos: [0.0, 0.0, 0.0676]
    rgba: [0.761, 0.297, 0.116, 1]
    grasp_types: auto
  - name: lid
    geom: cylinder
    size: [0.0528, 0.0055]
    pos: [0.0, 0.0, 0.1407]
    rgba: [0.761, 0.297, 0.116, 1]
    grasp_types: auto
- name: shape_116_dumbbell
  mass: 0.171
  friction: 0.58
  parts:
  - name: bar
    geom: capsule
    size: [0.0121, 0.0438]
    pos: [0.0, 0.0, 0.032]
    quat: [0.707107, 0.0, 0.707107, 0.0]
    rgba: [0.556, 0.821, 0.12, 1]
    grasp_types: auto
  - name: end_a
    geom: sphere
    size: [0.032]
    pos: [-0.0438, 0.0, 0.032]
    rgba: [0.556, 0.821, 0.12, 1]
    grasp_types: auto
  - name: end_b
    geom: sphere
    size: [0.032]
    pos: [0.0438, 0.0, 0.032]
    rgba: [0.556, 0.821, 0.12, 1]
    grasp_types: auto
- name: shape_117_plate
  mass: 0.053
  friction: 0.93
  parts:
  - name: body
    geom: cylinder
    size: [0.0644, 0.0031]
    pos: [0.0, 0.0, 0.0031]
    rgba: [0.795, 0.497, 0.442, 1]
    grasp_types: auto
- name: shape_118_stacked
  mass: 0.026
  friction: 0.54
  parts:
  - name: base
    geom: box
    size: [0.0299, 0.029, 0.0055]
    pos: [0.0, 0.0, 0.0055]
    rgba: [0.11, 0.087, 0.547, 1]
    grasp_types: auto
  - name: top
    geom: sphere
    size: [0.0184]
    pos: [0.0, 0.0, 0.0294]
    rgba: [0.11, 0.087, 0.547, 1]
    grasp_types: auto
- name: shape_119_lying_can
  mass: 0.348
  friction: 0.78
  parts:
  - name: body
    geom: cylinder
    size: [0.0452, 0.0369]
    pos: [0.0, 0.0, 0.0452]
    quat: [0.707107, 0.0, 0.707107, 0.0]
    rgba: [0.135, 0.924, 0.65, 1]
    grasp_types: auto
- name: shape_120_can
  mass: 0.043
  friction: 0.76
  parts:
  - name: body
    geom: cylinder
    size: [0.0134, 0.1029]
    pos: [0.0, 0.0, 0.1029]
    rgba: [0.426, 0.403, 0.172, 1]
    grasp_types: auto
- name: shape_121_bottle
  mass: 0.398
  friction: 0.72
  parts:
  - name: body
    geom: cylinder
    size: [0.0317, 0.0753]
    pos: [0.0, 0.0, 0.0753]
    rgba: [0.281, 0.326, 0.555, 1]
    grasp_types: auto
  - name: neck
    geom: cylinder
    size: [0.0122, 0.03]
    pos: [0.0, 0.0, 0.1806]
    rgba: [0.281, 0.326, 0.555, 1]
    grasp_types: auto
  - name: cap
    geom: cylinder
    size: [0.0142, 0.007]
    pos: [0.0, 0.0, 0.2176]
    rgba: [0.281, 0.326, 0.555, 1]
    grasp_types: auto
- name: shape_122_box
  mass: 0.01
  friction: 0.73
  parts:
  - name: body
    geom: box
    size: [0.0089, 0.0133, 0.0102]
    pos: [0.0, 0.0, 0.0]
    rgba: [0.35, 0.666, 0.582, 1]
    grasp_types: auto
- name: shape_123_flat_box
  mass: 0.023
  friction: 0.92
  parts:
  - name: body
    geom: box
    size: [0.025, 0.0263, 0.0079]
    pos: [0.0, 0.0, 0.0]
    rgba: [0.497, 0.269, 0.793, 1]
    grasp_types: auto
- name: shape_124_rod
  mass: 0.031
  friction: 0.68
  parts:
  - name: body
    geom: capsule
    size: [0.0065, 0.1389]
    pos: [0.0, 0.0, 0.0065]
    quat: [0.707107, 0.0, 0.707107, 0.0]
    rgba: [0.742, 0.068, 0.263, 1]
    grasp_types: auto
- name: shape_125_ball
  mass: 0.995
  friction: 0.73
  parts:
  - name: body
    geom: sphere
    size: [0.0663]
    pos: [0.0, 0.0, 0.0663]
    rgba: [0.886, 0.77, 0.406, 1]
    grasp_types: auto
- name: shape_126_ellipsoid
  mass: 0.082
  friction: 0.63
  parts:
  - name: body
    geom: ellipsoid
    size: [0.0132, 0.046, 0.0432]
    pos: [0.0, 0.0, 0.0432]
    rgba: [0.172, 0.83, 0.517, 1]
    grasp_types: auto
- name: shape_127_mug
  mass: 0.181
  friction: 0.91
  parts:
  - name: body
    geom: cylinder
    size: [0.0296, 0.0616]
    pos: [0.0, 0.0, 0.0616]
    rgba: [0.823, 0.471, 0.353, 1]
    grasp_types: auto
  - name: handle
    geom: capsule
    size: [0.0065, 0.0376]
    pos: [0.0433, 0.0, 0.0616]
    rgba: [0.823, 0.471, 0.353, 1]
    grasp_types: auto
  - name: handle_top
    geom: capsule
    size: [0.0065, 0.0134]
    pos: [0.0365, 0.0, 0.0992]
    quat: [0.707107, 0.0, 0.707107, 0.0]
    rgba: [0.823, 0.471, 0.353, 1]
    grasp_types: auto
  - name: handle_bottom
    geom: capsule
    size: [0.0065, 0.0134]
    pos: [0.0365, 0.0, 0.024]
    quat: [0.707107, 0.0, 0.707107, 0.0]
    rgba: [0.823, 0.471, 0.353, 1]
    grasp_types: auto
- name: shape_128_tool
  mass: 0.084
  friction: 0.66
  parts:
  - name: handle
    geom: capsule
    size: [0.0099, 0.1044]
    pos: [0.0, 0.0, 0.0099]
    quat: [0.707107, 0.0, 0.707107, 0.0]
    rgba: [0.066, 0.167, 0.283, 1]
    grasp_types: auto
  - name: head
    geom: ellipsoid
    size: [0.0344, 0.0163, 0.0145]
    pos: [0.1319, 0.0, 0.0145]
    rgba: [0.066, 0.167, 0.283, 1]
    grasp_types: auto
- name: shape_129_pan
  mass: 0.159
  friction: 0.8
  parts:
  - name: body
    geom: cylinder
    size: [0.0764, 0.0119]
    pos: [0.0, 0.0, 0.0119]
    rgba: [0.177, 0.771, 0.27, 1]
    grasp_types: auto
  - name: handle
    geom: capsule
    size: [0.0108, 0.0432]
    pos: [0.1196, 0.0, 0.0119]
    quat: [0.707107, 0.0, 0.707107, 0.0]
    rgba: [0.177, 0.771, 0.27, 1]
    grasp_types: auto
- name: shape_130_jar
  mass: 0.062
  friction: 0.59
  parts:
  - name: body
    geom: cylinder
    size: [0.0284, 0.0266]
    pos: [0.0, 0.0, 0.0266]
    rgba: [0.829, 0.72, 0.231, 1]
    grasp_types: auto
  - name: lid
    geom: cylinder
    size: [0.0328, 0.0062]
    pos: [0.0, 0.0, 0.0594]
    rgba: [0.829, 0.72, 0.231, 1]
    grasp_types: auto
- name: shape_131_dumbbell
  mass: 0.436
  friction: 0.84
  parts:
  - name: bar
    geom: capsule
    size: [0.0103, 0.0444]
    pos: [0.0, 0.0, 0.041]
    quat: [0.707107, 0.0, 0.707107, 0.0]
    rgba: [0.549, 0.399, 0.729, 1]
    grasp_types: auto
  - name: end_a
    geom: sphere
    size: [0.041]
    pos: [-0.0444, 0.0, 0.041]
    rgba: [0.549, 0.399, 0.729, 1]
    grasp_types: auto
  - name: end_b
    geom: sphere
    size: [0.041]
    pos: [0.0444, 0.0, 0.041]
    rgba: [0.549, 0.399, 0.729, 1]
    grasp_types: auto
- name: shape_132_plate
  mass: 0.283
  friction: 0.99
  parts:
  - name: body
    geom: cylinder
    size: [0.1052, 0.0057]
    pos: [0.0, 0.0, 0.0057]
    rgba: [0.157, 0.786, 0.361, 1]
    grasp_types: auto
- name: shape_133_stacked
  mass: 0.093
  friction: 0.92
  parts:
  - name: base
    geom: box
    size: [0.0529, 0.0703, 0.0051]
    pos: [0.0, 0.0, 0.0051]
    rgba: [0.835, 0.914, 0.081, 1]
    grasp_types: auto
  - name: top
    geom: cylinder
    size: [0.025, 0.0234]
    pos: [0.0, 0.0, 0.0336]
    rgba: [0.835, 0.914, 0.081, 1]
    grasp_types: auto
- name: shape_134_lying_can
  mass: 0.265
  friction: 0.89
  parts:
  - name: body
    geom: cylinder
    size: [0.0343, 0.117]
    pos: [0.0, 0.0, 0.0343]
    quat: [0.707107, 0.0, 0.707107, 0.0]
    rgba: [0.731, 0.585, 0.535, 1]
    grasp_types: auto
- name: shape_135_can
  mass: 0.024
  friction: 0.58
  parts:
  - name: body
    geom: cylinder
    size: [0.0223, 0.0246]
    pos: [0.0, 0.0, 0.0246]
    rgba: [0.542, 0.383, 0.595, 1]
    grasp_types: auto
- name: shape_136_bottle
  mass: 0.214
  friction: 0.98
  parts:
  - name: body
    geom: cylinder
    size: [0.031, 0.0809]
    pos: [0.0, 0.0, 0.0809]
    rgba: [0.519, 0.866, 0.683, 1]
    grasp_types: auto
  - name: neck
    geom: cylinder
    size: [0.0085, 0.0222]
    pos: [0.0, 0.0, 0.184]
    rgba: [0.519, 0.866, 0.683, 1]
    grasp_types: auto
  - name: cap
    geom: cylinder
    size: [0.0117, 0.0064]
    pos: [0.0, 0.0, 0.2126]
    rgba: [0.519, 0.866, 0.683, 1]
    grasp_types: auto
- name: shape_137_box
  mass: 0.256
  friction: 0.66
  parts:
  - name: body
    geom: box
    size: [0.0202, 0.0745, 0.0272]
    pos: [0.0, 0.0, 0.0]
    rgba: [0.761, 0.879, 0.862, 1]
    grasp_types: auto
- name: shape_138_flat_box
  mass: 0.046
  friction: 0.68
  parts:
  - name: body
    geom: box
    size: [0.1258, 0.0201, 0.0049]
    pos: [0.0, 0.0, 0.0]
    rgba: [0.632, 0.723, 0.095, 1]
    grasp_types: auto
- name: shape_139_rod
  mass: 0.03
  friction: 0.77
  parts:
  - name: body
    geom: cylinder
    size: [0.0189, 0.0401]
    pos: [0.0, 0.0, 0.0189]
    quat: [0.707107, 0.0, 0.707107, 0.0]
    rgba: [0.351, 0.605, 0.892, 1]
    grasp_types: auto
- name: shape_140_ball
  mass: 0.02
  friction: 0.59
  parts:
  - name: body
    geom: sphere
    size: [0.018]
    pos: [0.0, 0.0, 0.018]
    rgba: [0.682, 0.786, 0.272, 1]
    grasp_types: auto
- name: shape_141_ellipsoid
  mass: 0.016
  friction: 0.83
  parts:
  - name: body
    geom: ellipsoid
    size: [0.0287, 0.0127, 0.0173]
    pos: [0.0, 0.0, 0.0173]
    rgba: [0.387, 0.676, 0.335, 1]
    grasp_types: auto
- name: shape_142_mug
  mass: 0.169
  friction: 0.75
  parts:
  - name: body
    geom: cylinder
    size: [0.0465, 0.0385]
    pos: [0.0, 0.0, 0.0385]
    rgba: [0.84, 0.642, 0.597, 1]
    grasp_types: auto
  - name: handle
    geom: capsule
    size: [0.0042, 0.0256]
    pos: [0.0614, 0.0, 0.0385]
    rgba: [0.84, 0.642, 0.597, 1]
    grasp_types: auto
  - name: handle_top
    geom: capsule
    size: [0.0042, 0.0117]
    pos: [0.0539, 0.0, 0.0641]
    quat: [0.707107, 0.0, 0.707107, 0.0]
    rgba: [0.84, 0.642, 0.597, 1]
    grasp_types: auto
  - name: handle_bottom
    geom: capsule
    size: [0.0042, 0.0117]
    pos: [0.0539, 0.0, 0.0129]
    quat: [0.707107, 0.0, 0.707107, 0.0]
    rgba: [0.84, 0.642, 0.597, 1]
    grasp_types: auto
- name: shape_143_tool
  mass: 0.037
  friction: 0.85
  parts:
  - name: handle
    geom: capsule
    size: [0.0086, 0.0568]
    pos: [0.0, 0.0, 0.0086]
    quat: [0.707107, 0.0, 0.707107, 0.0]
    rgba: [0.325, 0.628, 0.293, 1]
    grasp_types: auto
  - name: head
    geom: cylinder
    size: [0.0176, 0.0115]
    pos: [0.0709, 0.0, 0.0176]
    quat: [0.707107, 0.707107, 0, 0]
    rgba: [0.325, 0.628, 0.293, 1]
    grasp_types: auto
- name: shape_144_pan
  mass: 0.85
  friction: 0.99
  parts:
  - name: body
    geom: cylinder
    size: [0.0734, 0.0383]
    pos: [0.0, 0.0, 0.0383]
    rgba: [0.536, 0.115, 0.363, 1]
    grasp_types: auto
  - name: handle
    geom: capsule
    size: [0.009, 0.0663]
    pos: [0.1397, 0.0, 0.0383]
    quat: [0.707107, 0.0, 0.707107, 0.0]
    rgba: [0.536, 0.115, 0.363, 1]
    grasp_types: auto
- name: shape_145_jar
  mass: 0.531
  friction: 0.77
  parts:
  - name: body
    geom: cylinder
    size: [0.0496, 0.0437]
    pos: [0.0, 0.0, 0.0437]
    rgba: [0.088, 0.573, 0.432, 1]
    grasp_types: auto
  - name: lid
    geom: cylinder
    size: [0.051, 0.0054]
    pos: [0.0, 0.0, 0.0928]
    rgba: [0.088, 0.573, 0.432, 1]
    grasp_types: auto
- name: shape_146_dumbbell
  mass: 0.044
  friction: 0.58
  parts:
  - name: bar
    geom: capsule
    size: [0.0095, 0.0442]
    pos: [0.0, 0.0, 0.0158]
    quat: [0.707107, 0.0, 0.707107, 0.0]
    rgba: [0.073, 0.244, 0.173, 1]
    grasp_types: auto
  - name: end_a
    geom: cylinder
    size: [0.0158, 0.0088]
    pos: [-0.0442, 0.0, 0.0158]
    quat: [0.707107, 0.0, 0.707107, 0.0]
    rgba: [0.073, 0.244, 0.173, 1]
    grasp_types: auto
  - name: end_b
    geom: cylinder
    size: [0.0158, 0.0088]
    pos: [0.0442, 0.0, 0.0158]
    quat: [0.707107, 0.0, 0.707107, 0.0]
    rgba: [0.073, 0.244, 0.173, 1]
    grasp_types: auto
- name: shape_147_plate
  mass: 0.064
  friction: 0.86
  parts:
  - name: body
    geom: cylinder
    size: [0.0612, 0.0031]
    pos: [0.0, 0.0, 0.0031]
    rgba: [0.888, 0.339, 0.809, 1]
    grasp_types: auto
- name: shape_148_stacked
  mass: 0.205
  friction: 0.6
  parts:
  - name: base
    geom: box
    size: [0.0287, 0.0396, 0.0203]
    pos: [0.0, 0.0, 0.0203]
    rgba: [0.795, 0.54, 0.642, 1]
    grasp_types: auto
  - name: top
    geom: sphere
    size: [0.0369]
    pos: [0.0, 0.0, 0.0775]
    rgba: [0.795, 0.54, 0.642, 1]
    grasp_types: auto
- name: shape_149_lying_can
  mass: 0.15
  friction: 0.55
  parts:
  - name: body
    geom: cylinder
    size: [0.0347, 0.0301]
    pos: [0.0, 0.0, 0.0347]
    quat: [0.707107, 0.0, 0.707107, 0.0]
    rgba: [0.755, 0.057, 0.605, 1]
    grasp_types: auto
- name: shape_150_can
  mass: 0.225
  friction: 0.96
  parts:
  - name: body
    geom: cylinder
    size: [0.0311, 0.0874]
    pos: [0.0, 0.0, 0.0874]
    rgba: [0.532, 0.655, 0.688, 1]
    grasp_types: auto
- name: shape_151_bottle
  mass: 0.319
  friction: 0.54
  parts:
  - name: body
    geom: cylinder
    size: [0.0261, 0.0792]
    pos: [0.0, 0.0, 0.0792]
    rgba: [0.56, 0.074, 0.266, 1]
    grasp_types: auto
  - name: neck
    geom: cylinder
    size: [0.0086, 0.0348]
    pos: [0.0, 0.0, 0.1932]
    rgba: [0.56, 0.074, 0.266, 1]
    grasp_types: auto
  - name: cap
    geom: cylinder
    size: [0.0111, 0.0075]
    pos: [0.0, 0.0, 0.2355]
    rgba: [0.56, 0.074, 0.266, 1]
    grasp_types: auto
- name: shape_152_box
  mass: 0.117
  friction: 0.79
  parts:
  - name: body
    geom: box
    size: [0.0117, 0.0378, 0.0651]
    pos: [0.0, 0.0, 0.0]
    rgba: [0.818, 0.825, 0.734, 1]
    grasp_types: auto
- name: shape_153_flat_box
  mass: 0.034
  friction: 0.69
  parts:
  - name: body
    geom: box
    size: [0.1029, 0.0195, 0.0035]
    pos: [0.0, 0.0, 0.0]
    rgba: [0.463, 0.329, 0.053, 1]
    grasp_types: auto
- name: shape_154_rod
  mass: 0.083
  friction: 0.62
  parts:
  - name: body
    geom: cylinder
    size: [0.0202, 0.0622]
    pos: [0.0, 0.0, 0.0202]
    quat: [0.707107, 0.0, 0.707107, 0.0]
    rgba: [0.561, 0.32, 0.471, 1]
    grasp_types: auto
- name: shape_155_ball
  mass: 0.01
  friction: 0.56
  parts:
  - name: body
    geom: sphere
    size: [0.0141]
    pos: [0.0, 0.0, 0.0141]
    rgba: [0.097, 0.25, 0.125, 1]
    grasp_types: auto
- name: shape_156_ellipsoid
  mass: 0.01
  friction: 0.81
  parts:
  - name: body
    geom: ellipsoid
    size: [0.0227, 0.0153, 0.0101]
    pos: [0.0, 0.0, 0.0101]
    rgba: [0.08, 0.941, 0.271, 1]
    grasp_types: auto
- name: shape_157_mug
  mass: 0.169
  friction: 0.69
  parts:
  - name: body
    geom: cylinder
    size: [0.0386, 0.0417]
    pos: [0.0, 0.0, 0.0417]
    rgba: [0.388, 0.513, 0.261, 1]
    grasp_types: auto
  - name: handle
    geom: capsule
    size: [0.0072, 0.0258]
    pos: [0.0669, 0.0, 0.0417]
    rgba: [0.388, 0.513, 0.261, 1]
    grasp_types: auto
  - name: handle_top
    geom: capsule
    size: [0.0072, 0.0214]
    pos: [0.0528, 0.0, 0.0675]
    quat: [0.707107, 0.0, 0.707107, 0.0]
    rgba: [0.388, 0.513, 0.261, 1]
    grasp_types: auto
  - name: handle_bottom
    geom: capsule
    size: [0.0072, 0.0214]
    pos: [0.0528, 0.0, 0.0159]
    quat: [0.707107, 0.0, 0.707107, 0.0]
    rgba: [0.388, 0.513, 0.261, 1]
    grasp_types: auto
- name: shape_158_tool
  mass: 0.033
  friction: 0.72
  parts:
  - name: handle
    geom: capsule
    size: [0.0126, 0.0406]
    pos: [0.0, 0.0, 0.0126]
    quat: [0.707107, 0.0, 0.707107, 0.0]
    rgba: [0.1, 0.546, 0.075, 1]
    grasp_types: auto
  - name: head
    geom: ellipsoid
    size: [0.0364, 0.0171, 0.0109]
    pos: [0.0697, 0.0, 0.0109]
    rgba: [0.1, 0.546, 0.075, 1]
    grasp_types: auto
- name: shape_159_pan
  mass: 0.413
  friction: 0.63
  parts:
  - name: body
    geom: cylinder
    size: [0.0791, 0.0122]
    pos: [0.0, 0.0, 0.0122]
    rgba: [0.685, 0.382, 0.497, 1]
    grasp_types: auto
  - name: handle
    geom: capsule
    size: [0.0099, 0.0753]
    pos: [0.1544, 0.0, 0.0122]
    quat: [0.707107, 0.0, 0.707107, 0.0]
    rgba: [0.685, 0.382, 0.497, 1]
    grasp_types: auto
- name: shape_160_jar
  mass: 0.357
  friction: 0.98
  parts:
  - name: body
    geom: cylinder
    size: [0.0283, 0.0772]
    pos: [0.0, 0.0, 0.0772]
    rgba: [0.479, 0.082, 0.719, 1]
    grasp_types: auto
  - name: lid
    geom: cylinder
    size: [0.0331, 0.0105]
    pos: [0.0, 0.0, 0.1649]
    rgba: [0.479, 0.082, 0.719, 1]
    grasp_types: auto
- name: shape_161_dumbbell
  mass: 0.069
  friction: 0.74
  parts:
  - name: bar
    geom: capsule
    size: [0.0062, 0.0733]
    pos: [0.0, 0.0, 0.0225]
    quat: [0.707107, 0.0, 0.707107, 0.0]
    rgba: [0.276, 0.944, 0.084, 1]
    grasp_types: auto
  - name: end_a
    geom: cylinder
    size: [0.0225, 0.0263]
    pos: [-0.0733, 0.0, 0.0225]
    quat: [0.707107, 0.0, 0.707107, 0.0]
    rgba: [0.276, 0.944, 0.084, 1]
    grasp_types: auto
  - name: end_b
    geom: cylinder
    size: [0.0225, 0.0263]
    pos: [0.0733, 0.0, 0.0225]
    quat: [0.707107, 0.0, 0.707107, 0.0]
    rgba: [0.276, 0.944, 0.084, 1]
    grasp_types: auto
- name: shape_162_plate
  mass: 0.441
  friction: 0.79
  parts:
  - name: body
    geom: cylinder
    size: [0.0985, 0.0133]
    pos: [0.0, 0.0, 0.0133]
    rgba: [0.813, 0.923, 0.447, 1]
    grasp_types: auto
- name: shape_163_stacked
  mass: 0.645
  friction: 0.95
  parts:
  - name: base
    geom: box
    size: [0.0522, 0.0699, 0.0144]
    pos: [0.0, 0.0, 0.0144]
    rgba: [0.744, 0.948, 0.121, 1]
    grasp_types: auto
  - name: top
    geom: cylinder
    size: [0.0438, 0.039]
    pos: [0.0, 0.0, 0.0678]
    rgba: [0.744, 0.948, 0.121, 1]
    grasp_types: auto
- name: shape_164_lying_can
  mass: 1.079
  friction: 0.63
  parts:
  - name: body
    geom: cylinder
    size: [0.044, 0.1006]
    pos: [0.0, 0.0, 0.044]
    quat: [0.707107, 0.0, 0.707107, 0.0]
    rgba: [0.301, 0.416, 0.507, 1]
    grasp_types: auto
- name: shape_165_can
  mass: 0.58
  friction: 0.94
  parts:
  - name: body
    geom: cylinder
    size: [0.0347, 0.0877]
    pos: [0.0, 0.0, 0.0877]
    rgba: [0.182, 0.833, 0.505, 1]
    grasp_types: auto
- name: shape_166_bottle
  mass: 0.656
  friction: 0.86
  parts:
  - name: body
    geom: cylinder
    size: [0.0431, 0.0578]
    pos: [0.0, 0.0, 0.0578]
    rgba: [0.382, 0.578, 0.192, 1]
    grasp_types: auto
  - name: neck
    geom: cylinder
    size: [0.0143, 0.0295]
    pos: [0.0, 0.0, 0.1451]
    rgba: [0.382, 0.578, 0.192, 1]
    grasp_types: auto
  - name: cap
    geom: cylinder
    size: [0.018, 0.0088]
    pos: [0.0, 0.0, 0.1834]
    rgba: [0.382, 0.578, 0.192, 1]
    grasp_types: auto
- name: shape_167_box
  mass: 0.42
  friction: 0.51
  parts:
  - name: body
    geom: box
    size: [0.0201, 0.0963, 0.0551]
    pos: [0.0, 0.0, 0.0]
    rgba: [0.35, 0.886, 0.342, 1]
    grasp_types: auto
- name: shape_168_flat_box
  mass: 0.03
  friction: 0.61
  parts:
  - name: body
    geom: box
    size: [0.0821, 0.0184, 0.0033]
    pos: [0.0, 0.0, 0.0]
    rgba: [0.64, 0.922, 0.108, 1]
    grasp_types: auto
- name: shape_169_rod
  mass: 0.038
  friction: 0.7
  parts:
  - name: body
    geom: capsule
    size: [0.0194, 0.0406]
    pos: [0.0, 0.0, 0.0194]
    quat: [0.707107, 0.0, 0.707107, 0.0]
    rgba: [0.928, 0.568, 0.169, 1]
    grasp_types: auto
- name: shape_170_ball
  mass: 0.039
  friction: 0.53
  parts:
  - name: body
    geom: sphere
    size: [0.0266]
    pos: [0.0, 0.0, 0.0266]
    rgba: [0.53, 0.663, 0.189, 1]
    grasp_types: auto
- name: shape_171_ellipsoid
  mass: 0.083
  friction: 0.84
  parts:
  - name: body
    geom: ellipsoid
    size: [0.0893, 0.0214, 0.0337]
    pos: [0.0, 0.0, 0.0337]
    rgba: [0.307, 0.178, 0.224, 1]
    grasp_types: auto
- name: shape_172_mug
  mass: 0.29
  friction: 0.9
  parts:
  - name: body
    geom: cylinder
    size: [0.0546, 0.0324]
    pos: [0.0, 0.0, 0.0324]
    rgba: [0.903, 0.378, 0.435, 1]
    grasp_types: auto
  - name: handle
    geom: capsule
    size: [0.0046, 0.0224]
    pos: [0.0796, 0.0, 0.0324]
    rgba: [0.903, 0.378, 0.435, 1]
    grasp_types: auto
  - name: handle_top
    geom: capsule
    size: [0.0046, 0.0171]
    pos: [0.0671, 0.0, 0.0548]
    quat: [0.707107, 0.0, 0.707107, 0.0]
    rgba: [0.903, 0.378, 0.435, 1]
    grasp_types: auto
  - name: handle_bottom
    geom: capsule
    size: [0.0046, 0.0171]
    pos: [0.0671, 0.0, 0.01]
    quat: [0.707107, 0.0, 0.707107, 0.0]
    rgba: [0.903, 0.378, 0.435, 1]
    grasp_types: auto
- name: shape_173_tool
  mass: 0.031
  friction: 0.72
  parts:
  - name: handle
    geom: capsule
    size: [0.0074, 0.0587]
    pos: [0.0, 0.0, 0.0074]
    quat: [0.707107, 0.0, 0.707107, 0.0]
    rgba: [0.828, 0.762, 0.474, 1]
    grasp_types: auto
  - name: head
    geom: ellipsoid
    size: [0.0409, 0.0286, 0.0056]
    pos: [0.0914, 0.0, 0.0056]
    rgba: [0.828, 0.762, 0.474, 1]
    grasp_types: auto
- name: shape_174_pan
  mass: 0.3
  friction: 0.79
  parts:
  - name: body
    geom: cylinder
    size: [0.0525, 0.0167]
    pos: [0.0, 0.0, 0.0167]
    rgba: [0.138, 0.546, 0.607, 1]
    grasp_types: auto
  - name: handle
    geom: capsule
    size: [0.014, 0.065]
    pos: [0.1175, 0.0, 0.0167]
    quat: [0.707107, 0.0, 0.707107, 0.0]
    rgba: [0.138, 0.546, 0.607, 1]
    grasp_types: auto
- name: shape_175_jar
  mass: 0.259
  friction: 0.52
  parts:
  - name: body
    geom: cylinder
    size: [0.0298, 0.0773]
    pos: [0.0, 0.0, 0.0773]
    rgba: [0.669, 0.881, 0.739, 1]
    grasp_types: auto
  - name: lid
    geom: cylinder
    size: [0.0315, 0.0089]
    pos: [0.0, 0.0, 0.1635]
    rgba: [0.669, 0.881, 0.739, 1]
    grasp_types: auto
- name: shape_176_dumbbell
  mass: 0.048
  friction: 0.69
  parts:
  - name: bar
    geom: capsule
    size: [0.0123, 0.0304]
    pos: [0.0, 0.0, 0.0194]
    quat: [0.707107, 0.0, 0.707107, 0.0]
    rgba: [0.566, 0.759, 0.113, 1]
    grasp_types: auto
  - name: end_a
    geom: sphere
    size: [0.0194]
    pos: [-0.0304, 0.0, 0.0194]
    rgba: [0.566, 0.759, 0.113, 1]
    grasp_types: auto
  - name: end_b
    geom: sphere
    size: [0.0194]
    pos: [0.0304, 0.0, 0.0194]
    rgba: [0.566, 0.759, 0.113, 1]
    grasp_types: auto
- name: shape_177_plate
  mass: 0.572
  friction: 0.86
  parts:
  - name: body
    geom: cylinder
    size: [0.1234, 0.0085]
    pos: [0.0, 0.0, 0.0085]
    rgba: [0.414, 0.88, 0.668, 1]
    grasp_types: auto
- name: shape_178_stacked
  mass: 0.431
  friction: 0.98
  parts:
  - name: base
    geom: box
    size: [0.0424, 0.0382, 0.0286]
    pos: [0.0, 0.0, 0.0286]
    rgba: [0.416, 0.134, 0.223, 1]
    grasp_types: auto
  - name: top
    geom: sphere
    size: [0.0301]
    pos: [0.0, 0.0, 0.0873]
    rgba: [0.416, 0.134, 0.223, 1]
    grasp_types: auto
- name: shape_179_lying_can
  mass: 0.02
  friction: 0.7
  parts:
  - name: body
    geom: cylinder
    size: [0.0151, 0.0334]
    pos: [0.0, 0.0, 0.0151]
    quat: [0.707107, 0.0, 0.707107, 0.0]
    rgba: [0.661, 0.246, 0.647, 1]
    grasp_types: auto
- name: shape_180_can
  mass: 0.035
  friction: 0.95
  parts:
  - name: body
    geom: cylinder
    size: [0.0203, 0.0323]
    pos: [0.0, 0.0, 0.0323]
    rgba: [0.748, 0.323, 0.873, 1]
    grasp_types: auto
- name: shape_181_bottle
  mass: 0.123
  friction: 0.75
  parts:
  - name: body
    geom: cylinder
    size: [0.0227, 0.0631]
    pos: [0.0, 0.0, 0.0631]
    rgba: [0.517, 0.912, 0.157, 1]
    grasp_types: auto
  - name: neck
    geom: cylinder
    size: [0.0158, 0.0106]
    pos: [0.0, 0.0, 0.1368]
    rgba: [0.517, 0.912, 0.157, 1]
    grasp_types: auto
  - name: cap
    geom: cylinder
    size: [0.019, 0.0058]
    pos: [0.0, 0.0, 0.1532]
    rgba: [0.517, 0.912, 0.157, 1]
    grasp_types: auto
- name: shape_182_box
  mass: 0.046
  friction: 0.62
  parts:
  - name: body
    geom: box
    size: [0.0468, 0.0199, 0.0157]
    pos: [0.0, 0.0, 0.0]
    rgba: [0.867, 0.057, 0.933, 1]
    grasp_types: auto
- name: shape_183_flat_box
  mass: 0.289
  friction: 0.73
  parts:
  - name: body
    geom: box
    size: [0.0873, 0.0626, 0.0079]
    pos: [0.0, 0.0, 0.0]
    rgba: [0.069, 0.25, 0.237, 1]
    grasp_types: auto
- name: shape_184_rod
  mass: 0.137
  friction: 0.72
  parts:
  - name: body
    geom: capsule
    size: [0.0163, 0.1325]
    pos: [0.0, 0.0, 0.0163]
    quat: [0.707107, 0.0, 0.707107, 0.0]
    rgba: [0.881, 0.662, 0.594, 1]
    grasp_types: auto
- name: shape_185_ball
  mass: 0.02
  friction: 0.54
  parts:
  - name: body
    geom: sphere
    size: [0.0217]
    pos: [0.0, 0.0, 0.0217]
    rgba: [0.301, 0.487, 0.417, 1]
    grasp_types: auto
- name: shape_186_ellipsoid
  mass: 0.072
  friction: 0.57
  parts:
  - name: body
    geom: ellipsoid
    size: [0.0849, 0.0279, 0.0183]
    pos: [0.0, 0.0, 0.0183]
    rgba: [0.806, 0.488, 0.802, 1]
    grasp_types: auto
- name: shape_187_mug
  mass: 0.344
  friction: 0.85
  parts:
  - name: body
    geom: cylinder
    size: [0.0301, 0.0622]
    pos: [0.0, 0.0, 0.0622]
    rgba: [0.824, 0.399, 0.59, 1]
    grasp_types: auto
  - name: handle
    geom: capsule
    size: [0.0074, 0.0485]
    pos: [0.0463, 0.0, 0.0622]
    rgba: [0.824, 0.399, 0.59, 1]
    grasp_types: auto
  - name: handle_top
    geom: capsule
    size: [0.0074, 0.0155]
    pos: [0.0382, 0.0, 0.1107]
    quat: [0.707107, 0.0, 0.707107, 0.0]
    rgba: [0.824, 0.399, 0.59, 1]
    grasp_types: auto
  - name: handle_bottom
    geom: capsule
    size: [0.0074, 0.0155]
    pos: [0.0382, 0.0, 0.0137]
    quat: [0.707107, 0.0, 0.707107, 0.0]
    rgba: [0.824, 0.399, 0.59, 1]
    grasp_types: auto
- name: shape_188_tool
  mass: 0.045
  friction: 0.98
  parts:
  - name: handle
    geom: capsule
    size: [0.0075, 0.0733]
    pos: [0.0, 0.0, 0.0075]
    quat: [0.707107, 0.0, 0.707107, 0.0]
    rgba: [0.459, 0.62, 0.056, 1]
    grasp_types: auto
  - name: head
    geom: ellipsoid
    size: [0.0269, 0.0198, 0.0141]
    pos: [0.0948, 0.0, 0.0141]
    rgba: [0.459, 0.62, 0.056, 1]
    grasp_types: auto
- name: shape_189_pan
  mass: 1.332
  friction: 0.92
  parts:
  - name: body
    geom: cylinder
    size: [0.1048, 0.0372]
    pos: [0.0, 0.0, 0.0372]
    rgba: [0.49, 0.152, 0.08, 1]
    grasp_types: auto
  - name: handle
    geom: capsule
    size: [0.01, 0.0726]
    pos: [0.1774, 0.0, 0.0372]
    quat: [0.707107, 0.0, 0.707107, 0.0]
    rgba: [0.49, 0.152, 0.08, 1]
    grasp_types: auto
- name: shape_190_jar
  mass: 0.182
  friction: 0.57
  parts:
  - name: body
    geom: cylinder
    size: [0.0377, 0.0284]
    pos: [0.0, 0.0, 0.0284]
    rgba: [0.274, 0.625, 0.316, 1]
    grasp_types: auto
  - name: lid
    geom: cylinder
    size: [0.0388, 0.0071]
    pos: [0.0, 0.0, 0.0639]
    rgba: [0.274, 0.625, 0.316, 1]
    grasp_types: auto
- name: shape_191_dumbbell
  mass: 0.083
  friction: 0.59
  parts:
  - name: bar
    geom: capsule
    size: [0.0094, 0.056]
    pos: [0.0, 0.0, 0.0284]
    quat: [0.707107, 0.0, 0.707107, 0.0]
    rgba: [0.824, 0.692, 0.184, 1]
    grasp_types: auto
  - name: end_a
    geom: sphere
    size: [0.0284]
    pos: [-0.056, 0.0, 0.0284]
    rgba: [0.824, 0.692, 0.184, 1]
    grasp_types: auto
  - name: end_b
    geom: sphere
    size: [0.0284]
    pos: [0.056, 0.0, 0.0284]
    rgba: [0.824, 0.692, 0.184, 1]
    grasp_types: auto
- name: shape_192_plate
  mass: 0.053
  friction: 0.96
  parts:
  - name: body
    geom: cylinder
    size: [0.0669, 0.0044]
    pos: [0.0, 0.0, 0.0044]
    rgba: [0.256, 0.615, 0.157, 1]
    grasp_types: auto
- name: shape_193_stacked
  mass: 0.292
  friction: 0.6
  parts:
  - name: base
    geom: box
    size: [0.0235, 0.0272, 0.0255]
    pos: [0.0, 0.0, 0.0255]
    rgba: [0.453, 0.923, 0.344, 1]
    grasp_types: auto
  - name: top
    geom: sphere
    size: [0.0422]
    pos: [0.0, 0.0, 0.0932]
    rgba: [0.453, 0.923, 0.344, 1]
    grasp_types: auto
- name: shape_194_lying_can
  mass: 0.151
  friction: 0.88
  parts:
  - name: body
    geom: cylinder
    size: [0.0261, 0.0422]
    pos: [0.0, 0.0, 0.0261]
    quat: [0.707107, 0.0, 0.707107, 0.0]
    rgba: [0.699, 0.216, 0.847, 1]
    grasp_types: auto
- name: shape_195_can
  mass: 0.184
  friction: 0.89
  parts:
  - name: body
    geom: cylinder
    size: [0.0499, 0.036]
    pos: [0.0, 0.0, 0.036]
    rgba: [0.097, 0.867, 0.569, 1]
    grasp_types: auto
- name: shape_196_bottle
  mass: 0.157
  friction: 0.67
  parts:
  - name: body
    geom: cylinder
    size: [0.026, 0.1059]
    pos: [0.0, 0.0, 0.1059]
    rgba: [0.297, 0.707, 0.553, 1]
    grasp_types: auto
  - name: neck
    geom: cylinder
    size: [0.0158, 0.0213]
    pos: [0.0, 0.0, 0.2331]
    rgba: [0.297, 0.707, 0.553, 1]
    grasp_types: auto
  - name: cap
    geom: cylinder
    size: [0.0193, 0.0068]
    pos: [0.0, 0.0, 0.2612]
    rgba: [0.297, 0.707, 0.553, 1]
    grasp_types: auto
- name: shape_197_box
  mass: 0.03
  friction: 0.61
  parts:
  - name: body
    geom: box
    size: [0.0082, 0.0185, 0.0284]
    pos: [0.0, 0.0, 0.0]
    rgba: [0.376, 0.522, 0.077, 1]
    grasp_types: auto
- name: shape_198_flat_box
  mass: 0.039
  friction: 0.92
  parts:
  - name: body
    geom: box
    size: [0.0237, 0.0474, 0.0107]
    pos: [0.0, 0.0, 0.0]
    rgba: [0.339, 0.874, 0.189, 1]
    grasp_types: auto
- name: shape_199_rod
  mass: 0.026
  friction: 0.58
  parts:
  - name: body
    geom: cylinder
    size: [0.0091, 0.0838]
    pos: [0.0, 0.0, 0.0091]
    quat: [0.707107, 0.0, 0.707107, 0.0]
    rgba: [0.478, 0.851, 0.252, 1]
    grasp_types: auto
- name: shape_200_ball
  mass: 0.01
  friction: 0.72
  parts:
  - name: body
    geom: sphere
    size: [0.0186]
    pos: [0.0, 0.0, 0.0186]
    rgba: [0.602, 0.592, 0.393, 1]
    grasp_types: auto
- name: shape_201_ellipsoid
  mass: 0.076
  friction: 0.97
  parts:
  - name: body
    geom: ellipsoid
    size: [0.0181, 0.0595, 0.0282]
    pos: [0.0, 0.0, 0.0282]
    rgba: [0.847, 0.672, 0.132, 1]
    grasp_types: auto
- name: shape_202_mug
  mass: 0.168
  friction: 0.95
  parts:
  - name: body
    geom: cylinder
    size: [0.038, 0.0338]
    pos: [0.0, 0.0, 0.0338]
    rgba: [0.645, 0.816, 0.437, 1]
    grasp_types: auto
  - name: handle
    geom: capsule
    size: [0.0074, 0.0243]
    pos: [0.0625, 0.0, 0.0338]
    rgba: [0.645, 0.816, 0.437, 1]
    grasp_types: auto
  - name: handle_top
    geom: capsule
    size: [0.0074, 0.0197]
    pos: [0.0503, 0.0, 0.0581]
    quat: [0.707107, 0.0, 0.707107, 0.0]
    rgba: [0.645, 0.816, 0.437, 1]
    grasp_types: auto
  - name: handle_bottom
    geom: capsule
    size: [0.0074, 0.0197]
    pos: [0.0503, 0.0, 0.0095]
    quat: [0.707107, 0.0, 0.707107, 0.0]
    rgba: [0.645, 0.816, 0.437, 1]
    grasp_types: auto
- name: shape_203_tool
  mass: 0.037
  friction: 0.65
  parts:
  - name: handle
    geom: capsule
    size: [0.0066, 0.1066]
    pos: [0.0, 0.0, 0.0066]
    quat: [0.707107, 0.0, 0.707107, 0.0]
    rgba: [0.386, 0.634, 0.348, 1]
    grasp_types: auto
  - name: head
    geom: ellipsoid
    size: [0.0217, 0.0283, 0.0059]
    pos: [0.124, 0.0, 0.0059]
    rgba: [0.386, 0.634, 0.348, 1]
    grasp_types: auto
- name: shape_204_pan
  mass: 0.664
  friction: 0.96
  parts:
  - name: body
    geom: cylinder
    size: [0.0838, 0.0176]
    pos: [0.0, 0.0, 0.0176]
    rgba: [0.785, 0.335, 0.361, 1]
    grasp_types: auto
  - name: handle
    geom: capsule
    size: [0.0076, 0.0501]
    pos: [0.1339, 0.0, 0.0176]
    quat: [0.707107, 0.0, 0.707107, 0.0]
    rgba: [0.785, 0.335, 0.361, 1]
    grasp_types: auto
- name: shape_205_jar
  mass: 0.37
  friction: 0.83
  parts:
  - name: body
    geom: cylinder
    size: [0.0413, 0.0284]
    pos: [0.0, 0.0, 0.0284]
    rgba: [0.391, 0.885, 0.391, 1]
    grasp_types: auto
  - name: lid
    geom: cylinder
    size: [0.0429, 0.0095]
    pos: [0.0, 0.0, 0.0663]
    rgba: [0.391, 0.885, 0.391, 1]
    grasp_types: auto
- name: shape_206_dumbbell
  mass: 0.461
  friction: 0.82
  parts:
  - name: bar
    geom: capsule
    size: [0.0081, 0.0547]
    pos: [0.0, 0.0, 0.0393]
    quat: [0.707107, 0.0, 0.707107, 0.0]
    rgba: [0.316, 0.425, 0.377, 1]
    grasp_types: auto
  - name: end_a
    geom: sphere
    size: [0.0393]
    pos: [-0.0547, 0.0, 0.0393]
    rgba: [0.316, 0.425, 0.377, 1]
    grasp_types: auto
  - name: end_b
    geom: sphere
    size: [0.0393]
    pos: [0.0547, 0.0, 0.0393]
    rgba: [0.316, 0.425, 0.377, 1]
    grasp_types: auto
- name: shape_207_plate
  mass: 0.486
  friction: 0.66
  parts:
  - name: body
    geom: cylinder
    size: [0.0837, 0.0138]
    pos: [0.0, 0.0, 0.0138]
    rgba: [0.412, 0.668, 0.202, 1]
    grasp_types: auto
- name: shape_208_stacked
  mass: 0.134
  friction: 0.97
  parts:
  - name: base
    geom: box
    size: [0.0388, 0.0208, 0.0065]
    pos: [0.0, 0.0, 0.0065]
    rgba: [0.054, 0.736, 0.614, 1]
    grasp_types: auto
  - name: top
    geom: cylinder
    size: [0.0174, 0.0593]
    pos: [0.0, 0.0, 0.0723]
    rgba: [0.054, 0.736, 0.614, 1]
    grasp_types: auto
- name: shape_209_lying_can
  mass: 0.061
  friction: 0.66
  parts:
  - name: body
    geom: cylinder
    size: [0.0249, 0.035]
    pos: [0.0, 0.0, 0.0249]
    quat: [0.707107, 0.0, 0.707107, 0.0]
    rgba: [0.428, 0.407, 0.5, 1]
    grasp_types: auto
- name: shape_210_can
  mass: 0.077
  friction: 0.62
  parts:
  - name: body
    geom: cylinder
    size: [0.0133, 0.0865]
    pos: [0.0, 0.0, 0.0865]
    rgba: [0.301, 0.663, 0.299, 1]
    grasp_types: auto
- name: shape_211_bottle
  mass: 0.162
  friction: 0.54
  parts:
  - name: body
    geom: cylinder
    size: [0.0221, 0.0926]
    pos: [0.0, 0.0, 0.0926]
    rgba: [0.553, 0.067, 0.436, 1]
    grasp_types: auto
  - name: neck
    geom: cylinder
    size: [0.0094, 0.0124]
    pos: [0.0, 0.0, 0.1976]
    rgba: [0.553, 0.067, 0.436, 1]
    grasp_types: auto
  - name: cap
    geom: cylinder
    size: [0.0116, 0.0053]
    pos: [0.0, 0.0, 0.2153]
    rgba: [0.553, 0.067, 0.436, 1]
    grasp_types: auto
- name: shape_212_box
  mass: 0.022
  friction: 0.51
  parts:
  - name: body
    geom: box
    size: [0.01, 0.0392, 0.0081]
    pos: [0.0, 0.0, 0.0]
    rgba: [0.709, 0.382, 0.287, 1]
    grasp_types: auto
- name: shape_213_flat_box
  mass: 0.035
  friction: 0.54
  parts:
  - name: body
    geom: box
    size: [0.0707, 0.0155, 0.0062]
    pos: [0.0, 0.0, 0.0]
    rgba: [0.331, 0.122, 0.755, 1]
    grasp_types: auto
- name: shape_214_rod
  mass: 0.183
  friction: 0.84
  parts:
  - name: body
    geom: capsule
    size: [0.024, 0.0463]
    pos: [0.0, 0.0, 0.024]
    quat: [0.707107, 0.0, 0.707107, 0.0]
    rgba: [0.077, 0.415, 0.492, 1]
    grasp_types: auto
- name: shape_215_ball
  mass: 0.017
  friction: 0.59
  parts:
  - name: body
    geom: sphere
    size: [0.0229]
    pos: [0.0, 0.0, 0.0229]
    rgba: [0.216, 0.091, 0.346, 1]
    grasp_types: auto
- name: shape_216_ellipsoid
  mass: 0.017
  friction: 0.84
  parts:
  - name: body
    geom: ellipsoid
    size: [0.0418, 0.0143, 0.0195]
    pos: [0.0, 0.0, 0.0195]
    rgba: [0.056, 0.871, 0.807, 1]
    grasp_types: auto
- name: shape_217_mug
  mass: 0.259
  friction: 0.67
  parts:
  - name: body
    geom: cylinder
    size: [0.0368, 0.0602]
    pos: [0.0, 0.0, 0.0602]
    rgba: [0.237, 0.441, 0.201, 1]
    grasp_types: auto
  - name: handle
    geom: capsule
    size: [0.0046, 0.0473]
    pos: [0.051, 0.0, 0.0602]
    rgba: [0.237, 0.441, 0.201, 1]
    grasp_types: auto
  - name: handle_top
    geom: capsule
    size: [0.0046, 0.0117]
    pos: [0.0439, 0.0, 0.1075]
    quat: [0.707107, 0.0, 0.707107, 0.0]
    rgba: [0.237, 0.441, 0.201, 1]
    grasp_types: auto
  - name: handle_bottom
    geom: capsule
    size: [0.0046, 0.0117]
    pos: [0.0439, 0.0, 0.0129]
    quat: [0.707107, 0.0, 0.707107, 0.0]
    rgba: [0.237, 0.441, 0.201, 1]
    grasp_types: auto
- name: shape_218_tool
  mass: 0.087
  friction: 0.6
  parts:
  - name: handle
    geom: capsule
    size: [0.0117, 0.0683]
    pos: [0.0, 0.0, 0.0117]
    quat: [0.707107, 0.0, 0.707107, 0.0]
    rgba: [0.323, 0.462, 0.314, 1]
    grasp_types: auto
  - name: head
    geom: box
    size: [0.0306, 0.0508, 0.0118]
    pos: [0.0928, 0.0, 0.0118]
    rgba: [0.323, 0.462, 0.314, 1]
    grasp_types: auto
- name: shape_219_pan
  mass: 0.497
  friction: 0.72
  parts:
  - name: body
    geom: cylinder
    size: [0.0697, 0.0172]
    pos: [0.0, 0.0, 0.0172]
    rgba: [0.833, 0.139, 0.085, 1]
    grasp_types: auto
  - name: handle
    geom: capsule
    size: [0.0143, 0.0653]
    pos: [0.135, 0.0, 0.0172]
    quat: [0.707107, 0.0, 0.707107, 0.0]
    rgba: [0.833, 0.139, 0.085, 1]
    grasp_types: auto
- name: shape_220_jar
  mass: 0.329
  friction: 0.72
  parts:
  - name: body
    geom: cylinder
    size: [0.0405, 0.0343]
    pos: [0.0, 0.0, 0.0343]
    rgba: [0.942, 0.545, 0.139, 1]
    grasp_types: auto
  - name: lid
    geom: cylinder
    size: [0.0427, 0.0046]
    pos: [0.0, 0.0, 0.0732]
    rgba: [0.942, 0.545, 0.139, 1]
    grasp_types: auto
- name: shape_221_dumbbell
  mass: 0.1
  friction: 0.63
  parts:
  - name: bar
    geom: capsule
    size: [0.0121, 0.0357]
    pos: [0.0, 0.0, 0.0271]
    quat: [0.707107, 0.0, 0.707107, 0.0]
    rgba: [0.498, 0.788, 0.496, 1]
    grasp_types: auto
  - name: end_a
    geom: sphere
    size: [0.0271]
    pos: [-0.0357, 0.0, 0.0271]
    rgba: [0.498, 0.788, 0.496, 1]
    grasp_types: auto
  - name: end_b
    geom: sphere
    size: [0.0271]
    pos: [0.0357, 0.0, 0.0271]
    rgba: [0.498, 0.788, 0.496, 1]
    grasp_types: auto
- name: shape_222_plate
  mass: 0.09
  friction: 0.64
  parts:
  - name: body
    geom: cylinder
    size: [0.0588, 0.0064]
    pos: [0.0, 0.0, 0.0064]
    rgba: [0.288, 0.078, 0.229, 1]
    grasp_types: auto
- name: shape_223_stacked
  mass: 0.048
  friction: 0.87
  parts:
  - name: base
    geom: box
    size: [0.0317, 0.0286, 0.0059]
    pos: [0.0, 0.0, 0.0059]
    rgba: [0.279, 0.805, 0.249, 1]
    grasp_types: auto
  - name: top
    geom: sphere
    size: [0.016]
    pos: [0.0, 0.0, 0.0278]
    rgba: [0.279, 0.805, 0.249, 1]
    grasp_types: auto
- name: shape_224_lying_can
  mass: 0.714
  friction: 0.72
  parts:
  - name: body
    geom: cylinder
    size: [0.0485, 0.0853]
    pos: [0.0, 0.0, 0.0485]
    quat: [0.707107, 0.0, 0.707107, 0.0]
    rgba: [0.154, 0.896, 0.808, 1]
    grasp_types: auto
- name: shape_225_can
  mass: 0.01
  friction: 1.0
  parts:
  - name: body
    geom: cylinder
    size: [0.0126, 0.0305]
    pos: [0.0, 0.0, 0.0305]
    rgba: [0.693, 0.149, 0.943, 1]
    grasp_types: auto
- name: shape_226_bottle
  mass: 0.252
  friction: 0.86
  parts:
  - name: body
    geom: cylinder
    size: [0.0254, 0.0719]
    pos: [0.0, 0.0, 0.0719]
    rgba: [0.791, 0.925, 0.163, 1]
    grasp_types: auto
  - name: neck
    geom: cylinder
    size: [0.0117, 0.0144]
    pos: [0.0, 0.0, 0.1582]
    rgba: [0.791, 0.925, 0.163, 1]
    grasp_types: auto
  - name: cap
    geom: cylinder
    size: [0.0131, 0.0052]
    pos: [0.0, 0.0, 0.1778]
    rgba: [0.791, 0.925, 0.163, 1]
    grasp_types: auto
- name: shape_227_box
  mass: 0.046
  friction: 0.77
  parts:
  - name: body
    geom: box
    size: [0.061, 0.0229, 0.0093]
    pos: [0.0, 0.0, 0.0]
    rgba: [0.671, 0.916, 0.643, 1]
    grasp_types: auto
- name: shape_228_flat_box
  mass: 0.092
  friction: 0.85
  parts:
  - name: body
    geom: box
    size: [0.0256, 0.0586, 0.0108]
    pos: [0.0, 0.0, 0.0]
    rgba: [0.452, 0.058, 0.104, 1]
    grasp_types: auto
- name: shape_229_rod
  mass: 0.023
  friction: 0.61
  parts:
  - name: body
    geom: cylinder
    size: [0.0115, 0.054]
    pos: [0.0, 0.0, 0.0115]
    quat: [0.707107, 0.0, 0.707107, 0.0]
    rgba: [0.145, 0.615, 0.565, 1]
    grasp_types: auto
- name: shape_230_ball
  mass: 0.271
  friction: 0.55
  parts:
  - name: body
    geom: sphere
    size: [0.0453]
    pos: [0.0, 0.0, 0.0453]
    rgba: [0.213, 0.192, 0.619, 1]
    grasp_types: auto
- name: shape_231_ellipsoid
  mass: 0.026
  friction: 0.95
  parts:
  - name: body
    geom: ellipsoid
    size: [0.0178, 0.0119, 0.0514]
    pos: [0.0, 0.0, 0.0514]
    rgba: [0.058, 0.366, 0.191, 1]
    grasp_types: auto
- name: shape_232_mug
  mass: 0.245
  friction: 0.73
  parts:
  - name: body
    geom: cylinder
    size: [0.0437, 0.0407]
    pos: [0.0, 0.0, 0.0407]
    rgba: [0.698, 0.09, 0.206, 1]
    grasp_types: auto
  - name: handle
    geom: capsule
    size: [0.0047, 0.027]
    pos: [0.0666, 0.0, 0.0407]
    rgba: [0.698, 0.09, 0.206, 1]
    grasp_types: auto
  - name: handle_top
    geom: capsule
    size: [0.0047, 0.0162]
    pos: [0.0552, 0.0, 0.0677]
    quat: [0.707107, 0.0, 0.707107, 0.0]
    rgba: [0.698, 0.09, 0.206, 1]
    grasp_types: auto
  - name: handle_bottom
    geom: capsule
    size: [0.0047, 0.0162]
    pos: [0.0552, 0.0, 0.0137]
    quat: [0.707107, 0.0, 0.707107, 0.0]
    rgba: [0.698, 0.09, 0.206, 1]
    grasp_types: auto
- name: shape_233_tool
  mass: 0.109
  friction: 0.98
  parts:
  - name: handle
    geom: capsule
    size: [0.0112, 0.0706]
    pos: [0.0, 0.0, 0.0112]
    quat: [0.707107, 0.0, 0.707107, 0.0]
    rgba: [0.301, 0.516, 0.16, 1]
    grasp_types: auto
  - name: head
    geom: cylinder
    size: [0.0261, 0.0196]
    pos: [0.0915, 0.0, 0.0261]
    quat: [0.707107, 0.707107, 0, 0]
    rgba: [0.301, 0.516, 0.16, 1]
    grasp_types: auto
- name: shape_234_pan
  mass: 0.221
  friction: 0.66
  parts:
  - name: body
    geom: cylinder
    size: [0.0524, 0.0352]
    pos: [0.0, 0.0, 0.0352]
    rgba: [0.08, 0.922, 0.556, 1]
    grasp_types: auto
  - name: handle
    geom: capsule
    size: [0.0083, 0.0525]
    pos: [0.1049, 0.0, 0.0352]
    quat: [0.707107, 0.0, 0.707107, 0.0]
    rgba: [0.08, 0.922, 0.556, 1]
    grasp_types: auto
- name: shape_235_jar
  mass: 0.375
  friction: 0.67
  parts:
  - name: body
    geom: cylinder
    size: [0.0588, 0.0268]
    pos: [0.0, 0.0, 0.0268]
    rgba: [0.12, 0.612, 0.857, 1]
    grasp_types: auto
  - name: lid
    geom: cylinder
    size: [0.064, 0.0054]
    pos: [0.0, 0.0, 0.059]
    rgba: [0.12, 0.612, 0.857, 1]
    grasp_types: auto
- name: shape_236_dumbbell
  mass: 0.048
  friction: 0.57
  parts:
  - name: bar
    geom: capsule
    size: [0.008, 0.0422]
    pos: [0.0, 0.0, 0.0163]
    quat: [0.707107, 0.0, 0.707107, 0.0]
    rgba: [0.2, 0.7, 0.854, 1]
    grasp_types: auto
  - name: end_a
    geom: cylinder
    size: [0.0163, 0.0126]
    pos: [-0.0422, 0.0, 0.0163]
    quat: [0.707107, 0.0, 0.707107, 0.0]
    rgba: [0.2, 0.7, 0.854, 1]
    grasp_types: auto
  - name: end_b
    geom: cylinder
    size: [0.0163, 0.0126]
    pos: [0.0422, 0.0, 0.0163]
    quat: [0.707107, 0.0, 0.707107, 0.0]
    rgba: [0.2, 0.7, 0.854, 1]
    grasp_types: auto
- name: shape_237_plate
  mass: 0.206
  friction: 0.87
  parts:
  - name: body
    geom: cylinder
    size: [0.1256, 0.0058]
    pos: [0.0, 0.0, 0.0058]
    rgba: [0.873, 0.125, 0.935, 1]
    grasp_types: auto
- name: shape_238_stacked
  mass: 0.215
  friction: 0.92
  parts:
  - name: base
    geom: box
    size: [0.0538, 0.0571, 0.0078]
    pos: [0.0, 0.0, 0.0078]
    rgba: [0.512, 0.092, 0.138, 1]
    grasp_types: auto
  - name: top
    geom: sphere
    size: [0.04]
    pos: [0.0, 0.0, 0.0556]
    rgba: [0.512, 0.092, 0.138, 1]
    grasp_types: auto
- name: shape_239_lying_can
  mass: 0.072
  friction: 0.68
  parts:
  - name: body
    geom: cylinder
    size: [0.025, 0.0439]
    pos: [0.0, 0.0, 0.025]
    quat: [0.707107, 0.0, 0.707107, 0.0]
    rgba: [0.531, 0.347, 0.327, 1]
    grasp_types: auto
- name: shape_240_can
  mass: 0.056
  friction: 0.64
  parts:
  - name: body
    geom: cylinder
    size: [0.0157, 0.0611]
    pos: [0.0, 0.0, 0.0611]
    rgba: [0.389, 0.085, 0.245, 1]
    grasp_types: auto
- name: shape_241_bottle
  mass: 0.408
  friction: 0.67
  parts:
  - name: body
    geom: cylinder
    size: [0.0409, 0.0523]
    pos: [0.0, 0.0, 0.0523]
    rgba: [0.413, 0.082, 0.468, 1]
    grasp_types: auto
  - name: neck
    geom: cylinder
    size: [0.0125, 0.0294]
    pos: [0.0, 0.0, 0.134]
    rgba: [0.413, 0.082, 0.468, 1]
    grasp_types: auto
  - name: cap
    geom: cylinder
    size: [0.0161, 0.0076]
    pos: [0.0, 0.0, 0.171]
    rgba: [0.413, 0.082, 0.468, 1]
    grasp_types: auto
- name: shape_242_box
  mass: 0.014
  friction: 0.82
  parts:
  - name: body
    geom: box
    size: [0.0124, 0.0286, 0.0124]
    pos: [0.0, 0.0, 0.0]
    rgba: [0.552, 0.461, 0.945, 1]
    grasp_types: auto
- name: shape_243_flat_box
  mass: 0.081
  friction: 0.69
  parts:
  - name: body
    geom: box
    size: [0.0299, 0.0332, 0.0124]
    pos: [0.0, 0.0, 0.0]
    rgba: [0.497, 0.375, 0.85, 1]
    grasp_types: auto
- name: shape_244_rod
  mass: 0.01
  friction: 0.98
  parts:
  - name: body
    geom: capsule
    size: [0.0048, 0.0629]
    pos: [0.0, 0.0, 0.0048]
    quat: [0.707107, 0.0, 0.707107, 0.0]
    rgba: [0.72, 0.625, 0.505, 1]
    grasp_types: auto
- name: shape_245_ball
  mass: 0.01
  friction: 0.67
  parts:
  - name: body
    geom: sphere
    size: [0.0123]
    pos: [0.0, 0.0, 0.0123]
    rgba: [0.525, 0.438, 0.286, 1]
    grasp_types: auto
- name: shape_246_ellipsoid
  mass: 0.014
  friction: 0.61
  parts:
  - name: body
    geom: ellipsoid
    size: [0.0346, 0.0126, 0.011]
    pos: [0.0, 0.0, 0.011]
    rgba: [0.806, 0.166, 0.172, 1]
    grasp_types: auto
- name: shape_247_mug
  mass: 0.249
  friction: 0.72
  parts:
  - name: body
    geom: cylinder
    size: [0.0463, 0.032]
    pos: [0.0, 0.0, 0.032]
    rgba: [0.171, 0.055, 0.484, 1]
    grasp_types: auto
  - name: handle
    geom: capsule
    size: [0.0041, 0.0243]
    pos: [0.0633, 0.0, 0.032]
    rgba: [0.171, 0.055, 0.484, 1]
    grasp_types: auto
  - name: handle_top
    geom: capsule
    size: [0.0041, 0.0126]
    pos: [0.0548, 0.0, 0.0563]
    quat: [0.707107, 0.0, 0.707107, 0.0]
    rgba: [0.171, 0.055, 0.484, 1]
    grasp_types: auto
  - name: handle_bottom
    geom: capsule
    size: [0.0041, 0.0126]
    pos: [0.0548, 0.0, 0.0077]
    quat: [0.707107, 0.0, 0.707107, 0.0]
    rgba: [0.171, 0.055, 0.484, 1]
    grasp_types: auto
- name: shape_248_tool
  mass: 0.053
  friction: 0.59
  parts:
  - name: handle
    geom: capsule
    size: [0.0077, 0.0821]
    pos: [0.0, 0.0, 0.0077]
    quat: [0.707107, 0.0, 0.707107, 0.0]
    rgba: [0.119, 0.896, 0.404, 1]
    grasp_types: auto
  - name: head
    geom: ellipsoid
    size: [0.0247, 0.0323, 0.0135]
    pos: [0.1019, 0.0, 0.0135]
    rgba: [0.119, 0.896, 0.404, 1]
    grasp_types: auto
- name: shape_249_pan
  mass: 0.25
  friction: 0.65
  parts:
  - name: body
    geom: cylinder
    size: [0.0789, 0.0143]
    pos: [0.0, 0.0, 0.0143]
    rgba: [0.947, 0.148, 0.558, 1]
    grasp_types: auto
  - name: handle
    geom: capsule
    size: [0.0115, 0.0513]
    pos: [0.1302, 0.0, 0.0143]
    quat: [0.707107, 0.0, 0.707107, 0.0]
    rgba: [0.947, 0.148, 0.558, 1]
    grasp_types: auto
- name: shape_250_jar
  mass: 0.544
  friction: 0.79
  parts:
  - name: body
    geom: cylinder
    size: [0.0531, 0.0448]
    pos: [0.0, 0.0, 0.0448]
    rgba: [0.45, 0.124, 0.486, 1]
    grasp_types: auto
  - name: lid
    geom: cylinder
    size: [0.0543, 0.0089]
    pos: [0.0, 0.0, 0.0985]
    rgba: [0.45, 0.124, 0.486, 1]
    grasp_types: auto
- name: shape_251_dumbbell
  mass: 0.093
  friction: 0.52
  parts:
  - name: bar
    geom: capsule
    size: [0.0097, 0.0581]
    pos: [0.0, 0.0, 0.035]
    quat: [0.707107, 0.0, 0.707107, 0.0]
    rgba: [0.447, 0.691, 0.872, 1]
    grasp_types: auto
  - name: end_a
    geom: cylinder
    size: [0.035, 0.0167]
    pos: [-0.0581, 0.0, 0.035]
    quat: [0.707107, 0.0, 0.707107, 0.0]
    rgba: [0.447, 0.691, 0.872, 1]
    grasp_types: auto
  - name: end_b
    geom: cylinder
    size: [0.035, 0.0167]
    pos: [0.0581, 0.0, 0.035]
    quat: [0.707107, 0.0, 0.707107, 0.0]
    rgba: [0.447, 0.691, 0.872, 1]
    grasp_types: auto
- name: shape_252_plate
  mass: 0.305
  friction: 0.7
  parts:
  - name: body
    geom: cylinder
    size: [0.1361, 0.0072]
    pos: [0.0, 0.0, 0.0072]
    rgba: [0.097, 0.644, 0.137, 1]
    grasp_types: auto
- name: shape_253_stacked
  mass: 0.274
  friction: 0.85
  parts:
  - name: base
    geom: box
    size: [0.0502, 0.0623, 0.0231]
    pos: [0.0, 0.0, 0.0231]
    rgba: [0.932, 0.176, 0.654, 1]
    grasp_types: auto
  - name: top
    geom: sphere
    size: [0.0224]
    pos: [0.0, 0.0, 0.0686]
    rgba: [0.932, 0.176, 0.654, 1]
    grasp_types: auto
- name: shape_254_lying_can
  mass: 0.098
  friction: 0.73
  parts:
  - name: body
    geom: cylinder
    size: [0.0264, 0.0313]
    pos: [0.0, 0.0, 0.0264]
    quat: [0.707107, 0.0, 0.707107, 0.0]
    rgba: [0.09, 0.316, 0.138, 1]
    grasp_types: auto
- name: shape_255_can
  mass: 0.442
  friction: 0.97
  parts:
  - name: body
    geom: cylinder
    size: [0.0338, 0.0732]
    pos: [0.0, 0.0, 0.0732]
    rgba: [0.093, 0.423, 0.665, 1]
    grasp_types: auto
- name: shape_256_bottle
  mass: 0.307
  friction: 0.83
  parts:
  - name: body
    geom: cylinder
    size: [0.0273, 0.0788]
    pos: [0.0, 0.0, 0.0788]
    rgba: [0.814, 0.201, 0.892, 1]
    grasp_types: auto
  - name: neck
    geom: cylinder
    size: [0.0153, 0.0106]
    pos: [0.0, 0.0, 0.1682]
    rgba: [0.814, 0.201, 0.892, 1]
    grasp_types: auto
  - name: cap
    geom: cylinder
    size: [0.0192, 0.0074]
    pos: [0.0, 0.0, 0.1862]
    rgba: [0.814, 0.201, 0.892, 1]
    grasp_types: auto
- name: shape_257_box
  mass: 0.037
  friction: 0.94
  parts:
  - name: body
    geom: box
    size: [0.0128, 0.0262, 0.0391]
    pos: [0.0, 0.0, 0.0]
    rgba: [0.412, 0.854, 0.546, 1]
    grasp_types: auto
- name: shape_258_flat_box
  mass: 0.056
  friction: 0.72
  parts:
  - name: body
    geom: box
    size: [0.0374, 0.0208, 0.0102]
    pos: [0.0, 0.0, 0.0]
    rgba: [0.777, 0.311, 0.489, 1]
    grasp_types: auto
- name: shape_259_rod
  mass: 0.019
  friction: 0.85
  parts:
  - name: body
    geom: cylinder
    size: [0.0079, 0.0828]
    pos: [0.0, 0.0, 0.0079]
    quat: [0.707107, 0.0, 0.707107, 0.0]
    rgba: [0.629, 0.08, 0.896, 1]
    grasp_types: auto
- name: shape_260_ball
  mass: 0.136
  friction: 0.63
  parts:
  - name: body
    geom: sphere
    size: [0.0359]
    pos: [0.0, 0.0, 0.0359]
    rgba: [0.198, 0.945, 0.758, 1]
    grasp_types: auto
- name: shape_261_ellipsoid
  mass: 0.013
  friction: 0.66
  parts:
  - name: body
    geom: ellipsoid
    size: [0.0152, 0.0117, 0.0272]
    pos: [0.0, 0.0, 0.0272]
    rgba: [0.24, 0.429, 0.735, 1]
    grasp_types: auto
- name: shape_262_mug
  mass: 0.103
  friction: 0.66
  parts:
  - name: body
    geom: cylinder
    size: [0.0269, 0.039]
    pos: [0.0, 0.0, 0.039]
    rgba: [0.373, 0.398, 0.417, 1]
    grasp_types: auto
  - name: handle
    geom: capsule
    size: [0.0047, 0.0244]
    pos: [0.0467, 0.0, 0.039]
    rgba: [0.373, 0.398, 0.417, 1]
    grasp_types: auto
  - name: handle_top
    geom: capsule
    size: [0.0047, 0.0146]
    pos: [0.0368, 0.0, 0.0634]
    quat: [0.707107, 0.0, 0.707107, 0.0]
    rgba: [0.373, 0.398, 0.417, 1]
    grasp_types: auto
  - name: handle_bottom
    geom: capsule
    size: [0.0047, 0.0146]
    pos: [0.0368, 0.0, 0.0146]
    quat: [0.707107, 0.0, 0.707107, 0.0]
    rgba: [0.373, 0.398, 0.417, 1]
    grasp_types: auto
- name: shape_263_tool
  mass: 0.052
  friction: 0.75
  parts:
  - name: handle
    geom: capsule
    size: [0.0138, 0.0683]
    pos: [0.0, 0.0, 0.0138]
    quat: [0.707107, 0.0, 0.707107, 0.0]
    rgba: [0.586, 0.805, 0.719, 1]
    grasp_types: auto
  - name: head
    geom: cylinder
    size: [0.0224, 0.0144]
    pos: [0.0862, 0.0, 0.0224]
    quat: [0.707107, 0.707107, 0, 0]
    rgba: [0.586, 0.805, 0.719, 1]
    grasp_types: auto
- name: shape_264_pan
  mass: 0.321
  friction: 0.68
  parts:
  - name: body
    geom: cylinder
    size: [0.0752, 0.0203]
    pos: [0.0, 0.0, 0.0203]
    rgba: [0.16, 0.095, 0.629, 1]
    grasp_types: auto
  - name: handle
    geom: capsule
    size: [0.0093, 0.0698]
    pos: [0.145, 0.0, 0.0203]
    quat: [0.707107, 0.0, 0.707107, 0.0]
    rgba: [0.16, 0.095, 0.629, 1]
    grasp_types: auto
- name: shape_265_jar
  mass: 0.314
  friction: 0.88
  parts:
  - name: body
    geom: cylinder
    size: [0.056, 0.0295]
    pos: [0.0, 0.0, 0.0295]
    rgba: [0.223, 0.936, 0.597, 1]
    grasp_types: auto
  - name: lid
    geom: cylinder
    size: [0.0606, 0.0062]
    pos: [0.0, 0.0, 0.0652]
    rgba: [0.223, 0.936, 0.597, 1]
    grasp_types: auto
- name: shape_266_dumbbell
  mass: 0.082
  friction: 0.51
  parts:
  - name: bar
    geom: capsule
    size: [0.009, 0.0538]
    pos: [0.0, 0.0, 0.023]
    quat: [0.707107, 0.0, 0.707107, 0.0]
    rgba: [0.795, 0.686, 0.285, 1]
    grasp_types: auto
  - name: end_a
    geom: sphere
    size: [0.023]
    pos: [-0.0538, 0.0, 0.023]
    rgba: [0.795, 0.686, 0.285, 1]
    grasp_types: auto
  - name: end_b
    geom: sphere
    size: [0.023]
    pos: [0.0538, 0.0, 0.023]
    rgba: [0.795, 0.686, 0.285, 1]
    grasp_types: auto
- name: shape_267_plate
  mass: 0.254
  friction: 0.53
  parts:
  - name: body
    geom: cylinder
    size: [0.1153, 0.0043]
    pos: [0.0, 0.0, 0.0043]
    rgba: [0.327, 0.852, 0.227, 1]
    grasp_types: auto
- name: shape_268_stacked
  mass: 0.665
  friction: 0.7
  parts:
  - name: base
    geom: box
    size: [0.0442, 0.0582, 0.0138]
    pos: [0.0, 0.0, 0.0138]
    rgba: [0.428, 0.316, 0.62, 1]
    grasp_types: auto
  - name: top
    geom: cylinder
    size: [0.0438, 0.0518]
    pos: [0.0, 0.0, 0.0794]
    rgba: [0.428, 0.316, 0.62, 1]
    grasp_types: auto
- name: shape_269_lying_can
  mass: 0.483
  friction: 0.75
  parts:
  - name: body
    geom: cylinder
    size: [0.0471, 0.0778]
    pos: [0.0, 0.0, 0.0471]
    quat: [0.707107, 0.0, 0.707107, 0.0]
    rgba: [0.599, 0.311, 0.935, 1]
    grasp_types: auto
- name: shape_270_can
  mass: 0.075
  friction: 0.52
  parts:
  - name: body
    geom: cylinder
    size: [0.0251, 0.0499]
    pos: [0.0, 0.0, 0.0499]
    rgba: [0.375, 0.692, 0.783, 1]
    grasp_types: auto
- name: shape_271_bottle
  mass: 0.313
  friction: 0.73
  parts:
  - name: body
    geom: cylinder
    size: [0.0287, 0.11]
    pos: [0.0, 0.0, 0.11]
    rgba: [0.109, 0.606, 0.783, 1]
    grasp_types: auto
  - name: neck
    geom: cylinder
    size: [0.0127, 0.0215]
    pos: [0.0, 0.0, 0.2415]
    rgba: [0.109, 0.606, 0.783, 1]
    grasp_types: auto
  - name: cap
    geom: cylinder
    size: [0.0146, 0.01]
    pos: [0.0, 0.0, 0.273]
    rgba: [0.109, 0.606, 0.783, 1]
    grasp_types: auto
- name: shape_272_box
  mass: 0.08
  friction: 0.61
  parts:
  - name: body
    geom: box
    size: [0.0182, 0.0275, 0.0475]
    pos: [0.0, 0.0, 0.0]
    rgba: [0.05, 0.088, 0.52, 1]
    grasp_types: auto
- name: shape_273_flat_box
  mass: 0.132
  friction: 0.57
  parts:
  - name: body
    geom: box
    size: [0.0484, 0.0429, 0.0123]
    pos: [0.0, 0.0, 0.0]
    rgba: [0.23, 0.831, 0.813, 1]
    grasp_types: auto
- name: shape_274_rod
  mass: 0.011
  friction: 0.54
  parts:
  - name: body
    geom: cylinder
    size: [0.0089, 0.0436]
    pos: [0.0, 0.0, 0.0089]
    quat: [0.707107, 0.0, 0.707107, 0.0]
    rgba: [0.188, 0.84, 0.523, 1]
    grasp_types: auto
- name: shape_275_ball
  mass: 0.094
  friction: 0.57
  parts:
  - name: body
    geom: sphere
    size: [0.0338]
    pos: [0.0, 0.0, 0.0338]
    rgba: [0.404, 0.157, 0.123, 1]
    grasp_types: auto
- name: shape_276_ellipsoid
  mass: 0.13
  friction: 0.54
  parts:
  - name: body
    geom: ellipsoid
    size: [0.018, 0.058, 0.0355]
    pos: [0.0, 0.0, 0.0355]
    rgba: [0.701, 0.929, 0.216, 1]
    grasp_types: auto
- name: shape_277_mug
  mass: 0.381
  friction: 0.94
  parts:
  - name: body
    geom: cylinder
    size: [0.0427, 0.0379]
    pos: [0.0, 0.0, 0.0379]
    rgba: [0.402, 0.371, 0.897, 1]
    grasp_types: auto
  - name: handle
    geom: capsule
    size: [0.0079, 0.0249]
    pos: [0.0702, 0.0, 0.0379]
    rgba: [0.402, 0.371, 0.897, 1]
    grasp_types: auto
  - name: handle_top
    geom: capsule
    size: [0.0079, 0.0217]
    pos: [0.0565, 0.0, 0.0628]
    quat: [0.707107, 0.0, 0.707107, 0.0]
    rgba: [0.402, 0.371, 0.897, 1]
    grasp_types: auto
  - name: handle_bottom
    geom: capsule
    size: [0.0079, 0.0217]
    pos: [0.0565, 0.0, 0.013]
    quat: [0.707107, 0.0, 0.707107, 0.0]
    rgba: [0.402, 0.371, 0.897, 1]
    grasp_types: auto
- name: shape_278_tool
  mass: 0.032
  friction: 0.71
  parts:
  - name: handle
    geom: capsule
    size: [0.0126, 0.0408]
    pos: [0.0, 0.0, 0.0126]
    quat: [0.707107, 0.0, 0.707107, 0.0]
    rgba: [0.867, 0.303, 0.752, 1]
    grasp_types: auto
  - name: head
    geom: ellipsoid
    size: [0.0413, 0.0132, 0.0083]
    pos: [0.0738, 0.0, 0.0083]
    rgba: [0.867, 0.303, 0.752, 1]
    grasp_types: auto
- name: shape_279_pan
  mass: 0.791
  friction: 0.86
  parts:
  - name: body
    geom: cylinder
    size: [0.0585, 0.0413]
    pos: [0.0, 0.0, 0.0413]
    rgba: [0.849, 0.383, 0.947, 1]
    grasp_types: auto
  - name: handle
    geom: capsule
    size: [0.0143, 0.0673]
    pos: [0.1258, 0.0, 0.0413]
    quat: [0.707107, 0.0, 0.707107, 0.0]
    rgba: [0.849, 0.383, 0.947, 1]
    grasp_types: auto
- name: shape_280_jar
  mass: 0.188
  friction: 0.69
  parts:
  - name: body
    geom: cylinder
    size: [0.0265, 0.0713]
    pos: [0.0, 0.0, 0.0713]
    rgba: [0.482, 0.119, 0.319, 1]
    grasp_types: auto
  - name: lid
    geom: cylinder
    size: [0.031, 0.0058]
    pos: [0.0, 0.0, 0.1484]
    rgba: [0.482, 0.119, 0.319, 1]
    grasp_types: auto
- name: shape_281_dumbbell
  mass: 0.208
  friction: 0.7
  parts:
  - name: bar
    geom: capsule
    size: [0.014, 0.0802]
    pos: [0.0, 0.0, 0.0302]
    quat: [0.707107, 0.0, 0.707107, 0.0]
    rgba: [0.865, 0.179, 0.597, 1]
    grasp_types: auto
  - name: end_a
    geom: sphere
    size: [0.0302]
    pos: [-0.0802, 0.0, 0.0302]
    rgba: [0.865, 0.179, 0.597, 1]
    grasp_types: auto
  - name: end_b
    geom: sphere
    size: [0.0302]
    pos: [0.0802, 0.0, 0.0302]
    rgba: [0.865, 0.179, 0.597, 1]
    grasp_types: auto
- name: shape_282_plate
  mass: 0.071
  friction: 0.86
  parts:
  - name: body
    geom: cylinder
    size: [0.048, 0.008]
    pos: [0.0, 0.0, 0.008]
    rgba: [0.882, 0.267, 0.902, 1]
    grasp_types: auto
- name: shape_283_stacked
  mass: 0.031
  friction: 0.74
  parts:
  - name: base
    geom: box
    size: [0.041, 0.0251, 0.0058]
    pos: [0.0, 0.0, 0.0058]
    rgba: [0.454, 0.363, 0.695, 1]
    grasp_types: auto
  - name: top
    geom: cylinder
    size: [0.0083, 0.0215]
    pos: [0.0, 0.0, 0.0331]
    rgba: [0.454, 0.363, 0.695, 1]
    grasp_types: auto
- name: shape_284_lying_can
  mass: 0.109
  friction: 0.51
  parts:
  - name: body
    geom: cylinder
    size: [0.0176, 0.0813]
    pos: [0.0, 0.0, 0.0176]
    quat: [0.707107, 0.0, 0.707107, 0.0]
    rgba: [0.325, 0.737, 0.666, 1]
    grasp_types: auto
- name: shape_285_can
  mass: 0.549
  friction: 0.99
  parts:
  - name: body
    geom: cylinder
    size: [0.0447, 0.0667]
    pos: [0.0, 0.0, 0.0667]
    rgba: [0.596, 0.802, 0.239, 1]
    grasp_types: auto
- name: shape_286_bottle
  mass: 0.416
  friction: 0.93
  parts:
  - name: body
    geom: cylinder
    size: [0.0392, 0.1033]
    pos: [0.0, 0.0, 0.1033]
    rgba: [0.308, 0.464, 0.305, 1]
    grasp_types: auto
  - name: neck
    geom: cylinder
    size: [0.0115, 0.011]
    pos: [0.0, 0.0, 0.2176]
    rgba: [0.308, 0.464, 0.305, 1]
    grasp_types: auto
  - name: cap
    geom: cylinder
    size: [0.014, 0.0103]
    pos: [0.0, 0.0, 0.2389]
    rgba: [0.308, 0.464, 0.305, 1]
    grasp_types: auto
- name: shape_287_box
  mass: 0.815
  friction: 0.85
  parts:
  - name: body
    geom: box
    size: [0.0502, 0.0343, 0.0754]
    pos: [0.0, 0.0, 0.0]
    rgba: [0.271, 0.657, 0.905, 1]
    grasp_types: auto
- name: shape_288_flat_box
  mass: 0.083
  friction: 0.94
  parts:
  - name: body
    geom: box
    size: [0.1126, 0.0284, 0.0059]
    pos: [0.0, 0.0, 0.0]
    rgba: [0.059, 0.675, 0.826, 1]
    grasp_types: auto
- name: shape_289_rod
  mass: 0.097
  friction: 0.9
  parts:
  - name: body
    geom: capsule
    size: [0.0181, 0.1103]
    pos: [0.0, 0.0, 0.0181]
    quat: [0.707107, 0.0, 0.707107, 0.0]
    rgba: [0.759, 0.602, 0.908, 1]
    grasp_types: auto
- name: shape_290_ball
  mass: 0.026
  friction: 0.93
  parts:
  - name: body
    geom: sphere
    size: [0.0268]
    pos: [0.0, 0.0, 0.0268]
    rgba: [0.278, 0.078, 0.886, 1]
    grasp_types: auto
- name: shape_291_ellipsoid
  mass: 0.058
  friction: 0.89
  parts:
  - name: body
    geom: ellipsoid
    size: [0.0231, 0.0497, 0.0175]
    pos: [0.0, 0.0, 0.0175]
    rgba: [0.648, 0.379, 0.352, 1]
    grasp_types: auto
- name: shape_292_mug
  mass: 0.139
  friction: 0.65
  parts:
  - name: body
    geom: cylinder
    size: [0.0279, 0.0322]
    pos: [0.0, 0.0, 0.0322]
    rgba: [0.881, 0.866, 0.606, 1]
    grasp_types: auto
  - name: handle
    geom: capsule
    size: [0.0048, 0.0184]
    pos: [0.0416, 0.0, 0.0322]
    rgba: [0.881, 0.866, 0.606, 1]
    grasp_types: auto
  - name: handle_top
    geom: capsule
    size: [0.0048, 0.0117]
    pos: [0.0348, 0.0, 0.0506]
    quat: [0.707107, 0.0, 0.707107, 0.0]
    rgba: [0.881, 0.866, 0.606, 1]
    grasp_types: auto
  - name: handle_bottom
    geom: capsule
    size: [0.0048, 0.0117]
    pos: [0.0348, 0.0, 0.0138]
    quat: [0.707107, 0.0, 0.707107, 0.0]
    rgba: [0.881, 0.866, 0.606, 1]
    grasp_types: auto
- name: shape_293_tool
  mass: 0.027
  friction: 0.56
  parts:
  - name: handle
    geom: capsule
    size: [0.0067, 0.0579]
    pos: [0.0, 0.0, 0.0067]
    quat: [0.707107, 0.0, 0.707107, 0.0]
    rgba: [0.72, 0.524, 0.131, 1]
    grasp_types: auto
  - name: head
    geom: ellipsoid
    size: [0.0155, 0.0306, 0.0094]
    pos: [0.0703, 0.0, 0.0094]
    rgba: [0.72, 0.524, 0.131, 1]
    grasp_types: auto
- name: shape_294_pan
  mass: 0.622
  friction: 0.54
  parts:
  - name: body
    geom: cylinder
    size: [0.1144, 0.0228]
    pos: [0.0, 0.0, 0.0228]
    rgba: [0.174, 0.786, 0.102, 1]
    grasp_types: auto
  - name: handle
    geom: capsule
    size: [0.0114, 0.0405]
    pos: [0.1549, 0.0, 0.0228]
    quat: [0.707107, 0.0, 0.707107, 0.0]
    rgba: [0.174, 0.786, 0.102, 1]
    grasp_types: auto
- name: shape_295_jar
  mass: 0.327
  friction: 0.77
  parts:
  - name: body
    geom: cylinder
    size: [0.0291, 0.0599]
    pos: [0.0, 0.0, 0.0599]
    rgba: [0.736, 0.108, 0.273, 1]
    grasp_types: auto
  - name: lid
    geom: cylinder
    size: [0.0324, 0.0095]
    pos: [0.0, 0.0, 0.1293]
    rgba: [0.736, 0.108, 0.273, 1]
    grasp_types: auto
- name: shape_296_dumbbell
  mass: 0.298
  friction: 0.62
  parts:
  - name: bar
    geom: capsule
    size: [0.013, 0.0878]
    pos: [0.0, 0.0, 0.0467]
    quat: [0.707107, 0.0, 0.707107, 0.0]
    rgba: [0.532, 0.11, 0.093, 1]
    grasp_types: auto
  - name: end_a
    geom: cylinder
    size: [0.0467, 0.0138]
    pos: [-0.0878, 0.0, 0.0467]
    quat: [0.707107, 0.0, 0.707107, 0.0]
    rgba: [0.532, 0.11, 0.093, 1]
    grasp_types: auto
  - name: end_b
    geom: cylinder
    size: [0.0467, 0.0138]
    pos: [0.0878, 0.0, 0.0467]
    quat: [0.707107, 0.0, 0.707107, 0.0]
    rgba: [0.532, 0.11, 0.093, 1]
    grasp_types: auto
- name: shape_297_plate
  mass: 0.038
  friction: 0.98
  parts:
  - name: body
    geom: cylinder
    size: [0.0622, 0.0045]
    pos: [0.0, 0.0, 0.0045]
    rgba: [0.47, 0.885, 0.257, 1]
    grasp_types: auto
- name: shape_298_stacked
  mass: 0.1
  friction: 0.54
  parts:
  - name: base
    geom: box
    size: [0.0484, 0.0334, 0.0123]
    pos: [0.0, 0.0, 0.0123]
    rgba: [0.33, 0.085, 0.185, 1]
    grasp_types: auto
  - name: top
    geom: sphere
    size: [0.014]
    pos: [0.0, 0.0, 0.0386]
    rgba: [0.33, 0.085, 0.185, 1]
    grasp_types: auto
- name: shape_299_lying_can
  mass: 0.098
  friction: 0.64
  parts:
  - name: body
    geom: cylinder
    size: [0.0221, 0.0682]
    pos: [0.0, 0.0, 0.0221]
    quat: [0.707107, 0.0, 0.707107, 0.0]
    rgba: [0.826, 0.256, 0.377, 1]
    grasp_types: auto
