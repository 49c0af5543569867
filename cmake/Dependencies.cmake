# Every dependency comes from a Debian 12 package; a missing one fails configure
# with the package to install (scripts/install-deps.sh installs them all).
find_package(PkgConfig REQUIRED)

macro(eyetooth_require_pkg target module debpkg)
  pkg_check_modules(${target} IMPORTED_TARGET ${module})
  if(NOT ${target}_FOUND)
    message(FATAL_ERROR "eyetooth: '${module}' not found: apt-get install ${debpkg} (or run scripts/install-deps.sh)")
  endif()
endmacro()

eyetooth_require_pkg(EPOXY epoxy libepoxy-dev)
eyetooth_require_pkg(EGL egl libegl-dev)
eyetooth_require_pkg(GLM glm libglm-dev)
eyetooth_require_pkg(NLOHMANN nlohmann_json nlohmann-json3-dev)
# pkg-config, not OpenImageIOConfig.cmake: Debian's config names /usr/include/opencv4,
# which exists only with libopencv-dev installed, and CMake then refuses to generate.
eyetooth_require_pkg(OIIO OpenImageIO libopenimageio-dev)
eyetooth_require_pkg(OPENEXR OpenEXR libopenexr-dev)
eyetooth_require_pkg(PNG libpng libpng-dev)
eyetooth_require_pkg(LZMA liblzma liblzma-dev)
# The EXR writer's zip (render/core/exr_zip.cpp): libdeflate compresses a frame's blocks ~1.7x
# faster than zlib at the same size (docs/PERFORMANCE.md).
eyetooth_require_pkg(DEFLATE libdeflate libdeflate-dev)
find_package(Threads REQUIRED)

# Mesh loading and subdivision (render/core/mesh_import.*): CMake configs of Debian's packages.
macro(eyetooth_require_config name debpkg)
  find_package(${name} CONFIG QUIET)
  if(NOT ${name}_FOUND)
    message(FATAL_ERROR "eyetooth: ${name} not found: apt-get install ${debpkg} (or run scripts/install-deps.sh)")
  endif()
endmacro()
eyetooth_require_config(tinyobjloader libtinyobjloader-dev)
eyetooth_require_config(TinyGLTF libtinygltf-dev)
# The command-line parser (app/cli_args.cpp), header-only.
eyetooth_require_config(CLI11 libcli11-dev)
# Not OpenSubdivConfig.cmake: Debian's names libosdCPU.a, which the package does not ship,
# and CMake then refuses to configure. The shared library and headers are found directly.
find_library(EYETOOTH_OSD_CPU osdCPU)
find_path(EYETOOTH_OSD_INCLUDE opensubdiv/far/topologyRefiner.h)
if(NOT EYETOOTH_OSD_CPU OR NOT EYETOOTH_OSD_INCLUDE)
  message(FATAL_ERROR "eyetooth: OpenSubdiv not found: apt-get install libosd-dev (or run scripts/install-deps.sh)")
endif()
add_library(eyetooth_opensubdiv INTERFACE)
target_link_libraries(eyetooth_opensubdiv INTERFACE ${EYETOOTH_OSD_CPU})
target_include_directories(eyetooth_opensubdiv INTERFACE ${EYETOOTH_OSD_INCLUDE})

if(EYETOOTH_BUILD_EDITOR)
  eyetooth_require_pkg(GLFW glfw3 libglfw3-dev)
  eyetooth_require_pkg(IMGUI imgui libimgui-dev)
endif()

if(EYETOOTH_BUILD_TESTS)
  find_package(GTest CONFIG QUIET)
  if(NOT GTest_FOUND)
    message(FATAL_ERROR "eyetooth: GoogleTest not found: apt-get install libgtest-dev")
  endif()
endif()
