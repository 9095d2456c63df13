#!/usr/bin/env bash
# gtd-data objects on every shipped object set; output and timing in docs/results/objects/.
set -u
cd "$(dirname "$0")/../../.."
export OMP_WAIT_POLICY=PASSIVE OMP_NUM_THREADS=1 MUJOCO_GL=egl
for set in ycb6 household train tune test; do
  { echo "\$ gtd-data objects $set --out /tmp/objects_$set"
    /usr/bin/time -f "wall %e s" python -m gtd.cli objects "$set" --out "/tmp/objects_$set" 2>&1
    echo "exit $?"; } > "docs/results/objects/$set.txt" 2>&1
done
# size of the shipped object sets
du -sk --apparent-size gtd/object_sets > docs/results/objects/sizes.txt
# CoACD on one concave mesh without its cache (a copy in a temporary folder)
tmp=$(mktemp -d)
cp gtd/object_sets/meshes/coffee_mug.obj "$tmp/"
printf 'version: 1\nobjects:\n  - {name: mug_copy, mass: 0.3, parts: [{name: body, mesh: coffee_mug.obj, grasp_types: auto}]}\n' > "$tmp/mug.yaml"
{ echo "\$ gtd-data objects mug.yaml (coffee_mug.obj without its CoACD cache)"
  /usr/bin/time -f "wall %e s" python -m gtd.cli objects "$tmp/mug.yaml" --out "$tmp/out" 2>&1
  echo "exit $?"; } > docs/results/objects/coacd_uncached.txt 2>&1
rm -rf "$tmp"
