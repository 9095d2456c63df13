version: 1
objects:
- name: pbt_005
  mass: 0.1053
  parts:
  - name: body
    mesh: pybullet_data/random_urdfs/005/005.obj
    rgba:
    - 0.38
    - 0.24
    - 0.57
    - 1.0
    scale: 0.015
    pos:
    - 0.002340489
    - -0.007646669
    - 0.01660326
    quat:
    - 0.7059436
    - 0.005087457
    - -0.00361321
    - 0.7082406
    grasp_types: auto
- name: pbt_030
  mass: 0.088
  parts:
  - name: body
    mesh: pybullet_data/random_urdfs/030/030.obj
    rgba:
    - 0.72
    - 0.28
    - 0.75
    - 1.0
    scale: 0.015
    pos:
    - 0.004028108
    - 0.004883409
    - 0.03736121
    quat:
    - 0.8047552
    - -0.289404
    - 0.1783698
    - 0.4866196
    grasp_types: auto
- name: pbt_055
  mass: 0.08073
  parts:
  - name: body
    mesh: pybullet_data/random_urdfs/055/055.obj
    rgba:
    - 0.03
    - 0.98
    - 0.3
    - 1.0
    scale: 0.015
    pos:
    - 0.0005830899
    - 0.006888462
    - 0.03500946
    quat:
    - 0.6785977
    - -0.240778
    - -0.6510142
    - 0.2402325
    grasp_types: auto
- name: pbt_080
  mass: 0.0609
  parts:
  - name: body
    mesh: pybullet_data/random_urdfs/080/080.obj
    rgba:
    - 0.2
    - 0.4
    - 0.84
    - 1.0
    scale: 0.015
    pos:
    - -0.01247133
    - -0.009285164
    - 0.01579019
    quat:
    - 0.009111126
    - 0.8296428
    - 0.558219
    - 0.001195281
    grasp_types: auto
- name: pbt_105
  mass: 0.07478
  parts:
  - name: body
    mesh: pybullet_data/random_urdfs/105/105.obj
    rgba:
    - 0.43
    - 0.5
    - 0.36
    - 1.0
    scale: 0.015
    pos:
    - 6.154973e-05
    - 0.007863932
    - 0.03379502
    quat:
    - 0.6689224
    - -0.2269846
    - 0.6702316
    - -0.2276191
    grasp_types: auto
- name: pbt_130
  mass: 0.05018
  parts:
  - name: body
    mesh: pybullet_data/random_urdfs/130/130.obj
    rgba:
    - 0.28
    - 0.02
    - 0.52
    - 1.0
    scale: 0.015
    pos:
    - -0.01246009
    - -0.0001686375
    - 0.01543125
    quat:
    - 0.0
    - 0.7071068
    - -0.7071068
    - 0.0
    grasp_types: auto
- name: pbt_155
  mass: 0.06011
  parts:
  - name: body
    mesh: pybullet_data/random_urdfs/155/155.obj
    rgba:
    - 0.0
    - 0.0
    - 0.61
    - 1.0
    scale: 0.015
    pos:
    - -0.002190324
    - 0.004882522
    - 0.01577308
    quat:
    - 0.3914793
    - 0.5826327
    - -0.3904888
    - 0.5956522
    grasp_types: auto
- name: pbt_180
  mass: 0.06191
  parts:
  - name: body
    mesh: pybullet_data/random_urdfs/180/180.obj
    rgba:
    - 0.51
    - 0.61
    - 0.88
    - 1.0
    scale: 0.015
    pos:
    - -0.0001087244
    - 0.001648562
    - 0.03482223
    quat:
    - 0.6128899
    - -0.3605938
    - 0.1616661
    - 0.684253
    grasp_types: auto
- name: pbt_205
  mass: 0.0614
  parts:
  - name: body
    mesh: pybullet_data/random_urdfs/205/205.obj
    rgba:
    - 0.95
    - 0.06
    - 0.34
    - 1.0
    scale: 0.015
    pos:
    - 0.00018066
    - -0.009520845
    - 0.01622997
    quat:
    - 0.0
    - 0.0
    - 1.0
    - 0.0
    grasp_types: auto
- name: pbt_255
  mass: 0.1035
  parts:
  - name: body
    mesh: pybullet_data/random_urdfs/255/255.obj
    rgba:
    - 0.78
    - 0.12
    - 0.25
    - 1.0
    scale: 0.015
    pos:
    - 0.0001885125
    - -0.007132733
    - 0.03050532
    quat:
    - 0.0
    - 0.0
    - 0.7071068
    - 0.7071068
    grasp_types: auto
