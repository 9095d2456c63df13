# Written by gtd-data import-meshes /tmp/pbdata_import/pybullet_data (--scale auto, --upright stable, --size-range 0.03 0.3, --density 500).
# Metres, kilograms, quaternions (w, x, y, z); object z up, z = 0 its lowest point.
version: 1
objects:
- name: pb_duck
  mass: 0.07474
  parts:
  - name: body
    mesh: pybullet_data/duck.obj
    collision: pybullet_data/duck_vhacd.obj
    texture: pybullet_data/duckCM.png
    scale: 0.05
    pos: [-0.04177135, -0.001567385, 0.03147932]
    quat: [0.6637896, -0.05265545, 0.09837309, -0.7395495]
    grasp_types: auto
- name: pb_teddy2
  mass: 0.05045
  parts:
  - name: body
    mesh: pybullet_data/teddy2_VHACD_CHs.obj
    rgba: [1.0, 0.4, 0.4, 1.0]
    scale: 0.1
    pos: [0.08196315, 0.05775849, 0.02920448]
    quat: [0.1320622, 0.5605034, -0.7644482, 0.2898526]
    grasp_types: auto
- name: pb_jenga
  mass: 0.1125
  parts:
  - name: body
    mesh: pybullet_data/jenga/jenga.obj
    texture: pybullet_data/jenga/jenga.png
    scale: [0.15, 0.05, 0.03]
    pos: [0.0, 0.0, 0.015]
    quat: [0.0, 0.0, 1.0, 0.0]
    grasp_types: auto
- name: pb_010
  mass: 0.06875
  parts:
  - name: body
    mesh: pybullet_data/random_urdfs/010/010.obj
    rgba: [0.65, 0.23, 0.15, 1.0]
    scale: 0.015
    pos: [-0.01098346, -0.001839801, 0.02781642]
    quat: [0.356956, -0.5624272, 0.6319998, 0.3960232]
    grasp_types: auto
- name: pb_035
  mass: 0.05895
  parts:
  - name: body
    mesh: pybullet_data/random_urdfs/035/035.obj
    rgba: [0.12, 0.4, 0.87, 1.0]
    scale: 0.015
    pos: [-0.006287422, 0.01211371, 0.03283844]
    quat: [0.8123372, 0.1667788, -0.1107534, -0.5477471]
    grasp_types: auto
- name: pb_060
  mass: 0.05944
  parts:
  - name: body
    mesh: pybullet_data/random_urdfs/060/060.obj
    rgba: [0.69, 0.22, 0.95, 1.0]
    scale: 0.015
    pos: [-0.003516705, -0.001813052, 0.01542264]
    quat: [0.5498422, -0.4354815, 0.526301, 0.4806627]
    grasp_types: auto
- name: pb_085
  mass: 0.08127
  parts:
  - name: body
    mesh: pybullet_data/random_urdfs/085/085.obj
    rgba: [0.49, 0.97, 0.89, 1.0]
    scale: 0.015
    pos: [-0.001333226, 0.00845736, 0.01616882]
    quat: [0.2720775, -0.6526837, 0.2720698, 0.652653]
    grasp_types: auto
- name: pb_135
  mass: 0.0642
  parts:
  - name: body
    mesh: pybullet_data/random_urdfs/135/135.obj
    rgba: [0.98, 0.33, 0.17, 1.0]
    scale: 0.015
    pos: [0.01158736, -0.01250289, 0.02300867]
    quat: [0.6970494, 0.3494048, 0.3909566, -0.4890719]
    grasp_types: auto
- name: pb_160
  mass: 0.08117
  parts:
  - name: body
    mesh: pybullet_data/random_urdfs/160/160.obj
    rgba: [0.39, 0.31, 0.98, 1.0]
    scale: 0.015
    pos: [-0.0003553506, -0.007612784, 0.03443127]
    quat: [0.2379298, -0.6710612, 0.2293948, -0.6636598]
    grasp_types: auto
- name: pb_185
  mass: 0.03981
  parts:
  - name: body
    mesh: pybullet_data/random_urdfs/185/185.obj
    rgba: [0.65, 0.39, 0.23, 1.0]
    scale: 0.015
    pos: [-0.000480405, 0.000346383, 0.01433153]
    quat: [0.4048259, 0.5752206, 0.5812102, -0.4091844]
    grasp_types: auto
