cmake_minimum_required(VERSION 3.20)
# The default build type, RelWithDebInfo, with line tables only (-g1): file:line in backtraces,
# gdb and sanitizer reports, without the full debug info that doubled the compile time of the
# heavier files (turntable_merge.cpp: 21 s with -g, 12 s with -g1) and of CI.
set(CMAKE_CXX_FLAGS_RELWITHDEBINFO_INIT "-O2 -g1 -DNDEBUG")
project(eyetooth VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)

option(EYETOOTH_BUILD_TESTS "Build the GoogleTest suite" ON)
option(EYETOOTH_BUILD_EDITOR "Build the ImGui/GLFW editor into the eyetooth executable" ON)
option(EYETOOTH_SANITIZE "Instrument everything with ASan + UBSan, any finding fatal (scripts/test-sanitize.sh)" OFF)
option(EYETOOTH_FUZZ "Build the libFuzzer targets in tests/fuzz/ (clang only; scripts/fuzz.sh)" OFF)

if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  if(EYETOOTH_SANITIZE OR EYETOOTH_FUZZ)
    set(CMAKE_BUILD_TYPE Sanitize CACHE STRING "Build type" FORCE)
  else()
    set(CMAKE_BUILD_TYPE RelWithDebInfo CACHE STRING "Build type" FORCE)
  endif()
endif()

include(cmake/Dependencies.cmake)
include(cmake/EmbedShaders.cmake)
include(cmake/Sanitizers.cmake)

add_compile_options(-Wall -Wextra -Wno-unused-parameter)

add_subdirectory(render)
add_subdirectory(app)

if(EYETOOTH_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(EYETOOTH_FUZZ)
  add_subdirectory(tests/fuzz)
endif()
