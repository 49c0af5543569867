// The image module: OpenImageIO behind dlopen, for the formats eyetooth reads or writes only
// when an artist brings them (JPEG, Radiance HDR). Debian's OIIO 2.4 links ~240 libraries
// (OpenCV, DCMTK, FFmpeg, OpenVDB, ...) with BIND_NOW; a process that links it spends 0.4-0.6 s
// in the dynamic loader before main() on this machine, which is most of `eyetooth --help` and a
// quarter of a still. EXR goes through OpenEXR and PNG through libpng (reading) and our own writer; this module is loaded
// the first time anything else is asked for (docs/PERFORMANCE.md "Process start").
//
// The module is libeyetooth_oiio.so (render/core/oiio_module.cpp), found in this order:
//   $EYETOOTH_IMAGE_MODULE (when set, only there), beside the executable, ../lib/eyetooth/ from
//   it, the build tree.
// It is built with the same compiler and flags as the rest, so the C++ types below cross it.
#pragma once
#include <memory>
#include <string>
#include <vector>

#include "render/core/image.h"
#include "render/core/image_read.h"

namespace eyetooth::imageio {

// Bumped whenever the table changes; a module of another version is refused.
constexpr int kImageModuleVersion = 1;

struct ImageModule {
  int version = kImageModuleVersion;
  // Opens with OIIO's reader `format` ("jpeg", "hdr") only; `memory` as in imageio::open.
  std::string (*open)(const char* format, const std::string& path, const unsigned char* memory, size_t size,
                      std::unique_ptr<Input>& in) = nullptr;
  // Encodes `channels` of `image` (1..4; missing ones 1) as 8-bit `format` ("jpeg") into
  // `bytes`; values are display-encoded [0,1]. "" or why not.
  std::string (*encode8)(const char* format, const Image& image, int channels, std::vector<unsigned char>& bytes) =
      nullptr;
};

// The loaded module; loads it on the first call (thread-safe). Throws std::runtime_error
// ("cannot load the image module (needed for FORMAT images): why") when it cannot.
const ImageModule& imageModule(const char* neededFor);

}  // namespace eyetooth::imageio

// The one symbol the module exports.
extern "C" const eyetooth::imageio::ImageModule* eyetooth_image_module();
