// Texture images for imported materials: PNG, JPEG, EXR and HDR only, each opened
// with its own OIIO reader (never OIIO's probing of every format), from a file or
// from bytes embedded in a glb / data URI. Anything else becomes a checker.
#include <OpenImageIO/filesystem.h>
#include <OpenImageIO/imageio.h>

#include <cstring>
#include <filesystem>
#include <fstream>

#include "render/core/mesh_import_internal.h"

namespace fs = std::filesystem;

namespace eyetooth {

namespace {

constexpr int kMaxTextureDim = 16384;

// The OIIO format an image's first bytes show, or nullptr.
const char* formatOf(const unsigned char* d, size_t n) {
  if (n >= 8 && std::memcmp(d, "\x89PNG\r\n\x1a\n", 8) == 0) return "png";
  if (n >= 3 && d[0] == 0xFF && d[1] == 0xD8 && d[2] == 0xFF) return "jpeg";
  if (n >= 4 && std::memcmp(d, "\x76\x2f\x31\x01", 4) == 0) return "openexr";
  if (n >= 2 && d[0] == '#' && d[1] == '?') return "hdr";  // "#?RADIANCE" / "#?RGBE"
  return nullptr;
}

bool readAs(const char* format, const std::string& name, OIIO::Filesystem::IOProxy* proxy, Image& out,
            std::string& why) {
  auto in = OIIO::ImageInput::create(format);
  if (!in) {
    why = std::string("no ") + format + " reader: " + OIIO::geterror();
    return false;
  }
  // OIIO's thread pool only converts pixels here, and waking it costs more than it saves
  // (1.6 s instead of 0.17 s for the 480 small images of the corrupt-file test).
  in->threads(1);
  if (proxy && !in->set_ioproxy(proxy)) {
    why = std::string("the ") + format + " reader cannot read from memory";
    return false;
  }
  OIIO::ImageSpec config, spec;
  config.attribute("oiio:UnassociatedAlpha", 1);
  if (!in->open(name, spec, config)) {
    why = "corrupt " + std::string(format) + " image: " + in->geterror();
    return false;
  }
  if (spec.width <= 0 || spec.height <= 0 || spec.nchannels <= 0) {
    why = "image has no pixels";
    return false;
  }
  if (spec.width > kMaxTextureDim || spec.height > kMaxTextureDim) {
    why = "image is " + std::to_string(spec.width) + "x" + std::to_string(spec.height) + ", larger than " +
          std::to_string(kMaxTextureDim) + "x" + std::to_string(kMaxTextureDim);
    return false;
  }
  const int nc = spec.nchannels;
  std::vector<float> raw(size_t(spec.width) * spec.height * nc);
  if (!in->read_image(0, 0, 0, nc, OIIO::TypeDesc::FLOAT, raw.data())) {
    why = "truncated or corrupt image: " + in->geterror();
    return false;
  }
  auto find = [&](const char* c) {
    for (int i = 0; i < nc; ++i)
      if (spec.channelnames[size_t(i)] == c) return i;
    return -1;
  };
  int ch[4] = {find("R"), find("G"), find("B"), find("A")};
  if (ch[0] < 0) ch[0] = 0;
  if (ch[1] < 0) ch[1] = nc >= 3 ? 1 : ch[0];
  if (ch[2] < 0) ch[2] = nc >= 3 ? 2 : ch[0];
  if (ch[3] < 0 && (nc == 2 || nc == 4)) ch[3] = nc - 1;
  out = Image(spec.width, spec.height, 4);
  for (size_t p = 0; p < size_t(spec.width) * spec.height; ++p)
    for (int c = 0; c < 4; ++c) out.pixels[p * 4 + c] = ch[c] >= 0 ? raw[p * nc + size_t(ch[c])] : 1.0f;
  return true;
}

}  // namespace

namespace meshio {

bool decodeImageMemory(const unsigned char* data, size_t size, Image& out, std::string& why) {
  const char* format = formatOf(data, size);
  if (!format) {
    why = "not a PNG, JPEG, EXR or HDR image";
    return false;
  }
  OIIO::Filesystem::IOMemReader proxy(data, size);
  return readAs(format, std::string("memory.") + format, &proxy, out, why);
}

Image checkerImage() {
  constexpr int kSize = 256, kCell = 32;
  Image img(kSize, kSize, 4);
  for (int y = 0; y < kSize; ++y)
    for (int x = 0; x < kSize; ++x) {
      float* p = img.at(x, y);
      const bool magenta = ((x / kCell) + (y / kCell)) % 2 == 0;
      p[0] = magenta ? 1.0f : 0.0f, p[1] = 0.0f, p[2] = magenta ? 1.0f : 0.0f, p[3] = 1.0f;
    }
  return img;
}

}  // namespace meshio

Image loadTextureOrChecker(const TextureRef& ref, std::string& warning) {
  warning.clear();
  if (ref.image) return *ref.image;
  auto checker = [&](const std::string& why) {
    warning = "'" + ref.path + "': " + why + "; using a checker";
    return meshio::checkerImage();
  };
  if (ref.path.empty()) {
    warning = "texture slot is empty; using a checker";
    return meshio::checkerImage();
  }
  std::error_code ec;
  if (!fs::exists(ref.path, ec)) return checker("texture not found");
  if (fs::is_directory(ref.path, ec)) return checker("is a directory, not a texture");
  unsigned char head[16] = {};
  std::ifstream f(ref.path, std::ios::binary);
  if (!f) return checker("cannot open texture");
  f.read(reinterpret_cast<char*>(head), sizeof head);
  const char* format = formatOf(head, size_t(f.gcount()));
  if (!format) return checker("not a PNG, JPEG, EXR or HDR image");
  Image img;
  std::string why;
  if (!readAs(format, ref.path, nullptr, img, why)) return checker(why);
  return img;
}

}  // namespace eyetooth
