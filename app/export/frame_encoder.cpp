#include "app/export/frame_encoder.h"

#include <OpenImageIO/imagebuf.h>
#include <OpenImageIO/imagebufalgo.h>
#include <Imath/half.h>

#include <cmath>
#include <cstring>
#include <stdexcept>

#include "render/camera.h"
#include "render/exr_writer.h"
#include "render/shading.h"

OIIO_NAMESPACE_USING

namespace eyetooth {

AovLayout aovLayout(Aov a) {
  switch (a) {
    case Aov::Diffuse:
    case Aov::Specular: return {{"R", "G", "B"}, {0, 1, 2}, false, false};
    case Aov::Ao: return {{"Y"}, {0}, false, false};
    case Aov::Normal: return {{"X", "Y", "Z"}, {0, 1, 2}, true, true};
    case Aov::Depth: return {{"Z"}, {0}, true, true};
    case Aov::MaterialId: return {{"R"}, {0}, true, true};
    default: return {{"R", "G", "B"}, {0, 1, 2}, false, false};  // an AOV added after this table
  }
}

std::vector<std::string> exrChannelNames(const std::vector<Aov>& aovs) {
  std::vector<std::string> n = {"R", "G", "B", "A"};
  for (Aov a : aovs)
    for (auto& c : aovLayout(a).channels) n.push_back(std::string(aovName(a)) + "." + c);
  return n;
}

namespace {

// GL rows start at the bottom; Image rows start at the top.
void flipRows(Image& img) {
  const size_t row = size_t(img.width) * img.channels;
  for (int y = 0; y < img.height / 2; ++y)
    std::swap_ranges(img.pixels.begin() + y * row, img.pixels.begin() + (y + 1) * row,
                     img.pixels.begin() + (img.height - 1 - y) * row);
}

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
  Image img(w, h, 4);
  checked(raw, src.bytes(), what);
  const size_t n = size_t(w) * h;
  if (src.type == GL_FLOAT && src.format == GL_RGBA) {
    std::memcpy(img.pixels.data(), raw.data(), raw.size());
  } else if (src.type == GL_HALF_FLOAT && (src.format == GL_RGBA || src.format == GL_RED)) {
    const int c = src.format == GL_RGBA ? 4 : 1;
    const auto* bits = reinterpret_cast<const uint16_t*>(raw.data());
    for (size_t p = 0; p < n; ++p)
      for (int k = 0; k < 4; ++k) {
        Imath::half v;
        if (k < c) v.setBits(bits[p * c + k]);
        img.pixels[p * 4 + k] = k < c ? float(v) : (k == 3 ? 1.0f : 0.0f);
      }
  } else {
    throw std::logic_error(std::string(what) + ": unsupported readback format");
  }
  flipRows(img);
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
Image displayFromRaw(const std::vector<unsigned char>& raw, int w, int h) {
  Image img(w, h, 4);
  checked(raw, img.pixels.size(), "display");
  for (size_t i = 0; i < raw.size(); ++i) img.pixels[i] = raw[i] / 255.0f;
  flipRows(img);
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
      const double ndc = 2.0 * d - 1.0;
      px[0] = float(2.0 * n * f / (f + n - ndc * (f - n)));
      px[3] = 1.0f;
    }
  return img;
}

void convertRaw(FrameJob& job) {
  const int w = job.renderWidth, h = job.renderHeight;
  for (const RawItem& it : job.plan.items) {
    const std::vector<unsigned char>& raw = job.raw.at(size_t(it.buffer));
    const ReadbackSource& src = job.plan.sources.at(size_t(it.buffer));
    if (it.kind == RawKind::Linear) {
      job.linear = floatRgbaFromRaw(raw, src, "linear");
      sanitizeAndExpose(job.linear, job.look);
    } else if (it.kind == RawKind::Display) {
      job.display = displayFromRaw(raw, w, h);
    } else {
      Image img;
      switch (it.aov) {
        case Aov::Diffuse:
        case Aov::Specular:
          img = floatRgbaFromRaw(raw, src, aovName(it.aov));
          sanitizeAndExpose(img, job.look);
          break;
        case Aov::Normal:
        case Aov::MaterialId: img = normalMaterialFromRaw(raw, src, it.aov == Aov::MaterialId); break;
        case Aov::Ao: img = floatRgbaFromRaw(raw, src, "ao"); break;  // R16F: (ao, 0, 0, 1)
        case Aov::Depth: img = depthFromRaw(raw, w, h, job.look); break;
        default: throw std::logic_error("convertRaw: AOV without a readback plan");
      }
      job.aovs.emplace_back(it.aov, std::move(img));
    }
  }
  job.raw.clear();
}

const Image* findAov(const FrameJob& job, Aov a) {
  for (auto& [k, img] : job.aovs)
    if (k == a) return &img;
  return nullptr;
}

double srgbDecode(double v) { return v <= 0.04045 ? v / 12.92 : std::pow((v + 0.055) / 1.055, 2.4); }

}  // namespace

