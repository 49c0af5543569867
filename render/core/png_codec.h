// PNG without OIIO (render/core/image_read.h says why). Reading: imageio::openPng, through
// libpng. Writing: encodePng, used by writeImage(), and encodePng8: our own chunk writer, one
// IDAT deflated by libdeflate (render/core/deflate.h).
#pragma once
#include <cstddef>
#include <string>
#include <vector>

#include "render/core/image.h"

namespace eyetooth {

// libdeflate level of every PNG eyetooth writes: 0 (stored) .. 12 (smallest). At 2, with every
// row filtered "Up", a rendered 1280x720 frame takes ~17-24 ms to encode (filter and deflate)
// against 42-67 ms through libpng at zlib level 4 (its adaptive filters and zlib), for a file
// within -2..+3 % of that one's size (docs/PERFORMANCE.md).
constexpr int kPngCompressionLevel = 2;
// What every PNG's gAMA (1/2.2 x 100000) and cHRM (white, red, green, blue x and y of sRGB and D65,
// x 100000) chunks hold, beside its sRGB chunk (libpng's png_set_sRGB_gAMA_and_cHRM values).
constexpr unsigned kPngGamma = 45455;
constexpr unsigned kPngChromaticities[8] = {31270, 32900, 64000, 33000, 30000, 60000, 15000, 6000};
// The zlib stream goes into IDAT chunks of at most this many bytes (the format allows < 2^31).
constexpr size_t kIdatBytes = size_t(1) << 30;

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
