// Texture images for imported materials: PNG, JPEG, EXR and HDR only, each opened
// with its own reader (render/core/image_read.h; never a probe of every format), from a file
// or from bytes embedded in a glb / data URI. Anything else becomes a checker.

#include <cstring>
#include <filesystem>
#include <fstream>

#include "render/core/atomic_file.h"
#include "render/core/image_read.h"
#include "render/core/mesh_import_internal.h"

namespace fs = std::filesystem;

namespace eyetooth {

namespace {

constexpr int kMaxTextureDim = 16384;
// The float RGBA of the largest texture (4 GiB); a header claiming more (dimensions × the
// channels read) is refused before its pixels are allocated.
constexpr size_t kMaxTextureBytes = size_t(kMaxTextureDim) * kMaxTextureDim * 4 * sizeof(float);

// The reader an image's first bytes name (imageio::open), or nullptr.
const char* formatOf(const unsigned char* d, size_t n) {
  if (n >= 8 && std::memcmp(d, "\x89PNG\r\n\x1a\n", 8) == 0) return "png";
  if (n >= 3 && d[0] == 0xFF && d[1] == 0xD8 && d[2] == 0xFF) return "jpeg";
  if (n >= 4 && std::memcmp(d, "\x76\x2f\x31\x01", 4) == 0) return "openexr";
  if (n >= 2 && d[0] == '#' && d[1] == '?') return "hdr";  // "#?RADIANCE" / "#?RGBE"
  return nullptr;
}

bool readAs(const char* format, const std::string& name, const unsigned char* memory, size_t size, Image& out,
            std::string& why) {
  std::unique_ptr<imageio::Input> in;
  if (auto e = imageio::open(format, name, memory, size, in); !e.empty()) {
    why = "corrupt " + std::string(format) + " image: " + e;
    return false;
  }
  const imageio::Header& spec = in->header();
  if (spec.width > kMaxTextureDim || spec.height > kMaxTextureDim) {
    why = "image is " + std::to_string(spec.width) + "x" + std::to_string(spec.height) + ", larger than " +
          std::to_string(kMaxTextureDim) + "x" + std::to_string(kMaxTextureDim);
    return false;
  }
  why = imageio::readRgba(*in, kMaxTextureBytes, true, out);
  return why.empty();
}

}  // namespace

namespace meshio {

bool decodeImageMemory(const unsigned char* data, size_t size, Image& out, std::string& why) {
  const char* format = formatOf(data, size);
  if (!format) {
    why = "not a PNG, JPEG, EXR or HDR image";
    return false;
  }
  return readAs(format, std::string("memory.") + format, data, size, out, why);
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

Image missingTextureChecker() { return meshio::checkerImage(); }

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
  if (auto e = regularFileError(ref.path); !e.empty())
    return checker(e == "no such file" ? "texture not found" : e == "is a directory" ? "is a directory, not a texture" : e);
  unsigned char head[16] = {};
  std::ifstream f(ref.path, std::ios::binary);
  if (!f) return checker("cannot open texture");
  f.read(reinterpret_cast<char*>(head), sizeof head);
  const char* format = formatOf(head, size_t(f.gcount()));
  if (!format) return checker("not a PNG, JPEG, EXR or HDR image");
  Image img;
  std::string why;
  if (!readAs(format, ref.path, nullptr, 0, img, why)) return checker(why);
  return img;
}

}  // namespace eyetooth
