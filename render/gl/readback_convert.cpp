#include "render/gl/readback_convert.h"

#include <Imath/half.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <stdexcept>
#include <string>

#include "render/core/camera.h"
#include "render/gl/frame_targets.h"
#include "render/core/params.h"

namespace eyetooth {

namespace {

// GL rows start at the bottom, Image rows at the top: every conversion below writes row y of the
// raw copy to row h-1-y.
const std::vector<unsigned char>& checked(const std::vector<unsigned char>& raw, size_t bytes, const char* what) {
  if (raw.size() != bytes) throw std::runtime_error(std::string(what) + " readback has the wrong size");
  return raw;
}

// Renderer's readTexture(tex, GL_FLOAT): RGBA float, rows flipped. The copy may have been
// taken as half floats (RGBA16F, R16F targets: half the bytes, and a plain copy in the
// driver); half -> float is exact, so the result is the same as a GL_FLOAT read. A red-only
// source reads as (r, 0, 0, 1), as GL defines for RGBA reads of a RED texture.
Image floatRgbaFromRaw(const std::vector<unsigned char>& raw, const ReadbackSource& src, const char* what) {
  const int w = src.width, h = src.height;
  Image img(w, h, 4, Image::Uninitialized{});  // every value is written below
  checked(raw, src.bytes(), what);
  const size_t row = size_t(w) * 4;
  // Each source row (bottom-up) straight into its flipped place: one pass over the frame, which
  // the exporter's writer threads make for every AOV of every frame.
  if (src.type == GL_FLOAT && src.format == GL_RGBA) {
    const auto* f = reinterpret_cast<const float*>(raw.data());
    for (int y = 0; y < h; ++y) std::memcpy(img.pixels.data() + size_t(h - 1 - y) * row, f + size_t(y) * row, row * 4);
  } else if (src.type == GL_HALF_FLOAT && src.format == GL_RGBA) {
    const auto* bits = reinterpret_cast<const uint16_t*>(raw.data());
    for (int y = 0; y < h; ++y) {
      const uint16_t* in = bits + size_t(y) * row;
      float* out = img.pixels.data() + size_t(h - 1 - y) * row;
      for (size_t i = 0; i < row; ++i) {
        Imath::half v;
        v.setBits(in[i]);
        out[i] = float(v);
      }
    }
  } else if (src.type == GL_HALF_FLOAT && src.format == GL_RED) {
    const auto* bits = reinterpret_cast<const uint16_t*>(raw.data());
    for (int y = 0; y < h; ++y) {
      const uint16_t* in = bits + size_t(y) * w;
      float* out = img.pixels.data() + size_t(h - 1 - y) * row;
      for (int x = 0; x < w; ++x) {
        Imath::half v;
        v.setBits(in[x]);
        out[4 * x] = float(v);
        out[4 * x + 1] = 0.0f;
        out[4 * x + 2] = 0.0f;
        out[4 * x + 3] = 1.0f;
      }
    }
  } else {
    throw std::logic_error(std::string(what) + ": unsupported readback format");
  }
  return img;
}

// Renderer::readLinear, readAov(Diffuse/Specular): NaN/Inf -> 0, RGB × 2^exposure.
void sanitizeAndExpose(Image& img, const Look& look) {
  const float scale = std::exp2(look.f(P::post_exposure));
  for (size_t i = 0; i < img.pixels.size(); ++i) {
    float& x = img.pixels[i];
    if (!std::isfinite(x)) x = 0.0f;
    if (i % 4 != 3) x *= scale;
  }
}

// Renderer::readDisplay: RGBA8 / 255, rows flipped.
Image displayFromRawImpl(const std::vector<unsigned char>& raw, int w, int h) {
  Image img(w, h, 4, Image::Uninitialized{});  // every value is written below
  checked(raw, img.pixels.size(), "display");
  const size_t row = size_t(w) * 4;
  for (int y = 0; y < h; ++y) {  // flipped as it is converted
    const unsigned char* in = raw.data() + size_t(y) * row;
    float* out = img.pixels.data() + size_t(h - 1 - y) * row;
    for (size_t i = 0; i < row; ++i) out[i] = in[i] / 255.0f;
  }
  return img;
}

// Renderer::readAov(Normal / MaterialId) from the normalMaterial target.
Image normalMaterialFromRaw(const std::vector<unsigned char>& raw, const ReadbackSource& src, bool material) {
  Image img = floatRgbaFromRaw(raw, src, "normal/material");
  for (size_t p = 0; p < img.pixels.size(); p += 4) {
    const bool covered = img.pixels[p + 3] > 0.5f;
    if (material) {
      img.pixels[p] = img.pixels[p + 3];
      img.pixels[p + 1] = img.pixels[p + 2] = 0.0f;
    }
    img.pixels[p + 3] = covered ? 1.0f : 0.0f;
  }
  return img;
}

// Renderer::readAov(Depth): window depth -> eye-space distance, background 0 with alpha 0.
Image depthFromRaw(const std::vector<unsigned char>& raw, int w, int h, const Look& look) {
  std::vector<float> z(size_t(w) * h);
  checked(raw, z.size() * sizeof(float), "depth");
  std::memcpy(z.data(), raw.data(), raw.size());
  Image img(w, h, 4);
  const Camera cam = Camera::fromLook(look);
  const double n = cam.nearPlane, f = cam.farPlane;
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) {
      const float d = z[size_t(h - 1 - y) * w + x];
      float* px = img.at(x, y);
      if (d >= 1.0f) continue;
      px[0] = viewDistanceFromWindowDepth(d, n, f);
      px[3] = 1.0f;
    }
  return img;
}


}  // namespace

