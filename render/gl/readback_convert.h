// One conversion from raw texture bytes (as glGetTextureImage or a pixel buffer
// returns them, rows bottom-up) to the Images the Renderer hands out: the synchronous
// reads (Renderer::readLinear / readDisplay / readAov) and the exporter's asynchronous
// PBO path both go through these, so the two cannot drift apart.
#pragma once
#include <vector>

#include "render/gl/async_readback.h"
#include "render/core/image.h"
#include "render/gl/renderer.h"

namespace eyetooth {

struct FrameTargets;
class Look;

// How a float target is read: half-float targets as stored (exact, half the bytes).
ReadbackSource floatReadbackSource(const Texture2D& tex);
// The target and format an AOV is read from.
ReadbackSource aovReadbackSource(Aov aov, const FrameTargets& targets);
ReadbackSource displayReadbackSource(const FrameTargets& targets);

// A window depth d (0..1, the depth buffer's) as the camera-space distance along the view axis
// for planes n and f (the depth AOV's value where d < 1).
float viewDistanceFromWindowDepth(float d, double n, double f);

// Reads `src` synchronously (glGetTextureImage, pack alignment 1).
std::vector<unsigned char> readTextureBytes(const ReadbackSource& src);

// Beauty: composited radiance, NaN/Inf -> 0, RGB × 2^post.exposure.
Image linearFromRaw(const std::vector<unsigned char>& raw, const ReadbackSource& src, const Look& look);
// Display: RGBA8 / 255.
Image displayFromRaw(const std::vector<unsigned char>& raw, int w, int h);
// An AOV (see Aov for each one's channels).
Image aovFromRaw(Aov aov, const std::vector<unsigned char>& raw, const ReadbackSource& src, const Look& look);

}  // namespace eyetooth
