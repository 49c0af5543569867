// Resampling of float images (supersampled stills and turntable frames, app/export/frame_encoder.h).
#pragma once
#include "render/core/image.h"

namespace eyetooth {

// Support of the resampling filter, in output pixels: 3 is the Blackman-Harris window's usual
// width (the one OIIO's `resize` defaults to for it).
constexpr float kResampleFilterWidth = 3.0f;

// The 4-term Blackman-Harris window (Harris 1978: a0..a3 = 0.35875, 0.48829, 0.14128, 0.01168),
// centred on 0 and reaching 0 at +-width/2; 1 at the centre.
float blackmanHarris(float x, float width = kResampleFilterWidth);

// Resizes `src` to w x h with the separable Blackman-Harris filter, kResampleFilterWidth output
// pixels wide (scaled to the source when shrinking), weights normalised per pixel; pixels
// beyond the edge repeat the edge. All channels alike (linear data: filter before any encoding).
// Returns `src` itself when the size is unchanged.
Image resizeBlackmanHarris(const Image& src, int w, int h);

}  // namespace eyetooth
