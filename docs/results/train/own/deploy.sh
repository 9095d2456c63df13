#!/usr/bin/env bash
# After run.sh: export the own recipe's best.pt at its training size (the default) and at
# 640x480, score the checkpoint and both exports on the same test split, and run gtd-predict on
# the test images, for one replicate of run.sh (the first, target seed 101, by default). Run from
# the repository root: bash docs/results/train/own/deploy.sh /tmp/own_exp [s101]
set -euo pipefail
WORK=${1:-/tmp/own_exp}/${2:-s101}
HERE=docs/results/train/own
rm -f "$HERE/deploy_test_iou.txt"
export PYTHONPATH=$PWD OMP_WAIT_POLICY=PASSIVE OMP_NUM_THREADS=2
python -m models.export "$WORK/own/best.pt" --out "$WORK/export" --format onnx | tee "$HERE/export_default.txt"
python -m models.export "$WORK/own/best.pt" --out "$WORK/export_640" --format onnx --size 640x480 | tee "$HERE/export_640x480.txt"
cp "$WORK/export/model.json" "$HERE/model.json"
for m in own/best.pt export export_640; do
  name=$(echo "$m" | tr '/.' '__')
  python -m eval.cli --checkpoint "$WORK/$m" --data "$WORK/target" --split test --out "$WORK/eval_deploy_$name" --no-progress --name "$name" --workers 1 > /dev/null
  python -m eval.cli --checkpoint "$WORK/$m" --data "$WORK/heldout" --split all --out "$WORK/heldout_deploy_$name" --no-progress --name "$name" --workers 1 > /dev/null
  python - "$WORK/eval_deploy_$name/metrics.json" "$WORK/heldout_deploy_$name/metrics.json" "$m" <<'PY' | tee -a "$HERE/deploy_test_iou.txt"
import json, sys
test, held = (json.load(open(p)) for p in sys.argv[1:3])
print(f"{sys.argv[3]:<14} test mean IoU {test['mean_iou']:.4f} ({test['num_images']} images), "
      f"held-out {held['mean_iou']:.4f} ({held['num_images']} images)")
PY
done
mkdir -p "$WORK/test_images"
while read -r id; do cp "$WORK/target/images/$id".* "$WORK/test_images/"; done < "$WORK/target/splits/test.txt"
python -m eval.predict "$WORK/test_images" --checkpoint "$WORK/export" --out "$WORK/predict" 2>&1 | tail -1 | tee "$HERE/predict.txt"
for f in "$WORK"/predict/*/result.json; do
  python -c "import json,sys; d=json.load(open(sys.argv[1])); print(sys.argv[1].split('/')[-2], d['size'], d['types_present'])" "$f"
done | tee -a "$HERE/predict.txt"
