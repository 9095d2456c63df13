#!/usr/bin/env bash
# gtd-data import-meshes on pybullet_data meshes (zlib licence), then the checks that use its file:
# gtd-data objects (stands? contact sheet), gtd-synth, and a short gtd-sim-check on a handful.
#   bash docs/results/objects/import_meshes/run.sh /tmp/pb/pybullet-3.2.7-*.whl
#   UNCACHED=1 bash docs/results/objects/import_meshes/run.sh ...   # also time CoACD from scratch
# Meshes go to /tmp/pbdata_import (never into the repository); CoACD caches are written beside them.
set -u
wheel=${1:?usage: run.sh PYBULLET_WHEEL}
cd "$(dirname "$0")/../../../.."
out=docs/results/objects/import_meshes
data=/tmp/pbdata_import
export PYTHONPATH=$PWD OMP_WAIT_POLICY=PASSIVE OMP_NUM_THREADS=1 MUJOCO_GL=egl
# 40 random_urdfs blobs spread over the 1,000 (010, 035, ..., 985): none is one of the split's
# (000, 001, 002, 009, 014, 016, 023), plus the duck, the teddy, lego, jenga, the torus and the mug
blobs=$(for i in $(seq 10 25 985); do printf 'pybullet_data/random_urdfs/%03d/* ' "$i"; done)
mkdir -p "$data"  # a fresh copy of the meshes; CoACD caches (MESH.obj.coacd.npz) of an earlier run are kept,
# unless UNCACHED=1: then they are removed and the first import (computing them) is import_uncached.txt
if [ "${UNCACHED:-0}" = 1 ]; then find "$data" -type f -delete; else find "$data" -type f ! -name '*.coacd.npz' -delete; fi
# shellcheck disable=SC2086
unzip -q -o "$wheel" $blobs 'pybullet_data/duck*' 'pybullet_data/teddy*' 'pybullet_data/lego/*' \
  'pybullet_data/jenga/*' 'pybullet_data/torus/*' 'pybullet_data/cube.png' 'pybullet_data/urdf/mug*' -d "$data"
run() {  # run NAME COMMAND...: the command, its output and its wall time into $out/NAME.txt
  local name=$1; shift
  { echo "\$ $*"; /usr/bin/time -f "wall %e s" "$@" 2>&1; echo "exit $?"; } > "$out/$name.txt" 2>&1
  echo "$* # $name.txt: $(grep '^wall' "$out/$name.txt")" >> "$out/command.txt"
}
{ echo "# bash docs/results/objects/import_meshes/run.sh PYBULLET_WHEEL, $(date -u +%F) on $(nproc --all) CPU cores (shared)"
  echo "# code: $(git describe --tags --always --dirty), pybullet wheel $(basename "$wheel")"; } > "$out/command.txt"
if [ "${UNCACHED:-0}" = 1 ]; then
  run import_uncached python -m gtd.cli import-meshes "$data/pybullet_data" --prefix pb_ --size-range 0.03 0.3 \
    --out "$data/pybullet.yaml"
fi
run import python -m gtd.cli import-meshes "$data/pybullet_data" --prefix pb_ --size-range 0.03 0.3 \
  --out "$data/pybullet.yaml" --force
cp "$data/pybullet.yaml" "$out/pybullet.yaml"
run objects python -m gtd.cli objects "$data/pybullet.yaml" --out "$data/check"
# the contact sheet, at half size (the full one is about 1 MB)
python -c "import cv2, sys; im = cv2.imread(sys.argv[1]); h, w = im.shape[:2]
cv2.imwrite(sys.argv[2], cv2.resize(im, (w // 2, h // 2), interpolation=cv2.INTER_AREA), [cv2.IMWRITE_PNG_COMPRESSION, 9])" \
  "$data/check/objects.png" "$out/objects.png"
run synth python -m gtd.synth --objects "$data/pybullet.yaml" --n 8 --size 160x120 --out "$data/synth"
# a handful for the grasping check: jenga and four blobs (their CoACD caches are there already)
run import_handful python -m gtd.cli import-meshes "$data/pybullet_data/jenga" \
  "$data"/pybullet_data/random_urdfs/{035,060,085,135} --prefix pb_ --out "$data/handful.yaml"
rm -rf /tmp/pbdata_sim
run sim_check python -m sim_check.experiment --objects "$data/handful.yaml" --oracle-prior --trials 1 \
  --seed 1 --workers 1 --snapshots 0 --failure-snapshots 0 --out /tmp/pbdata_sim --width 320 --height 240
