data:
  root: /work/runs/own_exp2/s104/target
  size:
  - 240
  - 320
  crop: null
  resize: letterbox
  train_split: train
  val_split: val
  test_split: test
  use_depth: false
  workers: 1
  scale:
  - 0.8
  - 1.25
  flip: 0.5
  jitter: 0.2
  synth_n: 0
  synth_size:
  - 240
  - 320
  synth_scene: {}
  synth_workers: 2
  fingerprint: 49b567424f8a3bf4dfa4398b84ab2e9dd3a8f00c5d4b58da1275bc6670575884
model:
  name: lraspp_mobilenet_v2
  options: {}
  weights: null
  init: /work/runs/own_exp2/start/best.pt
  init_sha256: 5b92639ae71ea25fbda8979151dd2126d2371206a4eee41dfcec81ff8b5b4216
optim:
  name: adamw
  lr: 0.0003
  momentum: 0.9
  nesterov: false
  weight_decay: 0.0001
  backbone_lr: 1.0
schedule:
  name: cosine
  step_epochs: 10
  gamma: 0.1
  power: 0.9
  warmup_epochs: 0.25
loss:
  pos_weight: none
  dice_weight: 1.0
epochs: 10
steps: 100
steps_per_image: 10.0
eval_every: 20
eval_start: true
batch_size: 4
accumulate: 1
seed: 104
deterministic: false
amp: true
device: auto
early_stopping: 3
threshold: 0.5
log_images: 4
out: /work/runs/own_exp2/s104/own
