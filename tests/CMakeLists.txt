include(GoogleTest)

set(TEST_DEFS
  EYETOOTH_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  EYETOOTH_SOURCE_SHADER_DIR="${PROJECT_SOURCE_DIR}/shaders"
  EYETOOTH_TEST_OUTPUT_DIR="${CMAKE_BINARY_DIR}/test-output"
  EYETOOTH_SHARED_DIR="${PROJECT_SOURCE_DIR}/../shared")

add_library(eyetooth_testlib STATIC image_compare.cpp golden.cpp test_looks.cpp)
target_include_directories(eyetooth_testlib PUBLIC ${PROJECT_SOURCE_DIR})
target_compile_definitions(eyetooth_testlib PUBLIC ${TEST_DEFS})
# The tests compare and write images with OIIO directly (the product loads it only on demand).
target_link_libraries(eyetooth_testlib PUBLIC eyetooth_render eyetooth_cli GTest::gtest PkgConfig::OIIO)

# One CTest test per gtest case; in a sanitizer build (scripts/test-sanitize.sh) each binary
# runs whole instead, in 4 gtest shards: an ASan process takes ~1 s to start (268 shared
# libraries) and a GL one its context and shaders again, which made the run 338 s, not 117 s.
function(eyetooth_gtest_tests target label)
  if(EYETOOTH_SANITIZE)
    foreach(shard RANGE 3)
      add_test(NAME ${label}.shard${shard} COMMAND ${target})
      set_tests_properties(${label}.shard${shard} PROPERTIES LABELS ${label}
                           ENVIRONMENT "GTEST_TOTAL_SHARDS=4;GTEST_SHARD_INDEX=${shard}")
    endforeach()
  else()
    gtest_discover_tests(${target} PROPERTIES LABELS ${label} DISCOVERY_TIMEOUT 60)
  endif()
endfunction()

# CPU tests: analytic checks, tables, JSON, parsing. Always run.
file(GLOB CPU_TESTS CONFIGURE_DEPENDS cpu/*.cpp)
add_executable(eyetooth_tests_cpu ${CPU_TESTS})
target_link_libraries(eyetooth_tests_cpu PRIVATE eyetooth_testlib eyetooth_offline GTest::gtest_main)
eyetooth_gtest_tests(eyetooth_tests_cpu cpu)

# GL tests: need a headless GL 4.5 context (Mesa llvmpipe in CI). Label: gl.
file(GLOB GL_TESTS CONFIGURE_DEPENDS gl/*.cpp)
add_executable(eyetooth_tests_gl gl_main.cpp ${GL_TESTS})
target_link_libraries(eyetooth_tests_gl PRIVATE eyetooth_testlib eyetooth_offline)
eyetooth_gtest_tests(eyetooth_tests_gl gl)

# CLI tests: the eyetooth executable as a user runs it. Label: cli.
add_test(NAME cli.render_and_errors
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli/test_cli.sh $<TARGET_FILE:eyetooth> ${PROJECT_SOURCE_DIR})
set_tests_properties(cli.render_and_errors PROPERTIES LABELS cli)
add_test(NAME cli.options
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli/test_options.sh $<TARGET_FILE:eyetooth> ${PROJECT_SOURCE_DIR})
set_tests_properties(cli.options PROPERTIES LABELS cli TIMEOUT 300)
add_test(NAME cli.turntable
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli/test_turntable.sh $<TARGET_FILE:eyetooth> ${PROJECT_SOURCE_DIR})
set_tests_properties(cli.turntable PROPERTIES LABELS cli TIMEOUT 300)
add_test(NAME cli.turntable_farm
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli/test_farm.sh $<TARGET_FILE:eyetooth> ${PROJECT_SOURCE_DIR})
set_tests_properties(cli.turntable_farm PROPERTIES LABELS cli TIMEOUT 300)
add_test(NAME cli.mesh
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli/test_mesh.sh $<TARGET_FILE:eyetooth> ${PROJECT_SOURCE_DIR})
set_tests_properties(cli.mesh PROPERTIES LABELS cli)
add_test(NAME cli.bench
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli/test_bench.sh $<TARGET_FILE:eyetooth> ${PROJECT_SOURCE_DIR})
set_tests_properties(cli.bench PROPERTIES LABELS cli TIMEOUT 600)
add_test(NAME cli.bake
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli/test_bake.sh $<TARGET_FILE:eyetooth> ${PROJECT_SOURCE_DIR})
set_tests_properties(cli.bake PROPERTIES LABELS cli TIMEOUT 300)
add_test(NAME cli.path
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli/test_path.sh $<TARGET_FILE:eyetooth> ${PROJECT_SOURCE_DIR})
set_tests_properties(cli.path PROPERTIES LABELS cli TIMEOUT 300)
add_test(NAME cli.compare
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli/test_compare.sh $<TARGET_FILE:eyetooth> ${PROJECT_SOURCE_DIR})
set_tests_properties(cli.compare PROPERTIES LABELS cli TIMEOUT 120)

if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/editor/CMakeLists.txt AND EYETOOTH_BUILD_EDITOR)
  add_subdirectory(editor)
endif()
