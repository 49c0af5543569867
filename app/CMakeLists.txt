# The turntable exporter (docs/TURNTABLE.md): shared by the CLI, the bench and the editor.
add_library(eyetooth_export STATIC
  export/frame_encoder.cpp
  export/frame_pattern.cpp
  export/mp4_encoder.cpp
  export/turntable_merge.cpp
  export/turntable_exporter.cpp
  export/turntable_settings.cpp)
target_include_directories(eyetooth_export PUBLIC ${PROJECT_SOURCE_DIR})
target_compile_definitions(eyetooth_export PRIVATE EYETOOTH_VERSION="${PROJECT_VERSION}")
target_link_libraries(eyetooth_export PUBLIC eyetooth_render)

add_library(eyetooth_cli STATIC cli_args.cpp look_args.cpp shared_options.cpp)
target_include_directories(eyetooth_cli PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(eyetooth_cli PUBLIC eyetooth_render eyetooth_export PRIVATE CLI11::CLI11)

# The editor (ImGui + GLFW): app/editor/, docs/EDITOR.md. render/ never sees either.
if(EYETOOTH_BUILD_EDITOR)
  add_library(eyetooth_editor STATIC
    editor/bake_job.cpp
    editor/camera_controls.cpp
    editor/compare_pass.cpp
    editor/curve_edit.cpp
    editor/curve_widget.cpp
    editor/document.cpp
    editor/editor_actions.cpp
    editor/export_dialog.cpp
    editor/editor_app.cpp
    editor/editor_settings.cpp
    editor/relative_slider.cpp
    editor/resolution_gate.cpp
    editor/editor_ui.cpp
    editor/file_browser.cpp
    editor/frame_log.cpp
    editor/glfw_context.cpp
    editor/input_injection.cpp
    editor/look_history.cpp
    editor/param_panel.cpp
    editor/parts_panel.cpp
    editor/reference_job.cpp
    editor/reference_view.cpp
    editor/scene_actions.cpp
    editor/script.cpp
    editor/shader_warmup.cpp
    editor/viewport.cpp)
  target_include_directories(eyetooth_editor PUBLIC ${PROJECT_SOURCE_DIR} ${IMGUI_INCLUDEDIR}/backends)
  # GLFW_INCLUDE_NONE: GL comes from libepoxy (render/gl/gl.h), never GL/gl.h.
  target_compile_definitions(eyetooth_editor PRIVATE EYETOOTH_SOURCE_DIR="${PROJECT_SOURCE_DIR}" GLFW_INCLUDE_NONE)
  target_link_libraries(eyetooth_editor PUBLIC PkgConfig::IMGUI PkgConfig::GLFW eyetooth_cli eyetooth_export eyetooth_offline)
endif()

set(EYETOOTH_APP_SOURCES main.cpp huge_pages.cpp cmd_render.cpp cmd_scene.cpp cmd_preset.cpp cmd_turntable.cpp cmd_bench.cpp cmd_mesh.cpp cmd_env.cpp cmd_bake.cpp cmd_compare.cpp cmd_warm.cpp render_path.cpp)
if(EYETOOTH_BUILD_EDITOR)
  list(APPEND EYETOOTH_APP_SOURCES cmd_edit.cpp)
else()
  list(APPEND EYETOOTH_APP_SOURCES cmd_edit_stub.cpp)
endif()

add_executable(eyetooth ${EYETOOTH_APP_SOURCES})
target_compile_definitions(eyetooth PRIVATE EYETOOTH_VERSION="${PROJECT_VERSION}")
target_link_libraries(eyetooth PRIVATE eyetooth_cli eyetooth_offline)
if(EYETOOTH_BUILD_EDITOR)
  target_link_libraries(eyetooth PRIVATE eyetooth_editor)
endif()