- name: pbt_280
  mass: 0.03882
  parts:
  - name: body
    mesh: pybullet_data/random_urdfs/280/280.obj
    rgba:
    - 0.75
    - 0.85
    - 0.8
    - 1.0
    scale: 0.015
    pos:
    - -0.002458971
    - -0.005812375
    - 0.02596229
    quat:
    - 0.4642131
    - 0.507345
    - -0.7192212
    - 0.0991368
    grasp_types: auto
- name: pbt_305
  mass: 0.1018
  parts:
  - name: body
    mesh: pybullet_data/random_urdfs/305/305.obj
    rgba:
    - 0.06
    - 0.41
    - 0.58
    - 1.0
    scale: 0.015
    pos:
    - -0.003661095
    - 0.005463391
    - 0.03177436
    quat:
    - 0.7479221
    - -0.2678038
    - -0.3135719
    - -0.5201599
    grasp_types: auto
- name: pbt_330
  mass: 0.09504
  parts:
  - name: body
    mesh: pybullet_data/random_urdfs/330/330.obj
    rgba:
    - 0.39
    - 0.58
    - 0.22
    - 1.0
    scale: 0.015
    pos:
    - -0.01757943
    - 0.000581475
    - 0.02871115
    quat:
    - 0.5786539
    - -0.5786539
    - -0.4063984
    - -0.4063984
    grasp_types: auto
- name: pbt_355
  mass: 0.004772
  parts:
  - name: body
    mesh: pybullet_data/random_urdfs/355/355.obj
    rgba:
    - 0.01
    - 0.71
    - 0.48
    - 1.0
    scale: 0.015
    pos:
    - 1.395673e-05
    - 0.004077454
    - 0.01698035
    quat:
    - 0.008300953
    - -0.0249793
    - -0.7085738
    - -0.7051456
    grasp_types: auto
- name: pbt_380
  mass: 0.1199
  parts:
  - name: body
    mesh: pybullet_data/random_urdfs/380/380.obj
    rgba:
    - 0.32
    - 0.42
    - 0.02
    - 1.0
    scale: 0.015
    pos:
    - -0.001999085
    - -1.567039e-05
    - 0.03591908
    quat:
    - 0.00320575
    - 0.8080282
    - 0.0008958676
    - 0.5891344
    grasp_types: auto
- name: pbt_405
  mass: 0.09273
  parts:
  - name: body
    mesh: pybullet_data/random_urdfs/405/405.obj
    rgba:
    - 0.83
    - 0.88
    - 0.18
    - 1.0
    scale: 0.015
    pos:
    - -0.004641352
    - -6.9375e-05
    - 0.01641323
    quat:
    - 0.0
    - 0.7071068
    - -0.7071068
    - 0.0
    grasp_types: auto
- name: pbt_430
  mass: 0.1006
  parts:
  - name: body
    mesh: pybullet_data/random_urdfs/430/430.obj
    rgba:
    - 0.08
    - 0.79
    - 0.57
    - 1.0
    scale: 0.015
    pos:
    - -0.000475535
    - 0.00283428
    - 0.04088009
    quat:
    - 0.03901937
    - -0.000664549
    - -0.9155314
    - -0.4003489
    grasp_types: auto
- name: pbt_455
  mass: 0.1107
  parts:
  - name: body
    mesh: pybullet_data/random_urdfs/455/455.obj
    rgba:
    - 0.8
    - 0.97
    - 0.77
    - 1.0
    scale: 0.015
    pos:
    - 0.0001068931
    - 6.446336e-05
    - 0.04035566
    quat:
    - 0.6621071
    - 0.2346668
    - -0.6740602
    - -0.2284482
    grasp_types: auto
- name: pbt_480
  mass: 0.07712
  parts:
  - name: body
    mesh: pybullet_data/random_urdfs/480/480.obj
    rgba:
    - 0.09
    - 0.8
    - 0.87
    - 1.0
    scale: 0.015
    pos:
    - -5.027909e-05
    - 0.001751563
    - 0.01641872
    quat:
    - 0.0
    - 1.0
    - -4.041447e-05
    - 0.0
    grasp_types: auto
