#include "tests/golden.h"

#include <cstdlib>
#include <filesystem>

#include "render/core/preset.h"
#include "render/gl/renderer.h"

namespace eyetooth::test {

CompareResult compareToGolden(const Image& display, const std::string& name, const CompareOptions& options) {
  const std::string path = std::string(EYETOOTH_SOURCE_DIR) + "/tests/golden/" + name + ".png";
  const char* regen = std::getenv("EYETOOTH_REGEN_GOLDENS");
  if (regen && std::string(regen) == "1") {
    writeImage(path, display);
    CompareResult r;
    r.pass = true;
    return r;
  }
  if (!std::filesystem::exists(path)) {
    CompareResult r;
    r.pass = false;
    r.maxError = 1e30;
    return r;
  }
  return compareImages(display, readImage(path), options, "golden_" + name);
}

CompareResult renderAndCompareGolden(ShaderLibrary& shaders, const std::string& name, int w, int h,
                                     CompareOptions options) {
  Look look;
  loadPresetFile(std::string(EYETOOTH_SOURCE_DIR) + "/tests/golden/" + name + ".json", look);
  Renderer r(shaders);
  r.updatePupil(look, -1);
  r.render(look, w, h);
  return compareToGolden(r.readDisplay(), name, options);
}

}  // namespace eyetooth::test
