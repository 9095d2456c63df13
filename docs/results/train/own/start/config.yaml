data:
  root: /work/runs/own_exp/source
  size:
  - 120
  - 160
  crop: null
  resize: stretch
  train_split: train
  val_split: val
  test_split: test
  use_depth: false
  workers: 1
  scale:
  - 0.75
  - 1.5
  flip: 0.5
  jitter: 0.3
  synth_n: 600
  synth_size:
  - 240
  - 320
  synth_scene: {}
  synth_workers: 2
  fingerprint: f27447e044206a95747151bf9c2d086e3f1787ef1e9fc0bd3391e22ad2a183a4
model:
  name: lraspp_mobilenet_v2
  options: {}
  weights: imagenet
  init: null
  init_sha256: null
optim:
  name: adamw
  lr: 0.002
  momentum: 0.9
  nesterov: false
  weight_decay: 0.0001
schedule:
  name: poly
  step_epochs: 10
  gamma: 0.1
  power: 0.9
  warmup_epochs: 0.3
loss:
  pos_weight: none
  dice_weight: 1.0
epochs: 4
steps: 0
steps_per_image: 0.0
eval_every: 0
eval_start: false
batch_size: 8
accumulate: 1
seed: 0
deterministic: false
amp: true
device: auto
early_stopping: 0
threshold: 0.5
log_images: 4
out: /work/runs/own_exp/start