- name: pbt_505
  mass: 0.005318
  parts:
  - name: body
    mesh: pybullet_data/random_urdfs/505/505.obj
    rgba:
    - 0.87
    - 0.63
    - 0.89
    - 1.0
    scale: 0.015
    pos:
    - -0.02251833
    - 0.007429686
    - 0.01585064
    quat:
    - 0.007528042
    - 0.7028882
    - -0.7110576
    - 0.01698432
    grasp_types: auto
- name: pbt_530
  mass: 0.05999
  parts:
  - name: body
    mesh: pybullet_data/random_urdfs/530/530.obj
    rgba:
    - 0.72
    - 0.21
    - 0.99
    - 1.0
    scale: 0.015
    pos:
    - 0.008121909
    - 0.0002414306
    - 0.02710766
    quat:
    - 0.6914707
    - 0.1331204
    - -0.1456902
    - -0.6949256
    grasp_types: auto
- name: pbt_555
  mass: 0.07395
  parts:
  - name: body
    mesh: pybullet_data/random_urdfs/555/555.obj
    rgba:
    - 0.01
    - 0.13
    - 0.7
    - 1.0
    scale: 0.015
    pos:
    - 0.0004983004
    - 0.007568578
    - 0.01615247
    quat:
    - 0.01062597
    - 0.527192
    - -0.8496215
    - 0.009948472
    grasp_types: auto
- name: pbt_580
  mass: 0.00827
  parts:
  - name: body
    mesh: pybullet_data/random_urdfs/580/580.obj
    rgba:
    - 0.2
    - 0.43
    - 0.85
    - 1.0
    scale: 0.015
    pos:
    - 0.03585112
    - 0.0004153035
    - 0.01466622
    quat:
    - 0.4930882
    - -0.5142863
    - -0.5125663
    - 0.4792175
    grasp_types: auto
- name: pbt_605
  mass: 0.06081
  parts:
  - name: body
    mesh: pybullet_data/random_urdfs/605/605.obj
    rgba:
    - 0.56
    - 0.78
    - 0.54
    - 1.0
    scale: 0.015
    pos:
    - 0.003827771
    - -0.008557491
    - 0.02951026
    quat:
    - 0.3376211
    - 0.5038821
    - 0.7948183
    - -0.01945979
    grasp_types: auto
- name: pbt_630
  mass: 0.08102
  parts:
  - name: body
    mesh: pybullet_data/random_urdfs/630/630.obj
    rgba:
    - 0.6
    - 0.28
    - 0.59
    - 1.0
    scale: 0.015
    pos:
    - -0.0007118641
    - -0.002289603
    - 0.03149618
    quat:
    - 0.400489
    - 0.05611017
    - -0.1336188
    - -0.9047686
    grasp_types: auto
- name: pbt_655
  mass: 0.05474
  parts:
  - name: body
    mesh: pybullet_data/random_urdfs/655/655.obj
    rgba:
    - 0.44
    - 0.32
    - 0.94
    - 1.0
    scale: 0.015
    pos:
    - -8.619297e-05
    - -0.01092085
    - 0.01573903
    quat:
    - 0.712951
    - 0.006848523
    - 0.7011799
    - -0.0008594564
    grasp_types: auto
- name: pbt_680
  mass: 0.04927
  parts:
  - name: body
    mesh: pybullet_data/random_urdfs/680/680.obj
    rgba:
    - 0.02
    - 0.86
    - 0.21
    - 1.0
    scale: 0.015
    pos:
    - 0.001023456
    - -0.001451811
    - 0.03410483
    quat:
    - 0.3417835
    - -0.7738705
    - -0.4846263
    - -0.2223641
    grasp_types: auto
- name: pbt_705
  mass: 0.09478
  parts:
  - name: body
    mesh: pybullet_data/random_urdfs/705/705.obj
    rgba:
    - 0.76
    - 0.53
    - 0.85
    - 1.0
    scale: 0.015
    pos:
    - -0.01657682
    - -0.01037759
    - 0.01642896
    quat:
    - 0.7094899
    - -0.003504643
    - 0.01296148
    - -0.7045876
    grasp_types: auto
- name: pbt_730
  mass: 0.07854
  parts:
  - name: body
    mesh: pybullet_data/random_urdfs/730/730.obj
    rgba:
    - 0.62
    - 0.7
    - 0.96
    - 1.0
    scale: 0.015
    pos:
    - 0.007769044
    - -0.004403889
    - 0.01618992
    quat:
    - 0.008938985
    - -0.8511748
    - -0.5248061
    - 0.0003412947
    grasp_types: auto