- name: pb_210
  mass: 0.08627
  parts:
  - name: body
    mesh: pybullet_data/random_urdfs/210/210.obj
    rgba: [0.81, 0.32, 0.13, 1.0]
    scale: 0.015
    pos: [0.003279016, 0.0001663312, 0.0272913]
    quat: [0.09884039, -0.7004379, -0.699632, 0.10066]
    grasp_types: auto
- name: pb_235
  mass: 0.06488
  parts:
  - name: body
    mesh: pybullet_data/random_urdfs/235/235.obj
    rgba: [0.7, 0.97, 0.93, 1.0]
    scale: 0.015
    pos: [-0.01712922, -3.628084e-05, 0.01599859]
    quat: [0.492693, -0.5020426, -0.5049541, -0.5002281]
    grasp_types: auto
- name: pb_260
  mass: 0.04827
  parts:
  - name: body
    mesh: pybullet_data/random_urdfs/260/260.obj
    rgba: [0.39, 0.92, 0.19, 1.0]
    scale: 0.015
    pos: [-0.000977834, 0.007534433, 0.01533634]
    quat: [0.01853831, -0.8276529, -0.5602813, -0.02705225]
    grasp_types: auto
- name: pb_285
  mass: 0.04471
  parts:
  - name: body
    mesh: pybullet_data/random_urdfs/285/285.obj
    rgba: [0.67, 0.0, 0.16, 1.0]
    scale: 0.015
    pos: [0.004997178, -0.004625302, 0.02764244]
    quat: [0.3043929, -0.8210276, 0.452804, 0.1680095]
    grasp_types: auto
- name: pb_310
  mass: 0.0854
  parts:
  - name: body
    mesh: pybullet_data/random_urdfs/310/310.obj
    rgba: [0.61, 0.91, 0.39, 1.0]
    scale: 0.015
    pos: [-0.002216155, 0.001420279, 0.03625967]
    quat: [0.07177017, 0.8963261, -0.3758164, -0.2240771]
    grasp_types: auto
- name: pb_335
  mass: 0.06624
  parts:
  - name: body
    mesh: pybullet_data/random_urdfs/335/335.obj
    rgba: [0.11, 0.12, 0.87, 1.0]
    scale: 0.015
    pos: [0.0001675129, -0.004270412, 0.01606847]
    quat: [0.007696879, 0.0, 0.0, -0.9999704]
    grasp_types: auto
- name: pb_360
  mass: 0.01588
  parts:
  - name: body
    mesh: pybullet_data/random_urdfs/360/360.obj
    rgba: [0.84, 0.12, 0.43, 1.0]
    scale: 0.015
    pos: [0.006898956, 0.0002300829, 0.03028895]
    quat: [0.004360486, 0.004355598, 0.7070934, 0.7070933]
    grasp_types: auto
- name: pb_385
  mass: 0.09106
  parts:
  - name: body
    mesh: pybullet_data/random_urdfs/385/385.obj
    rgba: [0.05, 0.14, 0.66, 1.0]
    scale: 0.015
    pos: [0.004385379, -0.000458769, 0.01656538]
    quat: [0.4928135, -0.507085, 0.4928133, 0.5070844]
    grasp_types: auto
- name: pb_410
  mass: 0.08743
  parts:
  - name: body
    mesh: pybullet_data/random_urdfs/410/410.obj
    rgba: [0.27, 0.44, 0.42, 1.0]
    scale: 0.015
    pos: [0.001754902, 0.01064551, 0.01634299]
    quat: [0.9999414, 0.001889076, -0.00650665, -0.008444249]
    grasp_types: auto
- name: pb_435
  mass: 0.06712
  parts:
  - name: body
    mesh: pybullet_data/random_urdfs/435/435.obj
    rgba: [0.59, 0.1, 0.68, 1.0]
    scale: 0.015
    pos: [0.004821545, -0.004252242, 0.03478386]
    quat: [0.003665461, -0.7441419, -0.3232924, -0.5845694]
    grasp_types: auto
- name: pb_460
  mass: 0.04687
  parts:
  - name: body
    mesh: pybullet_data/random_urdfs/460/460.obj
    rgba: [0.29, 0.59, 0.79, 1.0]
    scale: 0.015
    pos: [0.00656733, -8.800842e-05, 0.01512673]
    quat: [0.502805, 0.499231, -0.4935997, 0.5042964]
    grasp_types: auto
- name: pb_485
  mass: 0.04531
  parts:
  - name: body
    mesh: pybullet_data/random_urdfs/485/485.obj
    rgba: [0.17, 0.14, 0.37, 1.0]
    scale: 0.015
    pos: [-4.902932e-05, -0.0002767757, 0.01577329]
    quat: [0.485202, -0.5119698, -0.5090616, -0.493277]
    grasp_types: auto
