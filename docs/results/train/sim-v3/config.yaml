data:
  root: data/synth-sim-objects-2700
  size:
  - 240
  - 320
  crop:
  - 120
  - 160
  resize: stretch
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
  synth_n: 2700
  synth_size:
  - 240
  - 320
  synth_scene:
    objects:
    - train
    layout: experiment
    max_distractors: 0
    shadow_probability: 0.3
    max_noise: 6.0
    extra_textures: 40
    texture_probability: 0.6
    fovy_jitter: 8.0
    max_blur: 1.5
    jpeg_probability: 0.5
    experiment_distractors: 3
    experiment_spread: 1.5
  synth_workers: 2
  fingerprint: 9298977a55f54715eb86fe30172bfaed1a9bad50e26b9d1781441a32956b212d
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
  backbone_lr: 1.0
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
out: runs/sim
