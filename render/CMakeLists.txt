eyetooth_embed_shaders(EMBEDDED_SHADERS_CPP)

# GL-free code: the look table, presets, mesh data, loaders, procedural assets,
# images, the CPU shading reference. The offline baker and path tracer link only this.
file(GLOB EYETOOTH_CORE_SOURCES CONFIGURE_DEPENDS core/*.cpp)
add_library(eyetooth_core STATIC ${EYETOOTH_CORE_SOURCES})
target_include_directories(eyetooth_core PUBLIC ${PROJECT_SOURCE_DIR})
target_compile_definitions(eyetooth_core
  PUBLIC GLM_FORCE_CTOR_INIT
  PRIVATE EYETOOTH_VERSION="${PROJECT_VERSION}" EYETOOTH_ASSET_DIR="${PROJECT_SOURCE_DIR}/assets")
target_link_libraries(eyetooth_core PUBLIC
  PkgConfig::GLM PkgConfig::NLOHMANN PkgConfig::OPENEXR Threads::Threads ${CMAKE_DL_LIBS}
  PRIVATE tinyobjloader::tinyobjloader tinygltf eyetooth_opensubdiv PkgConfig::LZMA PkgConfig::PNG PkgConfig::DEFLATE)

# The image module (render/core/image_module.h): OpenImageIO behind dlopen, for JPEG and HDR.
# Nothing links it: eyetooth_core loads it on first use, so a process that reads and writes
# only EXR and PNG never pays OIIO's ~240 libraries at start (docs/PERFORMANCE.md).
# It sits beside the eyetooth executable; the build tree's path is compiled in for the tests.
add_library(eyetooth_oiio MODULE oiio/oiio_module.cpp)
target_include_directories(eyetooth_oiio PRIVATE ${PROJECT_SOURCE_DIR})
target_link_libraries(eyetooth_oiio PRIVATE PkgConfig::OIIO)
set_target_properties(eyetooth_oiio PROPERTIES LIBRARY_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/app)
add_dependencies(eyetooth_core eyetooth_oiio)
target_compile_definitions(eyetooth_core PRIVATE EYETOOTH_IMAGE_MODULE_BUILD_PATH="$<TARGET_FILE:eyetooth_oiio>")

# The OpenGL 4.5 renderer: context, passes, GPU resources, shaders.
file(GLOB EYETOOTH_GL_SOURCES CONFIGURE_DEPENDS gl/*.cpp)
add_library(eyetooth_render STATIC ${EYETOOTH_GL_SOURCES} ${EMBEDDED_SHADERS_CPP})
target_compile_definitions(eyetooth_render
  PRIVATE EYETOOTH_SOURCE_SHADER_DIR="${PROJECT_SOURCE_DIR}/shaders"
          EYETOOTH_VERSION="${PROJECT_VERSION}")
target_link_libraries(eyetooth_render PUBLIC eyetooth_core PkgConfig::EPOXY)

# The offline renderer (Embree 3, CPU, GL-free): the Virtual Light Stage baker (render/offline/),
# reused by the path-traced reference.
find_package(embree 3 REQUIRED)
file(GLOB EYETOOTH_OFFLINE_SOURCES CONFIGURE_DEPENDS offline/*.cpp)
add_library(eyetooth_offline STATIC ${EYETOOTH_OFFLINE_SOURCES})
target_link_libraries(eyetooth_offline PUBLIC eyetooth_core PRIVATE embree)
target_compile_definitions(eyetooth_offline PRIVATE EYETOOTH_VERSION="${PROJECT_VERSION}")
