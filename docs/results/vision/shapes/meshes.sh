#!/usr/bin/env bash
# The fifth stage (README.md): 40 pybullet_data blobs beside the train objects, the sim recipe
# otherwise; measured with measure.sh against this session's sim build.
#   bash docs/results/vision/shapes/meshes.sh PYBULLET_WHEEL SIM_CHECKPOINT
set -euo pipefail
wheel=$1 base=$(realpath "$2")
cd "$(dirname "$0")/../../../.."
here=docs/results/vision/shapes
data=/tmp/pbdata_train
export OMP_WAIT_POLICY=PASSIVE MUJOCO_GL=egl MPLBACKEND=Agg PYTHONPATH=$PWD
ids=$(seq -f '%03g' 5 25 980)
mkdir -p "$data"
# shellcheck disable=SC2046
unzip -q -o "$wheel" $(for i in $ids; do printf 'pybullet_data/random_urdfs/%s/* ' "$i"; done) -d "$data"
dirs=$(for i in $ids; do printf '%s/pybullet_data/random_urdfs/%s ' "$data" "$i"; done)
# CoACD caches, two halves side by side, then the one import that uses them
# shellcheck disable=SC2086
set -- $dirs
OMP_NUM_THREADS=1 python -m gtd.cli import-meshes "${@:1:20}" --prefix pbt_ --size-range 0.03 0.3 --out "$data/a.yaml" --force > /dev/null 2>&1 &
OMP_NUM_THREADS=1 python -m gtd.cli import-meshes "${@:21}" --prefix pbt_ --size-range 0.03 0.3 --out "$data/b.yaml" --force > /dev/null 2>&1 &
wait
python -m gtd.cli import-meshes "$@" --prefix pbt_ --size-range 0.03 0.3 --out "$data/all.yaml" --force \
  > "$here/meshes_import.txt" 2>&1 || true
python -m gtd.cli objects "$data/all.yaml" --out "$data/check" > "$here/meshes_objects.txt" 2>&1 || true
python - "$data/all.yaml" "$data/pybullet_train.yaml" "$here/meshes_objects.txt" <<'PY'
import re, sys, yaml
doc = yaml.safe_load(open(sys.argv[1]))
fallen = set()
for line in open(sys.argv[3]):
    m = re.search(r"does not stand: (.*)$", line)
    if m:
        fallen |= {n.strip() for n in m.group(1).split(",")}
doc["objects"] = [o for o in doc["objects"] if o["name"] not in fallen]
yaml.safe_dump(doc, open(sys.argv[2], "w"), sort_keys=False)
print(f"{len(doc['objects'])} objects stand, left out: {sorted(fallen)}")
PY
cp "$data/pybullet_train.yaml" "$here/pybullet_train.yaml"
python "$here/render.py" meshes --workers 2 > "$here/render_meshes.log" 2>&1
[ -d data/synth-tune-eval ] || python "$here/render.py" tune --workers 2 > "$here/render_tune_here.log" 2>&1
/usr/bin/time -v python -m train.train --config sim --out runs/cmp-meshes-960 --data data/synth-sim-meshes \
  "data.synth_scene.objects=[train,$data/pybullet_train.yaml]" > /tmp/cmp-meshes-960.log 2>&1
bash "$here/measure.sh" runs/cmp-meshes-960/best.pt meshes-960
bash "$here/measure.sh" "$base" sim-here
# and on the 43 development meshes (the sim build's own: docs/results/sim_check/pybullet_dev/vision_sim_s5)
vis=$here/meshes-960/vision_only_pybullet_dev_seed5
python -m sim_check.experiment --vision-only --checkpoint runs/cmp-meshes-960/best.pt \
  --objects /tmp/pbdata_import/pybullet_dev.yaml --trials 2 --seed 5 --workers 2 --out "$vis" > "$vis.txt" 2>&1
rm -rf "$vis/snapshots"
echo "code: $(git describe --tags --always --dirty); sim-here sha256 $(sha256sum "$base" | cut -c1-64)" > "$here/meshes_command.txt"
