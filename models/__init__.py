"""Networks (DeepLab, SegNet, a small fast model) behind one `build_model`, checkpoints as plain
dicts, and export to ONNX / TorchScript with a model card. Imports `gtd` only."""
