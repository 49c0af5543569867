#!/usr/bin/env bash
# Regenerates every golden image (tests/golden/*.png) from the current renderer.
# Review each regenerated image by eye before committing it.
set -euo pipefail
cd "$(dirname "$0")/.."
cmake --build build -j"$(nproc)" --target eyetooth_tests_gl
EYETOOTH_REGEN_GOLDENS=1 ./build/tests/eyetooth_tests_gl --gtest_filter='*Golden*'
git status --short tests/golden
