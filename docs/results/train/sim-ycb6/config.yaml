data:
  root: data/synth-sim
  size:
  - 240
  - 320
  crop:
  - 120
  - 160
  train_split: train
  val_split: val
  test_split: test
  use_depth: false
  workers: 2
  scale:
  - 0.75
  - 1.33
  flip: 0.5
  jitter: 0.3
  synth_n: 1200
  synth_size:
  - 240
  - 320
  synth_scene:
    objects:
    - ycb
    layout: experiment
    max_distractors: 0
    shadow_probability: 0.2
  synth_workers: 2
model:
  name: lraspp_mobilenet_v2
  options: {}
  weights: imagenet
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
epochs: 8
batch_size: 8
accumulate: 1
seed: 0
deterministic: false
amp: true
device: auto
early_stopping: 0
threshold: 0.5
log_images: 4
out: runs/sim
