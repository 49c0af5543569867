#!/usr/bin/env bash
# Issue 14's speed comparison: the default head turning under the built-in studio and light0,
# rendered by Blender EEVEE (1 TAA sample, soft shadows, GTAO, SSR) at the same camera and size
# as `eyetooth turntable`, each frame timed; then eyetooth's own turntable of the same frames.
# A measurement for docs/PERFORMANCE.md, for looking only: never in tests or the product.
# Needs apt's blender, python3-numpy and xvfb (EEVEE needs a display).
#   scripts/blender-eevee-bench.sh [FRAMES] [WxH]
set -euo pipefail
cd "$(dirname "$0")/.."
ET=build/app/eyetooth
FRAMES=${1:-6}
SIZE=${2:-1280x720}
W=${SIZE%x*}
H=${SIZE#*x}
OUT=${OUT:-/tmp/eyetooth-eevee}
rm -rf "$OUT"
mkdir -p "$OUT"
"$ET" env export "$OUT/studio.exr" --builtin studio --width 1024 >/dev/null
ET_ENGINE=eevee ET_FRAMES=$FRAMES xvfb-run -a -s "-screen 0 1600x900x24" blender -b \
  --python-expr "import numpy; numpy.bool = bool" --python scripts/blender-compare.py -- \
  assets/ict-facekit/ict-head.glb "$OUT/studio.exr" "$OUT/eevee.exr" "$W" "$H" 1 >"$OUT/blender.log" 2>&1
echo "EEVEE, 1 sample, ${W}x${H} (frame 1 compiles its shaders):"
grep '^frame ' "$OUT/blender.log"
# eyetooth's steady frame: the export of 2N frames less that of N, over N (the process start, scene
# build and first frame's compiles cancel out, as EEVEE's first frame is left out above).
for what in "EXR beauty only (as EEVEE writes):--aovs none -o $OUT/et_exrb/f_####.exr" "PNG only:--aovs none -o $OUT/et_png/f_####.png" "EXR with every AOV + PNG:-o $OUT/et_exr/f_####.exr -o $OUT/et_exr/f_####.png"; do
  label=${what%%:*}
  elapsed=()
  for n in "$FRAMES" $((2 * FRAMES)); do
    # shellcheck disable=SC2086
    "$ET" turntable --frames "$n" --size "$SIZE" ${what#*:} --overwrite >/dev/null 2>&1
    manifest=$(ls "$(dirname "${what##* }")"/*.manifest.json | head -1)
    elapsed+=("$(python3 -c 'import json, sys; print(json.load(open(sys.argv[1]))["elapsed_s"])' "$manifest")")
  done
  python3 - "$label" "$FRAMES" "${elapsed[@]}" <<'PY'
import sys
label, n, e1, e2 = sys.argv[1], int(sys.argv[2]), float(sys.argv[3]), float(sys.argv[4])
print(f"eyetooth turntable, {label}: {n} frames in {e1:.2f} s, {2 * n} in {e2:.2f} s: {(e2 - e1) / n:.3f} s a frame")
PY
done
