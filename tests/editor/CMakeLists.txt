# Editor tests. The CPU part (curve editing, undo history, document, script
# parsing, camera controls, directory listing) always runs; the session test
# opens a real GLFW window under Xvfb on Mesa.
file(GLOB EDITOR_CPU_TESTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/test_*.cpp)
add_executable(eyetooth_tests_editor_cpu ${EDITOR_CPU_TESTS})
target_link_libraries(eyetooth_tests_editor_cpu PRIVATE eyetooth_editor eyetooth_testlib GTest::gtest_main)
gtest_discover_tests(eyetooth_tests_editor_cpu PROPERTIES LABELS cpu DISCOVERY_TIMEOUT 60)

# Exit 77: xvfb-run is not installed (the only reason to skip; CI has it).
add_test(NAME editor.xvfb_session
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/test_editor_session.sh $<TARGET_FILE:eyetooth> ${PROJECT_SOURCE_DIR})
set_tests_properties(editor.xvfb_session PROPERTIES LABELS editor SKIP_RETURN_CODE 77 TIMEOUT 600)

# The Reference view: the path-traced B traced in the background (a few seconds of tracing).
add_test(NAME editor.reference
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/test_editor_reference.sh $<TARGET_FILE:eyetooth> ${PROJECT_SOURCE_DIR})
set_tests_properties(editor.reference PROPERTIES LABELS editor SKIP_RETURN_CODE 77 TIMEOUT 400)
