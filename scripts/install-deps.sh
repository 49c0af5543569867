#!/usr/bin/env bash
# Installs every build, run and test dependency of eyetooth from Debian 12 packages.
# Idempotent: packages already present are skipped, and apt is not touched when
# nothing is missing. Usage: scripts/install-deps.sh
set -euo pipefail

required=(
  build-essential cmake pkg-config git
  libimgui-dev          # Dear ImGui 1.86 (static lib includes GLFW + OpenGL3 backends)
  libglfw3-dev          # GLFW 3.3 (editor window)
  libglm-dev            # GLM
  libopenimageio-dev    # OpenImageIO 2.4 (JPEG/HDR via the image module, tests' compare)
  openimageio-tools     # oiiotool/iinfo (used by scripts and for inspection)
  libopenexr-dev        # OpenEXR 3.1
  libpng-dev            # libpng 1.6: PNG read and write without loading OIIO (render/core/png_codec.cpp)
  libdeflate-dev        # libdeflate 1.14: the EXR writer's zip blocks (render/core/exr_zip.cpp)
  nlohmann-json3-dev    # nlohmann-json 3.11
  libgtest-dev          # GoogleTest
  libegl-dev libgl-dev libegl1-mesa-dev libgl1-mesa-dri  # EGL/GL + Mesa llvmpipe
  libepoxy-dev          # GL function loading for EGL and GLX contexts
  xvfb xauth            # editor tests run a real GLFW window under Xvfb
  libembree-dev         # Embree 3: the offline baker and path tracer (render/offline/)
  libtinyobjloader-dev  # OBJ + MTL loading (render/core/mesh_import.cpp)
  libtinygltf-dev       # glTF 2.0 .gltf/.glb loading and writing
  libosd-dev            # OpenSubdiv: Catmull-Clark subdivision of quad meshes
  liblzma-dev xz-utils  # .obj.xz blendshapes
  ffmpeg                # MP4 turntables (eyetooth turntable --mp4) and their test
  libcli11-dev          # CLI11 2.1 (header-only): the command-line parser (app/cli_args.cpp)
  clang libclang-rt-14-dev  # clang 14 + libFuzzer and its sanitizer runtimes (scripts/fuzz.sh, tests/fuzz/)
  llvm                  # llvm-symbolizer: file:line in sanitizer and fuzzer reports
)
optional=()

want=("${required[@]}")
if [[ "${1:-}" == "--with-optional" ]]; then want+=("${optional[@]+"${optional[@]}"}"); fi

missing=()
for p in "${want[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done

if [[ ${#missing[@]} -eq 0 ]]; then
  echo "install-deps: all ${#want[@]} packages present"
  exit 0
fi

echo "install-deps: installing ${missing[*]}"
SUDO=""
if [[ $(id -u) -ne 0 ]]; then SUDO="sudo"; fi
export DEBIAN_FRONTEND=noninteractive
$SUDO apt-get update -qq
$SUDO apt-get install -y -qq --no-install-recommends "${missing[@]}"
