#!/usr/bin/env bash
# Render the same 8 gtd-synth samples (640x480, seed 0) with EGL and with OSMesa and compare every
# file byte for byte.   bash bench/gl_backends.sh [SCRATCH_DIR]
set -euo pipefail
out=${1:-$(mktemp -d)}
for gl in egl osmesa; do
  MUJOCO_GL=$gl python -c "from gtd.render import gl_backend; print('MUJOCO_GL=$gl -> backend', gl_backend())"
  MUJOCO_GL=$gl python -m gtd.synth --out "$out/$gl/ds" --n 8 --seed 0 --size 640x480 --quiet
done
echo "files compared: $(cd "$out/egl/ds" && find . -type f | wc -l)"
diff -r "$out/egl/ds" "$out/osmesa/ds" && echo "byte-identical: every image, depth, mask, label, split and dataset.yaml"
