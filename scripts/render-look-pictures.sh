#!/usr/bin/env bash
# Renders the pictures of docs/LOOKS.md: every head preset (presets/head-*.json) at 640x360,
# plus a shadows-off copy of the studio look. Usage: scripts/render-look-pictures.sh [eyetooth]
set -euo pipefail
cd "$(dirname "$0")/.."
ET="${1:-build/app/eyetooth}"
mkdir -p docs/images
for p in presets/head-*.json; do
  name=$(basename "$p" .json)
  "$ET" render --preset "$p" --size 640x360 --out "docs/images/look_${name#head-}.png"
done
"$ET" render --preset presets/head-studio.json --set shadow.enabled=false --size 640x360 \
  --out docs/images/look_studio_no_shadows.png
