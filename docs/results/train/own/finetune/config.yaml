data:
  root: /tmp/own_exp/target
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
  - 0.5
  - 2.0
  flip: 0.5
  jitter: 0.3
  synth_n: 0
  synth_size:
  - 240
  - 320
  synth_scene: {}
  synth_workers: 2
  fingerprint: 3a4aa8d4df01b860eb27ffc68c9a0d0592ba2c83fb0f84a1d00220a0eda2d9d9
model:
  name: lraspp_mobilenet_v2
  options: {}
  weights: null
  init: /tmp/own_exp/start/best.pt
  init_sha256: cae30c4d927d7554bab2b3b75ad81db717259485f99a7f78fd37b17e8242bab8
optim:
  name: adamw
  lr: 0.001
  momentum: 0.9
  nesterov: false
  weight_decay: 0.0001
schedule:
  name: poly
  step_epochs: 10
  gamma: 0.1
  power: 0.9
  warmup_epochs: 0.5
loss:
  pos_weight: none
  dice_weight: 1.0
epochs: 8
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
out: /tmp/own_exp/finetune
