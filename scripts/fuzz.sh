#!/usr/bin/env bash
# Builds the libFuzzer targets (tests/fuzz/: preset, set) with clang into build-fuzz/ and runs
# each for SECONDS on its committed seeds (tests/fuzz/corpus/TARGET/). New inputs go to
# build-fuzz/corpus/TARGET/, a crash to build-fuzz/artifacts/ and fails the script.
# Usage: scripts/fuzz.sh [SECONDS per target, default 30] [TARGET...]
#        (docs/ARCHITECTURE.md#sanitizers-and-fuzzers: 30 s each is the smoke test meant for CI)
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/install-deps.sh
seconds=${1:-30}
shift $(( $# > 0 ? 1 : 0 ))
targets=("$@")
if [[ ${#targets[@]} -eq 0 ]]; then targets=(preset set); fi

export ASAN_OPTIONS="halt_on_error=1:detect_leaks=1:print_stacktrace=1:${ASAN_OPTIONS:-}"
export UBSAN_OPTIONS="halt_on_error=1:print_stacktrace=1:report_error_type=1:${UBSAN_OPTIONS:-}"

cmake -S . -B build-fuzz -DCMAKE_CXX_COMPILER=clang++ -DEYETOOTH_FUZZ=ON \
      -DEYETOOTH_BUILD_TESTS=OFF -DEYETOOTH_BUILD_EDITOR=OFF >/dev/null
cmake --build build-fuzz -j"$(nproc)" --target "${targets[@]/#/fuzz_}"

mkdir -p build-fuzz/artifacts
for t in "${targets[@]}"; do
  mkdir -p "build-fuzz/corpus/$t"
  echo "fuzz: $t for ${seconds}s"
  # -timeout: one input taking 10 s is a finding (a hang), not a slow machine.
  "build-fuzz/tests/fuzz/fuzz_$t" -max_total_time="$seconds" -timeout=10 -rss_limit_mb=2048 \
    -print_final_stats=1 -artifact_prefix="build-fuzz/artifacts/$t-" \
    "build-fuzz/corpus/$t" "tests/fuzz/corpus/$t"
done
