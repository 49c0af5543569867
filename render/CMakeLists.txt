eyetooth_embed_shaders(EMBEDDED_SHADERS_CPP)

# GL-free code: the look table, presets, mesh data, loaders, procedural assets,
# images, the CPU shading reference. The offline baker and path tracer link only this.
add_library(eyetooth_core STATIC
  core/atomic_file.cpp
  core/camera.cpp
  core/cpu_reference.cpp
  core/environment.cpp
  core/exr_writer.cpp
  core/eye_model.cpp
  core/eye_textures.cpp
  core/image.cpp
  core/mesh_data.cpp
  core/params.cpp
  core/preset.cpp
  core/pupil.cpp
  core/teeth_model.cpp
)
target_include_directories(eyetooth_core PUBLIC ${PROJECT_SOURCE_DIR})
target_compile_definitions(eyetooth_core
  PUBLIC GLM_FORCE_CTOR_INIT
  PRIVATE EYETOOTH_VERSION="${PROJECT_VERSION}")
target_link_libraries(eyetooth_core PUBLIC
  PkgConfig::GLM PkgConfig::NLOHMANN PkgConfig::OIIO PkgConfig::OPENEXR Threads::Threads)

# The OpenGL 4.5 renderer: context, passes, GPU resources, shaders.
add_library(eyetooth_render STATIC
  gl/async_readback.cpp
  gl/environment_gpu.cpp
  gl/frame_targets.cpp
  gl/gl_context_egl.cpp
  gl/gl_debug.cpp
  gl/gl_objects.cpp
  gl/mesh.cpp
  gl/pass_ao.cpp
  gl/pass_background.cpp
  gl/pass_composite.cpp
  gl/pass_surface.cpp
  gl/pass_tonemap.cpp
  gl/readback_convert.cpp
  gl/renderer.cpp
  gl/scene.cpp
  gl/shader_program.cpp
  gl/shader_source.cpp
  ${EMBEDDED_SHADERS_CPP}
)
target_compile_definitions(eyetooth_render
  PRIVATE EYETOOTH_SOURCE_SHADER_DIR="${PROJECT_SOURCE_DIR}/shaders"
          EYETOOTH_VERSION="${PROJECT_VERSION}")
target_link_libraries(eyetooth_render PUBLIC eyetooth_core PkgConfig::EPOXY)
