# Instrumented builds (docs/ARCHITECTURE.md#sanitizers-and-fuzzers). Applied to every target
# of the project, so the libraries the tests and fuzzers link are checked as well.
#
# EYETOOTH_SANITIZE: ASan + UBSan with -fno-sanitize-recover=all, so a finding ends the test
# that hit it. float-cast-overflow is named because GCC 12's "undefined" leaves it out (clang
# 14's includes it; checked: int(1e20f) passes GCC's undefined silently): a float out of an
# int's range converted to int is the bug the presets' range checks exist for.
# _GLIBCXX_ASSERTIONS bounds-checks operator[] of std containers, which ASan misses inside a
# vector's capacity.
#
# EYETOOTH_FUZZ: the same checks plus libFuzzer's coverage on the libraries (fuzzer-no-link);
# only the targets in tests/fuzz/ link the fuzzer's main.

# A build type of its own: -O1 keeps stack traces readable and the build fast on two cores,
# -g1 gives file:line without the full debug info's compile and link time.
set(CMAKE_CXX_FLAGS_SANITIZE "-O1 -g1" CACHE STRING "C++ flags of the Sanitize build type")
set(CMAKE_EXE_LINKER_FLAGS_SANITIZE "" CACHE STRING "Linker flags of the Sanitize build type")
set(CMAKE_SHARED_LINKER_FLAGS_SANITIZE "" CACHE STRING "Linker flags of the Sanitize build type")
mark_as_advanced(CMAKE_CXX_FLAGS_SANITIZE CMAKE_EXE_LINKER_FLAGS_SANITIZE CMAKE_SHARED_LINKER_FLAGS_SANITIZE)

set(EYETOOTH_SANITIZER_FLAGS
  -fsanitize=address,undefined,float-cast-overflow
  -fno-sanitize-recover=all
  -fno-omit-frame-pointer)

if(EYETOOTH_SANITIZE OR EYETOOTH_FUZZ)
  add_compile_options(${EYETOOTH_SANITIZER_FLAGS})
  add_compile_definitions(_GLIBCXX_ASSERTIONS)
  add_link_options(-fsanitize=address,undefined,float-cast-overflow)
endif()

if(EYETOOTH_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
    message(FATAL_ERROR "eyetooth: EYETOOTH_FUZZ needs clang (libFuzzer): cmake -DCMAKE_CXX_COMPILER=clang++ "
                        "(apt-get install clang libclang-rt-14-dev, or run scripts/install-deps.sh)")
  endif()
  add_compile_options(-fsanitize=fuzzer-no-link)
endif()
