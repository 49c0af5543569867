#!/usr/bin/env bash
# README command 1: install, build, and render the built-in default scene.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/build.sh
mkdir -p out
./build/app/eyetooth render --out out/eyetooth.png --size 1280x720
echo "default scene rendered to $(pwd)/out/eyetooth.png"
