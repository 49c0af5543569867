#!/usr/bin/env bash
# Builds the libFuzzer targets (tests/fuzz/: preset, set) in the instrumented clang build,
# build-san/ (shared with scripts/test-sanitize.sh: scripts/sanitize-env.sh), and runs
# each for SECONDS on its committed seeds (tests/fuzz/corpus/TARGET/). New inputs go to
# build-san/corpus/TARGET/, a crash to build-san/artifacts/ and fails the script.
# Usage: scripts/fuzz.sh [SECONDS per target, default 30] [TARGET...]
#        (docs/ARCHITECTURE.md#sanitizers-and-fuzzers: 30 s each is the smoke test meant for CI)
set -euo pipefail
cd "$(dirname "$0")/.."
seconds=${1:-30}
shift $(( $# > 0 ? 1 : 0 ))
targets=("$@")
if [[ ${#targets[@]} -eq 0 ]]; then targets=(preset set); fi

source scripts/sanitize-env.sh
cmake --build build-san -j"$(nproc)" --target "${targets[@]/#/fuzz_}"

mkdir -p build-san/artifacts
for t in "${targets[@]}"; do
  mkdir -p "build-san/corpus/$t"
  echo "fuzz: $t for ${seconds}s"
  # -timeout: one input taking 10 s is a finding (a hang), not a slow machine.
  "build-san/tests/fuzz/fuzz_$t" -max_total_time="$seconds" -timeout=10 -rss_limit_mb=2048 \
    -print_final_stats=1 -artifact_prefix="build-san/artifacts/$t-" \
    "build-san/corpus/$t" "tests/fuzz/corpus/$t"
done
