#!/usr/bin/env bash
# The README's development run: Shadow, oracle prior, 43 standing pybullet_data meshes, seed 5.
#   bash docs/results/sim_check/pybullet_dev/run.sh /tmp/pb/pybullet-3.2.7-*.whl [RUN_NAME]
set -eu
wheel=${1:?usage: run.sh PYBULLET_WHEEL [RUN_NAME]}
name=${2:-shadow_s5}
cd "$(dirname "$0")/../../../.."
here=docs/results/sim_check/pybullet_dev
data=/tmp/pbdata_import
export PYTHONPATH=$PWD OMP_WAIT_POLICY=PASSIVE OMP_NUM_THREADS=1 MUJOCO_GL=egl
if [ ! -f "$data/pybullet.yaml" ]; then  # the meshes and their object file, as import_meshes/run.sh makes them
  blobs=$(for i in $(seq 10 25 985); do printf 'pybullet_data/random_urdfs/%03d/* ' "$i"; done)
  # shellcheck disable=SC2086
  unzip -q -o "$wheel" $blobs 'pybullet_data/duck*' 'pybullet_data/teddy*' 'pybullet_data/lego/*' \
    'pybullet_data/jenga/*' 'pybullet_data/torus/*' 'pybullet_data/cube.png' 'pybullet_data/urdf/mug*' -d "$data"
  python -m gtd.cli import-meshes "$data/pybullet_data" --prefix pb_ --size-range 0.03 0.3 \
    --out "$data/pybullet.yaml" || true  # exit 1: two files skipped, as import_meshes/import.txt
fi
cmp "$data/pybullet.yaml" docs/results/objects/import_meshes/pybullet.yaml
# the objects that stand (gtd-data objects: pb_685 does not)
python - "$data/pybullet.yaml" "$data/pybullet_dev.yaml" <<'PY'
import sys, yaml
doc = yaml.safe_load(open(sys.argv[1]))
doc["objects"] = [o for o in doc["objects"] if o["name"] != "pb_685"]
yaml.safe_dump(doc, open(sys.argv[2], "w"), sort_keys=False)
print(len(doc["objects"]), "objects")
PY
out=$here/$name
start=$(date +%s)
python -m sim_check.experiment --objects "$data/pybullet_dev.yaml" --oracle-prior --placement table \
  --trials 2 --seed 5 --workers "${WORKERS:-2}" --snapshots 0 --failure-snapshots 1 --out "$out"
# failure snapshots are for looking at, not for the repository
rm -rf "/tmp/pybullet_dev_snapshots_$name" && mv "$out/snapshots" "/tmp/pybullet_dev_snapshots_$name" 2>/dev/null || true
{ echo "# bash $here/run.sh PYBULLET_WHEEL $name (WORKERS=${WORKERS:-2}), $(date -u +%F) on $(nproc --all) CPU cores"
  echo "# code: $(git describe --tags --always --dirty); wall $(( $(date +%s) - start )) s"; } > "$out/command.txt"
