# The paper's recipe (Deng et al. 2019): DeepLab (atrous ResNet-101 + ASPP), per-pixel BCE over six
# sigmoid maps, SGD with momentum 0.9, initial lr 1e-5, step decay, 90/10 split, full 640x480 frames.
# Such a small lr presumes a pretrained backbone: pass one with model.weights=PATH. GPU work.
data:
  size: [480, 640]
  scale: [0.75, 1.25]
  synth_n: 2000
  synth_size: [480, 640]
model:
  name: deeplab_resnet101
  options:
    output_stride: 8
optim:
  name: sgd
  lr: 1.0e-5
  momentum: 0.9
  weight_decay: 0.0005
schedule:
  name: step
  step_epochs: 10
  gamma: 0.1
loss:
  pos_weight: none
epochs: 30
batch_size: 4
