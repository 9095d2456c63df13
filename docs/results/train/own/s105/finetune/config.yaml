data:
  root: /work/runs/own_exp2/s105/target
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
  fingerprint: d9f064938cedd724793b51374090aee0180107ec6ef078d9569d7b96cb4bf737
model:
  name: lraspp_mobilenet_v2
  options: {}
  weights: null
  init: /work/runs/own_exp2/start/best.pt
  init_sha256: 5b92639ae71ea25fbda8979151dd2126d2371206a4eee41dfcec81ff8b5b4216
optim:
  name: adamw
  lr: 0.001
  momentum: 0.9
  nesterov: false
  weight_decay: 0.0001
  backbone_lr: 1.0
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
seed: 105
deterministic: false
amp: true
device: auto
early_stopping: 0
threshold: 0.5
log_images: 4
out: /work/runs/own_exp2/s105/finetune
