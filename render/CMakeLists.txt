eyetooth_embed_shaders(EMBEDDED_SHADERS_CPP)

add_library(eyetooth_render STATIC
  camera.cpp
  cpu_reference.cpp
  environment.cpp
  environment_gpu.cpp
  eye_model.cpp
  eye_textures.cpp
  teeth_model.cpp
  pupil.cpp
  frame_targets.cpp
  gl_context_egl.cpp
  gl_debug.cpp
  gl_objects.cpp
  image.cpp
  mesh.cpp
  params.cpp
  preset.cpp
  atomic_file.cpp
  pass_ao.cpp
  readback_convert.cpp
  pass_background.cpp
  pass_composite.cpp
  pass_surface.cpp
  pass_tonemap.cpp
  renderer.cpp
  scene.cpp
  shader_program.cpp
  shader_source.cpp
  async_readback.cpp
  exr_writer.cpp
  ${EMBEDDED_SHADERS_CPP}
)
target_include_directories(eyetooth_render PUBLIC ${PROJECT_SOURCE_DIR})
target_compile_definitions(eyetooth_render
  PUBLIC GLM_FORCE_CTOR_INIT
  PRIVATE EYETOOTH_SOURCE_SHADER_DIR="${PROJECT_SOURCE_DIR}/shaders"
          EYETOOTH_VERSION="${PROJECT_VERSION}")
target_link_libraries(eyetooth_render PUBLIC
  PkgConfig::EPOXY PkgConfig::GLM PkgConfig::NLOHMANN
  PkgConfig::OIIO PkgConfig::OPENEXR Threads::Threads)