float viewDistanceFromWindowDepth(float d, double n, double f) {
  const double ndc = 2.0 * d - 1.0;
  return float(2.0 * n * f / (f + n - ndc * (f - n)));
}

ReadbackSource floatReadbackSource(const Texture2D& tex) {
  ReadbackSource s;
  s.texture = tex.id();
  s.width = tex.width();
  s.height = tex.height();
  if (tex.format() == GL_RGBA16F) { s.format = GL_RGBA; s.type = GL_HALF_FLOAT; s.bytesPerPixel = 8; }
  else if (tex.format() == GL_R16F) { s.format = GL_RED; s.type = GL_HALF_FLOAT; s.bytesPerPixel = 2; }
  else { s.format = GL_RGBA; s.type = GL_FLOAT; s.bytesPerPixel = 16; }
  return s;
}

ReadbackSource displayReadbackSource(const FrameTargets& t) {
  return {t.display.id(), GL_RGBA, GL_UNSIGNED_BYTE, t.display.width(), t.display.height(), 4};  // (its own size: a set being allocated has none)
}

ReadbackSource aovReadbackSource(Aov aov, const FrameTargets& t) {
  switch (aov) {
    case Aov::Diffuse: return floatReadbackSource(t.diffuse);
    case Aov::Specular: return floatReadbackSource(t.specular);
    case Aov::Normal:
    case Aov::MaterialId: return floatReadbackSource(t.normalMaterial);
    case Aov::Ao: return floatReadbackSource(t.ao);
    case Aov::Depth: return {t.depth.id(), GL_DEPTH_COMPONENT, GL_FLOAT, t.width, t.height, 4};
  }
  throw std::logic_error("aovReadbackSource: unknown AOV");
}

std::vector<unsigned char> readTextureBytes(const ReadbackSource& src) {
  std::vector<unsigned char> raw(src.bytes());
  glPixelStorei(GL_PACK_ALIGNMENT, 1);
  glGetTextureImage(src.texture, 0, src.format, src.type, GLsizei(raw.size()), raw.data());
  return raw;
}

Image linearFromRaw(const std::vector<unsigned char>& raw, const ReadbackSource& src, const Look& look) {
  Image img = floatRgbaFromRaw(raw, src, "linear");
  sanitizeAndExpose(img, look);
  return img;
}

Image displayFromRaw(const std::vector<unsigned char>& raw, int w, int h) { return displayFromRawImpl(raw, w, h); }

Image aovFromRaw(Aov aov, const std::vector<unsigned char>& raw, const ReadbackSource& src, const Look& look) {
  switch (aov) {
    case Aov::Diffuse:
    case Aov::Specular: {
      Image img = floatRgbaFromRaw(raw, src, aovName(aov));
      sanitizeAndExpose(img, look);
      return img;
    }
    case Aov::Normal:
    case Aov::MaterialId: return normalMaterialFromRaw(raw, src, aov == Aov::MaterialId);
    case Aov::Ao: return floatRgbaFromRaw(raw, src, "ao");  // R16F: (ao, 0, 0, 1)
    case Aov::Depth: return depthFromRaw(raw, src.width, src.height, look);
  }
  throw std::logic_error("aovFromRaw: unknown AOV");
}

}  // namespace eyetooth
