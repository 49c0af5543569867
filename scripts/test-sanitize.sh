#!/usr/bin/env bash
# The cpu and gl tests under ASan + UBSan (docs/ARCHITECTURE.md#sanitizers-and-fuzzers):
# builds only the two test binaries into build-san/ and runs ctest there (each binary whole, in
# 4 gtest shards: tests/CMakeLists.txt); any finding fails.
# Usage: scripts/test-sanitize.sh [ctest args]
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/install-deps.sh
root=$PWD

# halt_on_error + -fno-sanitize-recover=all: the first finding ends the shard with a stack.
# LeakSanitizer stays on; tests/sanitize/lsan.supp names only system libraries, each with why.
export ASAN_OPTIONS="halt_on_error=1:detect_leaks=1:check_initialization_order=1:strict_init_order=1:print_stacktrace=1:${ASAN_OPTIONS:-}"
export UBSAN_OPTIONS="halt_on_error=1:print_stacktrace=1:report_error_type=1:${UBSAN_OPTIONS:-}"
export LSAN_OPTIONS="suppressions=$root/tests/sanitize/lsan.supp:print_suppressions=0:${LSAN_OPTIONS:-}"

# The editor is off (its tests are not run here), and only the test binaries are built.
cmake -S . -B build-san -DEYETOOTH_SANITIZE=ON -DEYETOOTH_BUILD_EDITOR=OFF >/dev/null
cmake --build build-san -j"$(nproc)" --target eyetooth_tests_cpu eyetooth_tests_gl
cd build-san
ctest --output-on-failure -j"$(nproc)" -L '^(cpu|gl)$' "$@"
