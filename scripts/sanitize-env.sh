# Sourced by scripts/test-sanitize.sh and scripts/fuzz.sh: installs the dependencies, configures
# build-san/ (clang, EYETOOTH_SANITIZE + EYETOOTH_FUZZ: ASan + UBSan everywhere, libFuzzer's
# coverage on the libraries; the editor off) and exports the sanitizers' options.
bash scripts/install-deps.sh
root=$PWD

# halt_on_error + -fno-sanitize-recover=all: the first finding ends the process with a stack.
# LeakSanitizer stays on; tests/sanitize/lsan.supp names only system libraries, each with why.
export ASAN_OPTIONS="halt_on_error=1:detect_leaks=1:check_initialization_order=1:strict_init_order=1:print_stacktrace=1:${ASAN_OPTIONS:-}"
export UBSAN_OPTIONS="halt_on_error=1:print_stacktrace=1:report_error_type=1:${UBSAN_OPTIONS:-}"
export LSAN_OPTIONS="suppressions=$root/tests/sanitize/lsan.supp:print_suppressions=0:${LSAN_OPTIONS:-}"

cmake -S . -B build-san -DCMAKE_CXX_COMPILER=clang++ -DEYETOOTH_SANITIZE=ON -DEYETOOTH_FUZZ=ON \
      -DEYETOOTH_BUILD_EDITOR=OFF >/dev/null
