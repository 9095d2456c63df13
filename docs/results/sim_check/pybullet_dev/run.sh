#!/usr/bin/env bash
# The README's development run: Shadow, oracle prior, 43 standing pybullet_data meshes, seed 5.
#   bash docs/results/sim_check/pybullet_dev/run.sh /tmp/pb/pybullet-3.2.7-*.whl [RUN_NAME [OPTIONS]]
set -eu
wheel=${1:?usage: run.sh PYBULLET_WHEEL [RUN_NAME [OPTIONS]]}
name=${2:-shadow_s5}
options=${3:-}  # more gtd-sim-check options, e.g. "--switch-after 4"
cd "$(dirname "$0")/../../../.."
here=docs/results/sim_check/pybullet_dev
data=/tmp/pbdata_import
export PYTHONPATH=$PWD OMP_WAIT_POLICY=PASSIVE OMP_NUM_THREADS=1 MUJOCO_GL=egl
# the meshes and their object file come from import_meshes/run.sh (it also refreshes its stored outputs)
[ -f "$data/pybullet.yaml" ] || bash docs/results/objects/import_meshes/run.sh "$wheel"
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
  --trials 2 --seed 5 --workers "${WORKERS:-2}" --snapshots 0 --failure-snapshots 1 --out "$out" $options
# failure snapshots are for looking at, not for the repository
rm -rf "/tmp/pybullet_dev_snapshots_$name" && mv "$out/snapshots" "/tmp/pybullet_dev_snapshots_$name" 2>/dev/null || true
{ echo "# bash $here/run.sh PYBULLET_WHEEL $name${options:+ \"$options\"} (WORKERS=${WORKERS:-2}), $(date -u +%F) on $(nproc --all) CPU cores"
  echo "# code: $(git describe --tags --always --dirty); wall $(( $(date +%s) - start )) s"; } > "$out/command.txt"
