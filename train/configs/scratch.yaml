# From scratch, no pretrained weights needed (the default recipe until the quickstart fine-tuned from ImageNet): a
# small LR-ASPP MobileNetV3 on 160x120 images of a 300-image synthetic set (rendered on first use),
# AdamW with poly decay, BCE + Dice. It learns little in CPU minutes (README, "Training: gtd-train").
data:
  root: data/synth
  size: [120, 160]
  synth_n: 300
  synth_size: [240, 320]
model:
  name: lraspp_mobilenet_v3
optim:
  name: adamw
  lr: 0.003
  weight_decay: 0.0001
schedule:
  name: poly
  power: 0.9
  warmup_epochs: 0.5
loss:
  pos_weight: none
  dice_weight: 1.0
epochs: 8
batch_size: 8
