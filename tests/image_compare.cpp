#include "tests/image_compare.h"

#include <OpenImageIO/imagebuf.h>
#include <OpenImageIO/imagebufalgo.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <sstream>

OIIO_NAMESPACE_USING
namespace fs = std::filesystem;

namespace eyetooth::test {

std::string testOutputDir() {
  fs::path d = fs::path(EYETOOTH_TEST_OUTPUT_DIR);
  fs::create_directories(d);
  return d.string();
}

std::string CompareResult::summary() const {
  std::ostringstream o;
  o << (pass ? "pass" : "FAIL") << ": max error " << maxError << ", mean " << meanError << ", " << failures << " of "
    << compared << " pixels over threshold";
  return o.str();
}

namespace {

ImageBuf toBuf(const Image& img) {
  ImageSpec spec(img.width, img.height, img.channels, TypeDesc::FLOAT);
  ImageBuf buf(spec);
  buf.set_pixels(ROI::All(), TypeDesc::FLOAT, img.pixels.data());
  return buf;
}

void writeBoth(const ImageBuf& b, const std::string& base) {
  b.write(base + ".exr");
  ImageBuf clamped = ImageBufAlgo::clamp(b, 0.0f, 1.0f);
  clamped.write(base + ".png", TypeDesc::UINT8);
}

}  // namespace

CompareResult compareImages(const Image& actual, const Image& expected, const CompareOptions& opt,
                            const std::string& name, const std::vector<unsigned char>* mask) {
  CompareResult r;
  if (actual.width != expected.width || actual.height != expected.height) {
    r.pass = false;
    r.maxError = 1e30;
    return r;
  }
  // Masked or relative comparisons are done on a per-pixel error image that
  // ImageBufAlgo::compare then measures against zero, so both paths report the same statistics.
  Image err(actual.width, actual.height, opt.channels);
  for (int y = 0; y < actual.height; ++y)
    for (int x = 0; x < actual.width; ++x) {
      const size_t p = size_t(y) * actual.width + x;
      for (int c = 0; c < opt.channels; ++c) {
        const float a = actual.at(x, y)[c], e = expected.at(x, y)[c];
        float d = std::abs(a - e);
        if (opt.relative) d /= std::max(std::abs(e), opt.relativeFloor);
        if (mask && !(*mask)[p]) d = 0.0f;
        if (!std::isfinite(a)) d = 1e30f;
        err.pixels[p * opt.channels + c] = d;
      }
    }
  ImageBuf errBuf = toBuf(err);
  ImageBuf zero(errBuf.spec());
  ImageBufAlgo::zero(zero);
  auto cr = ImageBufAlgo::compare(errBuf, zero, opt.failThreshold, opt.failThreshold);
  size_t compared = size_t(actual.width) * actual.height;
  if (mask) compared = size_t(std::count_if(mask->begin(), mask->end(), [](unsigned char m) { return m != 0; }));
  r.compared = compared;
  r.maxError = cr.maxerror;
  r.meanError = compared ? cr.meanerror * double(actual.width) * actual.height / double(compared) : 0.0;
  r.failures = size_t(cr.nfail);
  r.pass = compared > 0 && double(r.failures) <= opt.maxFailFraction * double(compared) && r.maxError <= opt.maxAbs;
  if (!r.pass) {
    const std::string base = testOutputDir() + "/" + name;
    writeBoth(toBuf(actual), base + "_actual");
    writeBoth(toBuf(expected), base + "_expected");
    // scale the difference so the threshold maps to mid-grey
    ImageBuf scaled = ImageBufAlgo::mul(errBuf, 0.5f / std::max(opt.failThreshold, 1e-6f));
    writeBoth(scaled, base + "_diff");
  }
  return r;
}

}  // namespace eyetooth::test
