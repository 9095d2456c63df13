# Fine-tuning on a small set of your own photos (tens of images): start from a trained checkpoint
# (`--weights runs/quickstart-.../best.pt`, recorded as model.init with its sha256), train for a
# number of optimiser steps scaled to the train split rather than for epochs (a 16-image split at
# batch 4 is 4 steps an epoch), validate every 20 steps and stop early when val stops improving,
# and keep the photos' aspect ratio: frames are fitted inside the training size and padded
# (letterbox) rather than stretched, in training, gtd-eval, gtd-predict and the export alike.
# The starting weights are evaluated on val first and printed beside the result.
data:
  root: data/own
  size: [240, 320]  # chosen by cross-validation on real photos (docs/results/train/own/real_cv.sh)
  resize: letterbox
  scale: [0.8, 1.25]
  jitter: 0.2
  synth_n: 0  # never render into your own data's folder
model:
  name: lraspp_mobilenet_v2
  weights: null  # the init checkpoint's weights replace any backbone init
optim:
  name: adamw
  lr: 0.0003  # a tenth of the quickstart's: small steps from trained weights
  weight_decay: 0.0001
schedule:
  name: cosine
  warmup_epochs: 0.25  # of one validation period
loss:
  pos_weight: none
  dice_weight: 1.0
steps: 100
steps_per_image: 10
eval_every: 20
eval_start: true
early_stopping: 3  # validations without a better val mean IoU
batch_size: 4
