// PNG through libpng directly (render/core/image_read.h says why not through OIIO).
// Reading: imageio::openPng. Writing: encodePng, used by writeImage().
#pragma once
#include <string>
#include <vector>

#include "render/core/image.h"

namespace eyetooth {

// zlib level of every PNG eyetooth writes: 0 (none) .. 9 (smallest). 4, as OpenEXR 3.1.3 chose
// for its zip: on a 1280x720 turntable frame zlib takes 20 ms at 4 and 65 ms at 6 (libpng's and
// OIIO's default) for a file 5 % larger (docs/PERFORMANCE.md).
constexpr int kPngCompressionLevel = 4;

// Encodes the first `channels` (1..4; 1 grey, 2 grey + alpha, 3 RGB, 4 RGBA) of `image` as an
// 8-bit PNG tagged sRGB (sRGB, gAMA and cHRM chunks). Values are display-encoded [0,1]; each
// is clamped and rounded to the nearest of 256 levels, NaN to 0; missing channels are 1.
// "" or why not.
std::string encodePng(const Image& image, int channels, std::vector<unsigned char>& bytes,
                      int level = kPngCompressionLevel);

// The same PNG from 8-bit rows as they are (`rows`: h pointers, the top row first, each w
// pixels of `inChannels` bytes). `inChannels` is `channels`, or 4 for an RGB file: the fourth
// byte of each pixel is dropped (GL's RGBA8 readback written as RGB without a copy).
std::string encodePng8(const unsigned char* const* rows, int w, int h, int inChannels, int channels,
                       std::vector<unsigned char>& bytes, int level = kPngCompressionLevel);

}  // namespace eyetooth
