// Image comparison for tests, on OpenImageIO's ImageBufAlgo::compare.
// Two thresholds (STYLE.md): a pixel fails when any channel differs by more
// than `failThreshold`; the comparison fails when more than `maxFailFraction`
// of the pixels in the mask fail, or any differs by more than `maxAbs`.
// On failure actual, expected and a scaled difference image are written to
// <build>/test-output/<name>_{actual,expected,diff}.exr (and .png).
#pragma once
#include <string>
#include <vector>

#include "render/core/image.h"

namespace eyetooth::test {

struct CompareOptions {
  float failThreshold = 5.0f / 255.0f;  // per-channel difference that makes a pixel fail
  float maxFailFraction = 0.001f;       // fraction of compared pixels allowed to fail
  float maxAbs = 1e30f;                 // no pixel may differ by more than this
  bool relative = false;                // thresholds relative to max(|expected|, floor)
  float relativeFloor = 1e-3f;
  int channels = 3;                     // compare the first N channels
};

struct CompareResult {
  bool pass = false;
  double maxError = 0, meanError = 0;
  size_t failures = 0, compared = 0;
  std::string summary() const;
};

// `mask` (optional, width*height): pixels with mask 0 are not compared.
CompareResult compareImages(const Image& actual, const Image& expected, const CompareOptions& options,
                            const std::string& name, const std::vector<unsigned char>* mask = nullptr);

std::string testOutputDir();

}  // namespace eyetooth::test