- name: pbt_755
  mass: 0.06245
  parts:
  - name: body
    mesh: pybullet_data/random_urdfs/755/755.obj
    rgba:
    - 0.09
    - 0.91
    - 0.42
    - 1.0
    scale: 0.015
    pos:
    - -0.01547855
    - 0.004314926
    - 0.01584416
    quat:
    - 0.1467105
    - 0.7024363
    - 0.1352386
    - -0.6832055
    grasp_types: auto
- name: pbt_780
  mass: 0.06554
  parts:
  - name: body
    mesh: pybullet_data/random_urdfs/780/780.obj
    rgba:
    - 0.92
    - 0.26
    - 0.56
    - 1.0
    scale: 0.015
    pos:
    - 0.007609875
    - 0.01384264
    - 0.03019808
    quat:
    - 0.6646521
    - 0.482785
    - 0.5279616
    - -0.2154363
    grasp_types: auto
- name: pbt_805
  mass: 0.0525
  parts:
  - name: body
    mesh: pybullet_data/random_urdfs/805/805.obj
    rgba:
    - 0.48
    - 0.78
    - 0.73
    - 1.0
    scale: 0.015
    pos:
    - -0.006887586
    - 0.0001117282
    - 0.01625828
    quat:
    - 0.01082624
    - 0.7075934
    - 0.7064702
    - -0.009703986
    grasp_types: auto
- name: pbt_830
  mass: 0.08727
  parts:
  - name: body
    mesh: pybullet_data/random_urdfs/830/830.obj
    rgba:
    - 0.72
    - 0.3
    - 0.7
    - 1.0
    scale: 0.015
    pos:
    - 0.01461855
    - 4.830914e-05
    - 0.01613825
    quat:
    - 0.5038428
    - 0.4959469
    - -0.4961274
    - 0.5040205
    grasp_types: auto
- name: pbt_855
  mass: 0.07945
  parts:
  - name: body
    mesh: pybullet_data/random_urdfs/855/855.obj
    rgba:
    - 0.51
    - 0.35
    - 0.01
    - 1.0
    scale: 0.015
    pos:
    - 0.0008095424
    - 0.0022237
    - 0.01693691
    quat:
    - 7.125939e-05
    - 0.3965981
    - 0.9179706
    - -0.006310087
    grasp_types: auto
- name: pbt_880
  mass: 0.05196
  parts:
  - name: body
    mesh: pybullet_data/random_urdfs/880/880.obj
    rgba:
    - 0.29
    - 0.22
    - 0.62
    - 1.0
    scale: 0.015
    pos:
    - 0.006815881
    - 0.0007470435
    - 0.01577624
    quat:
    - 0.4962354
    - -0.49648
    - -0.5037192
    - -0.5035127
    grasp_types: auto
- name: pbt_905
  mass: 0.119
  parts:
  - name: body
    mesh: pybullet_data/random_urdfs/905/905.obj
    rgba:
    - 0.52
    - 0.1
    - 0.39
    - 1.0
    scale: 0.015
    pos:
    - 0.001248615
    - 0.007877988
    - 0.03772826
    quat:
    - 0.6352329
    - 0.3126612
    - -0.3064046
    - 0.6362691
    grasp_types: auto
- name: pbt_930
  mass: 0.06703
  parts:
  - name: body
    mesh: pybullet_data/random_urdfs/930/930.obj
    rgba:
    - 0.2
    - 0.02
    - 0.31
    - 1.0
    scale: 0.015
    pos:
    - 0.008295126
    - -0.0005753298
    - 0.01640003
    quat:
    - 0.5037936
    - 0.4951527
    - 0.4960457
    - -0.5049302
    grasp_types: auto
- name: pbt_955
  mass: 0.08919
  parts:
  - name: body
    mesh: pybullet_data/random_urdfs/955/955.obj
    rgba:
    - 0.17
    - 0.66
    - 0.03
    - 1.0
    scale: 0.015
    pos:
    - -0.01347842
    - 0.0001127419
    - 0.01618472
    quat:
    - 0.7069664
    - -0.003195881
    - 0.006268834
    - -0.7072122
    grasp_types: auto
- name: pbt_980
  mass: 0.08164
  parts:
  - name: body
    mesh: pybullet_data/random_urdfs/980/980.obj
    rgba:
    - 0.97
    - 0.57
    - 0.5
    - 1.0
    scale: 0.015
    pos:
    - 0.01056362
    - 0.02077112
    - 0.01620631
    quat:
    - 0.002779895
    - 0.7071032
    - 0.002795799
    - -0.7070994
    grasp_types: auto
