#!/usr/bin/env bash
# The cpu and gl tests under ASan + UBSan (docs/ARCHITECTURE.md#sanitizers-and-fuzzers), in the
# one instrumented build that also holds the libFuzzer targets (scripts/fuzz.sh): clang 14,
# build-san/, only the two test binaries and the fuzzers. ctest runs each test binary whole in
# 4 gtest shards (tests/CMakeLists.txt); any finding fails.
# Usage: scripts/test-sanitize.sh [ctest args]
set -euo pipefail
cd "$(dirname "$0")/.."
source scripts/sanitize-env.sh

cmake --build build-san -j"$(nproc)" --target eyetooth_tests_cpu eyetooth_tests_gl fuzz_preset fuzz_set
cd build-san
ctest --output-on-failure -j"$(nproc)" -L '^(cpu|gl)$' "$@"