ReadbackPlan planReadback(const FrameTargets& t, bool linear, bool display, const std::vector<Aov>& aovs) {
  ReadbackPlan plan;
  auto add = [&](const Texture2D& tex, GLenum format, GLenum type, int bpp) {
    for (size_t i = 0; i < plan.sources.size(); ++i)
      if (plan.sources[i].texture == tex.id() && plan.sources[i].format == format) return int(i);
    plan.sources.push_back({tex.id(), format, type, t.width, t.height, bpp});
    return int(plan.sources.size() - 1);
  };
  // Float targets: copy half-float storage as it is (see floatRgbaFromRaw).
  auto addFloat = [&](const Texture2D& tex) {
    if (tex.format() == GL_RGBA16F) return add(tex, GL_RGBA, GL_HALF_FLOAT, 8);
    if (tex.format() == GL_R16F) return add(tex, GL_RED, GL_HALF_FLOAT, 2);
    return add(tex, GL_RGBA, GL_FLOAT, 16);
  };
  if (linear) plan.items.push_back({RawKind::Linear, Aov::Depth, addFloat(t.composited)});
  if (display) plan.items.push_back({RawKind::Display, Aov::Depth, add(t.display, GL_RGBA, GL_UNSIGNED_BYTE, 4)});
  for (Aov a : aovs) {
    int b = -1;
    switch (a) {
      case Aov::Diffuse: b = addFloat(t.diffuse); break;
      case Aov::Specular: b = addFloat(t.specular); break;
      case Aov::Normal:
      case Aov::MaterialId: b = addFloat(t.normalMaterial); break;
      case Aov::Ao: b = addFloat(t.ao); break;
      case Aov::Depth: b = add(t.depth, GL_DEPTH_COMPONENT, GL_FLOAT, 4); break;
      default: break;
    }
    if (b < 0) plan.syncAovs.push_back(a);
    else plan.items.push_back({RawKind::Aov, a, b});
  }
  return plan;
}

Image downsampleColour(const Image& src, int w, int h) {
  if (src.width == w && src.height == h) return src;
  const ImageSpec inSpec(src.width, src.height, src.channels, TypeDesc::FLOAT);
  ImageBuf in(inSpec, const_cast<float*>(src.pixels.data()));  // wraps, never written
  Image out(w, h, src.channels);
  ImageBuf dst(ImageSpec(w, h, src.channels, TypeDesc::FLOAT), out.pixels.data());
  // Filter width in output pixels (OIIO's convention); 3 is Blackman-Harris's default support.
  // nthreads 1: a writer thread already runs beside the renderer and the other writers.
  if (!ImageBufAlgo::resize(dst, in, "blackman-harris", 3.0f, ROI(), 1))
    throw std::runtime_error("supersample filter failed: " + dst.geterror());
  return out;
}

Image downsampleData(const Image& src, int s) {
  if (s == 1) return src;
  Image out(src.width / s, src.height / s, src.channels);
  for (int y = 0; y < out.height; ++y)
    for (int x = 0; x < out.width; ++x) {
      const float* p = src.at(x * s + s / 2, y * s + s / 2);
      std::copy(p, p + src.channels, out.at(x, y));
    }
  return out;
}

Image downsampleDisplay(const Image& src, int w, int h) {
  if (src.width == w && src.height == h) return src;
  Image lin = src;
  for (size_t i = 0; i < lin.pixels.size(); ++i)
    if (i % size_t(lin.channels) != 3) lin.pixels[i] = float(srgbDecode(lin.pixels[i]));
  Image out = downsampleColour(lin, w, h);
  for (size_t i = 0; i < out.pixels.size(); ++i) {
    float& v = out.pixels[i];
    v = i % size_t(out.channels) != 3 ? float(shading::srgbEncode(v)) : std::clamp(v, 0.0f, 1.0f);
  }
  return out;
}

EncodedFrame encodeFrame(FrameJob& job, const EncodeSettings& es) {
  const auto t0 = std::chrono::steady_clock::now();
  convertRaw(job);
  const int w = es.width, h = es.height, s = es.supersample;
  Image linear = job.needLinear ? downsampleColour(job.linear, w, h) : Image();
  std::vector<std::pair<Aov, Image>> aovs;
  for (Aov a : job.aovOrder) {
    const Image* img = findAov(job, a);
    if (!img) throw std::runtime_error(std::string("frame ") + std::to_string(job.frame) + ": AOV '" + aovName(a) +
                                       "' was not read back");
    aovs.emplace_back(a, aovLayout(a).isData ? downsampleData(*img, s) : downsampleColour(*img, w, h));
  }
  Image display;
  if (job.needDisplay) {
    display = downsampleDisplay(job.display, w, h);
    if (es.transparent) {  // the tone map writes alpha 1: take coverage from the linear image
      for (int y = 0; y < h; ++y)
        for (int x = 0; x < w; ++x) display.at(x, y)[3] = std::clamp(linear.at(x, y)[3], 0.0f, 1.0f);
    } else {  // opaque 8-bit files: RGB only
      Image rgb(w, h, 3);
      for (size_t p = 0; p < size_t(w) * h; ++p)
        for (int c = 0; c < 3; ++c) rgb.pixels[p * 3 + c] = display.pixels[p * 4 + c];
      display = std::move(rgb);
    }
  }
  job.linear = {};
  job.display = {};
  job.aovs.clear();

  EncodedFrame done;
  done.frame = job.frame;
  for (const FramePattern& pattern : es.outputs) {
    const std::string path = pattern.expand(job.frame);
    const ImageFileKind kind = imageFileKindFor(path);
    if (kind == ImageFileKind::Exr) {
      std::vector<ExrLayer> layers;
      layers.push_back({"", &linear, {"R", "G", "B", "A"}, {0, 1, 2, 3}, false});
      for (auto& [a, img] : aovs) {
        const AovLayout l = aovLayout(a);
        layers.push_back({aovName(a), &img, l.channels, l.source, l.isFloat});
      }
      ExrWriteOptions o;
      o.compression = es.compression;
      o.attributes = {{"Software", es.software}, {"eyetooth:frame", std::to_string(job.frame)}};
      writeExrLayers(path, layers, o);
    } else {
      writeImage(path, display);
    }
    done.files.push_back(path);
  }
  done.encodeMs = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
  return done;
}

}  // namespace eyetooth
