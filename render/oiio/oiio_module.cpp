// The image module (render/core/image_module.h): OpenImageIO's readers and writers of the
// formats eyetooth does not handle itself, built as libeyetooth_oiio.so and loaded on first use.
// Only header-only eyetooth types cross into it (Image, imageio::Input); it links no eyetooth code.
#include <OpenImageIO/filesystem.h>
#include <OpenImageIO/imageio.h>

#include <algorithm>
#include <cmath>

#include "render/core/image_module.h"

OIIO_NAMESPACE_USING

namespace eyetooth::imageio {

namespace {

std::string shortened(const std::string& s) { return s.size() > 200 ? s.substr(0, 200) : s; }

class OiioInput : public Input {
public:
  std::unique_ptr<Filesystem::IOMemReader> proxy;
  std::unique_ptr<ImageInput> in;
  void setHeader(Header h) { header_ = std::move(h); }

  std::string read(int y0, int y1, const std::vector<int>& channels, float* dst) override {
    if (y0 < 0 || y1 > header_.height || y0 >= y1) return "no such rows";
    if (channels.empty()) return "";
    const int nc = int(header_.channels.size());
    for (int c : channels)
      if (c < 0 || c >= nc) return "no such channel";
    const int lo = *std::min_element(channels.begin(), channels.end());
    const int hi = *std::max_element(channels.begin(), channels.end()) + 1;
    const size_t n = size_t(hi - lo), w = size_t(header_.width), k = channels.size();
    std::vector<float> raw(size_t(y1 - y0) * w * n);
    const ImageSpec& spec = in->spec();
    if (!in->read_scanlines(0, 0, spec.y + y0, spec.y + y1, 0, lo, hi, TypeDesc::FLOAT, raw.data())) {
      const std::string e = in->geterror();
      return "truncated or corrupt image" + (e.empty() ? std::string() : ": " + shortened(e));
    }
    for (size_t p = 0; p < size_t(y1 - y0) * w; ++p)
      for (size_t i = 0; i < k; ++i) dst[p * k + i] = raw[p * n + size_t(channels[i] - lo)];
    return "";
  }
};

std::string openWith(const char* format, const std::string& path, const unsigned char* memory, size_t size,
                     std::unique_ptr<Input>& out) {
  auto r = std::make_unique<OiioInput>();
  r->in = ImageInput::create(format);  // by format name: this reader, no other
  if (!r->in) {
    const std::string e = OIIO::geterror();
    return std::string("no ") + format + " reader" + (e.empty() ? "" : ": " + shortened(e));
  }
  // OIIO's thread pool only converts pixels here, and waking it costs more than it saves.
  r->in->threads(1);
  if (memory) {
    r->proxy = std::make_unique<Filesystem::IOMemReader>(const_cast<unsigned char*>(memory), size);
    if (!r->in->set_ioproxy(r->proxy.get())) return std::string("the ") + format + " reader cannot read from memory";
  }
  ImageSpec config, spec;
  config.attribute("oiio:UnassociatedAlpha", 1);
  if (!r->in->open(path, spec, config)) {
    const std::string e = r->in->geterror();
    OIIO::geterror();  // clear the thread's error so it does not leak into a later message
    return "not a valid " + std::string(format) + " file" + (e.empty() ? std::string() : ": " + shortened(e));
  }
  const ImageSpec& s = r->in->spec();
  if (s.width <= 0 || s.height <= 0 || s.nchannels <= 0 || s.depth > 1) return "image has no pixels or is a volume";
  Header h;
  h.width = s.width;
  h.height = s.height;
  h.channels = s.channelnames;
  r->setHeader(std::move(h));
  out = std::move(r);
  return "";
}

std::string encode8(const char* format, const Image& image, int channels, std::vector<unsigned char>& bytes) {
  auto out = ImageOutput::create(format);
  if (!out) {
    const std::string e = OIIO::geterror();
    return std::string("no ") + format + " writer" + (e.empty() ? "" : ": " + shortened(e));
  }
  ImageSpec spec(image.width, image.height, channels, TypeDesc::UINT8);
  spec.attribute("oiio:ColorSpace", "sRGB");
  if (channels == 4) spec.alpha_channel = 3;
  std::vector<float> data(size_t(image.width) * image.height * size_t(channels));
  for (size_t p = 0; p < size_t(image.width) * image.height; ++p)
    for (int c = 0; c < channels; ++c) {
      const float x = c < image.channels ? image.pixels[p * size_t(image.channels) + size_t(c)] : 1.0f;
      data[p * size_t(channels) + size_t(c)] = std::isfinite(x) ? x : 0.0f;
    }
  bytes.clear();
  Filesystem::IOVecOutput proxy(bytes);
  if (!out->set_ioproxy(&proxy)) return std::string("the ") + format + " writer cannot write to memory";
  if (!(out->open("memory", spec) && out->write_image(TypeDesc::FLOAT, data.data()) && out->close()))
    return "write failed: " + shortened(out->geterror());
  return "";
}

const ImageModule kModule = [] {
  ImageModule m;
  m.version = kImageModuleVersion;
  m.open = openWith;
  m.encode8 = encode8;
  return m;
}();

}  // namespace

}  // namespace eyetooth::imageio

extern "C" __attribute__((visibility("default"))) const eyetooth::imageio::ImageModule* eyetooth_image_module() {
  return &eyetooth::imageio::kModule;
}
