#!/usr/bin/env bash
# Regenerates the Virtual Light Stage maps shipped with the ICT head (assets/ict-facekit/baked/):
# skin, teeth and gums, and the irises, at the settings below. The default scene uses them
# (bake.use); tests/cpu/test_shipped_bake.cpp re-bakes the face and checks they match.
# Usage: scripts/bake-ict-head.sh [BUILD_DIR]
set -euo pipefail
cd "$(dirname "$0")/.."
build="${1:-build}"
out=assets/ict-facekit/baked
# 512 texels: the diffuse normals are smooth (subsurface-blurred), and 8-bit PNG keeps the
# shipped set small; bake at 1024+ with `eyetooth bake` for the full detail.
"$build/app/eyetooth" bake --part skin --part teeth --part gums --part iris \
  --size 512 --samples 100 --seed 1 --format png --no-uniform --out "$out"
echo "wrote $out"
