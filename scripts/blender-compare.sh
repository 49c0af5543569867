#!/usr/bin/env bash
# The Blender Cycles side of docs/LOOKS.md's comparison: the default head under the built-in
# studio and light0, rendered by Cycles and by eyetooth at the same camera, both linear and
# shown with the same plain sRGB transform. For looking only (needs apt's blender and
# python3-numpy); never in tests or the product. Usage: scripts/blender-compare.sh [SAMPLES]
set -euo pipefail
cd "$(dirname "$0")/.."
ET=build/app/eyetooth
OUT=${OUT:-/tmp/eyetooth-blender}
mkdir -p "$OUT" docs/images
"$ET" env export "$OUT/studio.exr" --builtin studio --width 1024
# Blender's glTF importer needs numpy.bool, which Debian's numpy no longer has.
ET_DENOISE=0 blender -b --python-expr "import numpy; numpy.bool = bool" --python scripts/blender-compare.py -- \
  assets/ict-facekit/ict-head.glb "$OUT/studio.exr" "$OUT/cycles.exr" 640 360 "${1:-128}" >"$OUT/blender.log"
"$ET" render --size 640x360 --set post.tonemap=none --out "$OUT/eyetooth.exr"
"$ET" render --size 640x360 --set post.tonemap=none --set shadow.enabled=false --set ao.enabled=false \
  --out "$OUT/eyetooth_plain.exr"
for f in cycles eyetooth eyetooth_plain; do
  oiiotool "$OUT/$f.exr" --ch R,G,B --colorconvert linear sRGB -o "docs/images/compare_$f.png"
done
