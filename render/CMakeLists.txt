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
  PkgConfig::GLM PkgConfig::NLOHMANN PkgConfig::OIIO PkgConfig::OPENEXR Threads::Threads
  PRIVATE tinyobjloader::tinyobjloader tinygltf eyetooth_opensubdiv PkgConfig::LZMA)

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
