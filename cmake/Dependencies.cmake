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
find_package(Threads REQUIRED)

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
