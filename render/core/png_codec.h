// PNG through libpng directly (render/core/image_read.h says why not through OIIO).
// Reading: imageio::openPng. Writing: encodePng, used by writeImage().
#pragma once
#include <string>
#include <vector>

#include "render/core/image.h"

namespace eyetooth {

// zlib level of every PNG eyetooth writes: 0 (none) .. 9 (smallest). 6 is libpng's and OIIO's
// default; docs/PERFORMANCE.md has what the others cost and save on a turntable frame.
constexpr int kPngCompressionLevel = 6;

// Encodes the first `channels` (1..4; 1 grey, 2 grey + alpha, 3 RGB, 4 RGBA) of `image` as an
// 8-bit PNG tagged sRGB (sRGB, gAMA and cHRM chunks). Values are display-encoded [0,1]; each
// is clamped and rounded to the nearest of 256 levels, NaN to 0; missing channels are 1.
// "" or why not.
std::string encodePng(const Image& image, int channels, std::vector<unsigned char>& bytes,
                      int level = kPngCompressionLevel);

}  // namespace eyetooth
