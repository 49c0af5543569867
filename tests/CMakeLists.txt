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

# Each gtest binary runs whole, in 4 gtest shards (cpu.shard0..3, gl.shard0..3), not as one
# process per test case: a process per case spent most of the run starting up (a GL case its
# context and shaders again, ~2 s of the 2-4 s each; under ASan ~1 s of dynamic loading), and
# the cases are independent of their order (the whole gl binary passes in one process).
# -DEYETOOTH_TEST_PER_CASE=ON registers one CTest test per case instead (ctest -R NAME); one case
# by hand: build/tests/eyetooth_tests_gl --gtest_filter='AoGl.*'.
option(EYETOOTH_TEST_PER_CASE "One CTest test per gtest case instead of 4 shards per binary" OFF)
function(eyetooth_gtest_tests target label)
  if(EYETOOTH_TEST_PER_CASE AND NOT EYETOOTH_SANITIZE)
    gtest_discover_tests(${target} PROPERTIES LABELS ${label} DISCOVERY_TIMEOUT 60)
  else()
    foreach(shard RANGE 3)
      add_test(NAME ${label}.shard${shard} COMMAND ${target} --gtest_brief=1)
      set_tests_properties(${label}.shard${shard} PROPERTIES LABELS ${label} TIMEOUT 900
                           ENVIRONMENT "GTEST_TOTAL_SHARDS=4;GTEST_SHARD_INDEX=${shard}")
    endforeach()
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
add_test(NAME cli.warm
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli/test_warm.sh $<TARGET_FILE:eyetooth> ${PROJECT_SOURCE_DIR})
set_tests_properties(cli.warm PROPERTIES LABELS cli TIMEOUT 300)
add_test(NAME cli.compare
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli/test_compare.sh $<TARGET_FILE:eyetooth> ${PROJECT_SOURCE_DIR})
set_tests_properties(cli.compare PROPERTIES LABELS cli TIMEOUT 120)

if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/editor/CMakeLists.txt AND EYETOOTH_BUILD_EDITOR)
  add_subdirectory(editor)
endif()
