// Golden images: small reviewed PNGs under tests/golden/. With
// EYETOOTH_REGEN_GOLDENS=1 (scripts/regen-goldens.sh) the test writes its
// output as the new golden instead of comparing; review it by eye before committing.
#pragma once
#include <string>

#include "render/image.h"
#include "tests/image_compare.h"

namespace eyetooth::test {

// Compares a display image (sRGB values in [0,1]) with tests/golden/<name>.png.
CompareResult compareToGolden(const Image& display, const std::string& name, const CompareOptions& options);

}  // namespace eyetooth::test