- name: pb_510
  mass: 0.05419
  parts:
  - name: body
    mesh: pybullet_data/random_urdfs/510/510.obj
    rgba: [0.49, 0.73, 0.09, 1.0]
    scale: 0.015
    pos: [-0.01283432, 0.01629318, 0.01535302]
    quat: [0.3997242, -0.5718638, 0.3848145, 0.6042435]
    grasp_types: auto
- name: pb_535
  mass: 0.07692
  parts:
  - name: body
    mesh: pybullet_data/random_urdfs/535/535.obj
    rgba: [0.41, 0.98, 0.15, 1.0]
    scale: 0.015
    pos: [-0.002774862, -0.0006011448, 0.01656254]
    quat: [0.4874358, 0.5082907, 0.4907166, -0.5130733]
    grasp_types: auto
- name: pb_560
  mass: 0.08043
  parts:
  - name: body
    mesh: pybullet_data/random_urdfs/560/560.obj
    rgba: [0.44, 0.68, 0.89, 1.0]
    scale: 0.015
    pos: [0.01305694, -0.0003695736, 0.02791213]
    quat: [0.09666822, -0.7001746, -0.700389, 0.09932793]
    grasp_types: auto
- name: pb_585
  mass: 0.04939
  parts:
  - name: body
    mesh: pybullet_data/random_urdfs/585/585.obj
    rgba: [0.87, 0.6, 0.2, 1.0]
    scale: 0.015
    pos: [-0.005194955, -0.0001186716, 0.01506605]
    quat: [0.5181307, 0.4818022, 0.4802666, -0.5184122]
    grasp_types: auto
- name: pb_610
  mass: 0.08563
  parts:
  - name: body
    mesh: pybullet_data/random_urdfs/610/610.obj
    rgba: [0.96, 0.19, 0.25, 1.0]
    scale: 0.015
    pos: [-0.006059322, -0.004062157, 0.01657882]
    quat: [0.5000017, -0.5000031, -0.4999974, -0.4999977]
    grasp_types: auto
- name: pb_635
  mass: 0.05144
  parts:
  - name: body
    mesh: pybullet_data/random_urdfs/635/635.obj
    rgba: [0.4, 0.86, 0.82, 1.0]
    scale: 0.015
    pos: [-0.01318552, -0.01587837, 0.04063239]
    quat: [0.1398791, 0.3869751, -0.07949436, -0.9079453]
    grasp_types: auto
- name: pb_660
  mass: 0.02894
  parts:
  - name: body
    mesh: pybullet_data/random_urdfs/660/660.obj
    rgba: [0.01, 0.31, 0.53, 1.0]
    scale: 0.015
    pos: [0.0008968019, 0.0003904038, 0.01478249]
    quat: [0.6289273, 0.2589567, 0.6519465, -0.3351981]
    grasp_types: auto
- name: pb_685
  mass: 0.04861
  parts:
  - name: body
    mesh: pybullet_data/random_urdfs/685/685.obj
    rgba: [0.46, 0.67, 0.56, 1.0]
    scale: 0.015
    pos: [0.01716888, -6.12592e-05, 0.01539415]
    quat: [0.008641817, 0.7070893, 0.707054, -0.004974979]
    grasp_types: auto
- name: pb_710
  mass: 0.05123
  parts:
  - name: body
    mesh: pybullet_data/random_urdfs/710/710.obj
    rgba: [0.42, 0.08, 0.16, 1.0]
    scale: 0.015
    pos: [-0.0001081059, 0.006351314, 0.01533021]
    quat: [0.001037639, -0.7006479, 0.001018941, 0.7135057]
    grasp_types: auto
- name: pb_735
  mass: 0.1105
  parts:
  - name: body
    mesh: pybullet_data/random_urdfs/735/735.obj
    rgba: [0.51, 0.75, 0.2, 1.0]
    scale: 0.015
    pos: [-0.003976395, -0.002185567, 0.01671858]
    quat: [1.0, 0.0, 0.0, 0.0]
    grasp_types: auto
- name: pb_760
  mass: 0.06374
  parts:
  - name: body
    mesh: pybullet_data/random_urdfs/760/760.obj
    rgba: [0.83, 0.34, 0.91, 1.0]
    scale: 0.015
    pos: [0.003965584, 1.372223e-05, 0.03664293]
    quat: [0.6637884, 0.4016512, 0.1899359, -0.6016524]
    grasp_types: auto
