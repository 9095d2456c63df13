#!/usr/bin/env bash
# gtd-data import-meshes on the sample scans of OpenCV's documentation (apt package opencv-doc:
# surface_matching's parasaurolophus and rs parts, viz's Stanford bunny; open, ragged holes), then
# gtd-data objects (does each stand?) and a short gtd-sim-check (Shadow, oracle prior, 1 trial each).
#   bash docs/results/objects/import_scans/run.sh
# The meshes are copied to /tmp/gtd_scans (never into the repository).
set -u
cd "$(dirname "$0")/../../../.."
out=docs/results/objects/import_scans
data=/tmp/gtd_scans
export PYTHONPATH=$PWD OMP_WAIT_POLICY=PASSIVE OMP_NUM_THREADS=1 MUJOCO_GL=egl
rm -rf "$data" && mkdir -p "$data/meshes"
cp /usr/share/doc/opencv-doc/examples/surface_matching/data/*.ply /usr/share/doc/opencv-doc/examples/viz/data/bunny.ply "$data/meshes/"
run() {  # run NAME COMMAND...: the command, its output and its wall time into $out/NAME.txt
  local name=$1; shift
  { echo "\$ $*"; /usr/bin/time -f "wall %e s" "$@" 2>&1; echo "exit $?"; } > "$out/$name.txt" 2>&1
}
{ echo "# bash $out/run.sh, $(date -u +%F) on $(nproc --all) CPU cores"
  echo "# code: $(git describe --tags --always --dirty); pymeshfix $(python -c 'import pymeshfix; print(pymeshfix.__version__)')"; } > "$out/command.txt"
run import python -m gtd.cli import-meshes "$data/meshes" --out "$data/scans.yaml"
run objects python -m gtd.cli objects "$data/scans.yaml" --out "$data/sheet"
cp "$data/sheet/objects.png" "$out/objects.png" 2>/dev/null || true
run sim_check python -m sim_check.experiment --objects "$data/scans.yaml" --oracle-prior --placement table \
  --trials 1 --seed 5 --workers 2 --snapshots 0 --out "$data/sim"
cp "$data/sim/table2.md" "$out/table2.md" 2>/dev/null || true
