// Golden images: small reviewed PNGs under tests/golden/. With
// EYETOOTH_REGEN_GOLDENS=1 (scripts/regen-goldens.sh) the test writes its
// output as the new golden instead of comparing; review it by eye before committing.
#pragma once
#include <string>

#include "render/core/image.h"
#include "tests/image_compare.h"

namespace eyetooth {
class ShaderLibrary;
}

namespace eyetooth::test {

inline CompareOptions goldenOptions() {
  CompareOptions o;
  o.failThreshold = 6.0f / 255.0f;
  o.maxFailFraction = 0.005f;
  return o;
}

// Compares a display image (sRGB values in [0,1]) with tests/golden/<name>.png.
CompareResult compareToGolden(const Image& display, const std::string& name, const CompareOptions& options);

// Renders tests/golden/<name>.json (pupil settled) at w×h with `shaders` and compares
// its display image with tests/golden/<name>.png. Default thresholds: llvmpipe differs
// by a few 8-bit levels across CPUs (PITFALLS.md); texture filtering, sharp highlights
// and the AO noise move most: 6/255 per channel on at most 0.5% of pixels.
CompareResult renderAndCompareGolden(ShaderLibrary& shaders, const std::string& name, int w, int h,
                                     CompareOptions options = goldenOptions());

}  // namespace eyetooth::test