- name: pb_785
  mass: 0.04768
  parts:
  - name: body
    mesh: pybullet_data/random_urdfs/785/785.obj
    rgba: [0.89, 0.77, 0.98, 1.0]
    scale: 0.015
    pos: [0.001999959, -0.002223658, 0.01497999]
    quat: [0.4313069, 0.1085319, 0.04900034, -0.8943121]
    grasp_types: auto
- name: pb_810
  mass: 0.1086
  parts:
  - name: body
    mesh: pybullet_data/random_urdfs/810/810.obj
    rgba: [0.5, 0.74, 0.85, 1.0]
    scale: 0.015
    pos: [-0.01744531, 0.0004113909, 0.03009062]
    quat: [0.6998109, 0.1019615, 0.1130436, 0.6979181]
    grasp_types: auto
- name: pb_835
  mass: 0.07445
  parts:
  - name: body
    mesh: pybullet_data/random_urdfs/835/835.obj
    rgba: [0.11, 0.89, 0.67, 1.0]
    scale: 0.015
    pos: [0.01230506, -0.001169604, 0.01547787]
    quat: [0.9465056, 0.0004339807, -0.007976562, 0.3225884]
    grasp_types: auto
- name: pb_860
  mass: 0.06329
  parts:
  - name: body
    mesh: pybullet_data/random_urdfs/860/860.obj
    rgba: [0.21, 0.64, 0.35, 1.0]
    scale: 0.015
    pos: [-0.007360337, -0.002862901, 0.01480531]
    quat: [0.006734917, 0.9779916, 0.2085338, 0.0009033468]
    grasp_types: auto
- name: pb_885
  mass: 0.08302
  parts:
  - name: body
    mesh: pybullet_data/random_urdfs/885/885.obj
    rgba: [0.87, 0.4, 0.38, 1.0]
    scale: 0.015
    pos: [-0.001529811, 0.001367297, 0.03241556]
    quat: [0.03340305, -0.1480967, -0.191536, -0.9696729]
    grasp_types: auto
- name: pb_910
  mass: 0.0987
  parts:
  - name: body
    mesh: pybullet_data/random_urdfs/910/910.obj
    rgba: [0.5, 0.96, 0.02, 1.0]
    scale: 0.015
    pos: [-0.005494846, -0.00412046, 0.01686654]
    quat: [0.4951103, 0.502542, 0.504723, -0.4975662]
    grasp_types: auto
- name: pb_935
  mass: 0.04791
  parts:
  - name: body
    mesh: pybullet_data/random_urdfs/935/935.obj
    rgba: [0.54, 0.6, 0.71, 1.0]
    scale: 0.015
    pos: [-0.0002744524, -0.0002736719, 0.01563691]
    quat: [0.004009497, -0.9998006, -0.0003035525, 0.01955998]
    grasp_types: auto
- name: pb_960
  mass: 0.06474
  parts:
  - name: body
    mesh: pybullet_data/random_urdfs/960/960.obj
    rgba: [0.7, 0.02, 0.09, 1.0]
    scale: 0.015
    pos: [-0.009386273, 0.00062235, 0.01610852]
    quat: [0.5, 0.5, 0.5, -0.5]
    grasp_types: auto
- name: pb_985
  mass: 0.08501
  parts:
  - name: body
    mesh: pybullet_data/random_urdfs/985/985.obj
    rgba: [0.48, 0.16, 0.93, 1.0]
    scale: 0.015
    pos: [-0.005150824, -0.002770934, 0.03001907]
    quat: [0.6585505, -0.3021067, 0.4193249, 0.5470004]
    grasp_types: auto
- name: pb_torus_textured
  mass: 0.002276
  parts:
  - name: body
    mesh: pybullet_data/torus/torus_textured.obj
    texture: pybullet_data/cube.png
    scale: 0.02
    pos: [0.0, 0.0, 0.0049491]
    quat: [0.205263, 0.205263, 0.6766588, 0.6766588]
    grasp_types: auto
- name: pb_mug
  mass: 0.1137
  parts:
  - name: body
    mesh: pybullet_assets/pb_mug.obj
    collision: pybullet_data/urdf/mug_col.obj
    rgba: [1.0, 0.2, 0.2, 1.0]
    scale: 1.0
    pos: [0.01638882, 0.0, 0.0]
    quat: [0.5221991, 0.0, 0.0, 0.8528236]
    grasp_types: auto
