#include "app/export/frame_encoder.h"

#include "render/gl/readback_convert.h"


#include <Imath/half.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <limits>
#include <stdexcept>

#include "render/core/camera.h"
#include "render/core/cryptomatte.h"
#include "render/core/shading_models.h"
#include "render/core/atomic_file.h"
#include "render/core/exr_writer.h"
#include "render/core/png_codec.h"
#include "render/core/image_filter.h"
#include "render/core/shading.h"


#ifndef EYETOOTH_VERSION
#define EYETOOTH_VERSION "0.0.0"
#endif

namespace eyetooth {

AovLayout aovLayout(Aov a) {
  switch (a) {
    case Aov::Diffuse:
    case Aov::Specular: return {{"R", "G", "B"}, {0, 1, 2}, false, false};
    case Aov::Ao: return {{"Y"}, {0}, false, false};
    case Aov::Normal: return {{"X", "Y", "Z"}, {0, 1, 2}, false, true};
    case Aov::Depth: return {{"Z"}, {0}, true, true};
    case Aov::MaterialId: return {{"R"}, {0}, true, true, true};
    default: return {{"R", "G", "B"}, {0, 1, 2}, false, false};  // an AOV added after this table
  }
}

const std::vector<Aov>& allAovs() {
  static const std::vector<Aov> kAll = {Aov::Diffuse, Aov::Specular, Aov::Ao, Aov::Normal, Aov::Depth, Aov::MaterialId};
  return kAll;
}

std::string parseAovList(const std::string& list, const std::vector<Aov>& available, std::vector<Aov>& out) {
  out.clear();
  if (list == "all") {
    out = available;
    return "";
  }
  if (list == "none") return "";
  std::vector<bool> want(available.size(), false);
  size_t start = 0;
  while (start <= list.size()) {
    const size_t comma = list.find(',', start);
    const std::string name = list.substr(start, comma == std::string::npos ? std::string::npos : comma - start);
    size_t k = 0;
    while (k < available.size() && name != aovName(available[k])) ++k;
    if (k == available.size()) {
      std::string names;
      for (Aov a : available) names += std::string(names.empty() ? "" : ", ") + aovName(a);
      return "--aovs: '" + name + "' is not an AOV of this frame (" + names + ", or all, none)";
    }
    want[k] = true;
    if (comma == std::string::npos) break;
    start = comma + 1;
  }
  for (size_t k = 0; k < available.size(); ++k)
    if (want[k]) out.push_back(available[k]);
  return "";
}

namespace {
constexpr int kCryptoRanks = 4;  // two RGBA layers: id, coverage, id, coverage
const char* kCryptoLayer = "CryptoMaterial";

std::string materialName(int id) {
  const ShadingModelInfo* m = shadingModelForMaterialId(id);
  return m ? m->name : "";
}
}  // namespace

namespace {

// CryptoMaterial00.R ... CryptoMaterial01.A: two layers of two ranks (id, coverage) each, float.
std::vector<std::string> cryptoChannelNames() {
  std::vector<std::string> n;
  for (int l = 0; l < kCryptoRanks / 2; ++l)
    for (const char* c : {"R", "G", "B", "A"}) n.push_back(std::string(kCryptoLayer) + "0" + std::to_string(l) + "." + c);
  return n;
}

}  // namespace

std::vector<std::string> exrChannelNames(const std::vector<Aov>& aovs, bool cryptomatte) {
  std::vector<std::string> n = {"R", "G", "B", "A"};
  for (Aov a : aovs)
    for (auto& c : aovLayout(a).channels) n.push_back(std::string(aovName(a)) + "." + c);
  if (cryptomatte)
    for (std::string& c : cryptoChannelNames()) n.push_back(std::move(c));
  return n;
}

std::vector<std::string> alteredDataChannels(const std::string& compression, const std::vector<Aov>& aovs,
                                             bool cryptomatte) {
  std::vector<std::string> out;
  for (Aov a : aovs) {
    const AovLayout l = aovLayout(a);
    if (!l.isData) continue;
    for (const std::string& c : l.channels) {
      const std::string name = std::string(aovName(a)) + "." + c;
      if (exrCompressionAltersChannel(compression, name, l.isFloat ? ExrPixel::Float : ExrPixel::Half, l.integers))
        out.push_back(name);
    }
  }
  if (cryptomatte)
    for (std::string& c : cryptoChannelNames())
      if (exrCompressionAltersChannel(compression, c, ExrPixel::Float)) out.push_back(std::move(c));
  return out;
}

namespace {

void convertRaw(FrameJob& job) {
  const int w = job.renderWidth, h = job.renderHeight;
  for (const RawItem& it : job.plan.items) {
    const std::vector<unsigned char>& raw = job.raw.at(size_t(it.buffer));
    const ReadbackSource& src = job.plan.sources.at(size_t(it.buffer));
    if (it.kind == RawKind::Linear) {
      job.linear = linearFromRaw(raw, src, job.look);
    } else if (it.kind == RawKind::Display) {
      job.display = displayFromRaw(raw, w, h);
    } else {
      job.aovs.emplace_back(it.aov, aovFromRaw(it.aov, raw, src, job.look));
    }
  }
}

Image* findAov(FrameJob& job, Aov a) {
  for (auto& [k, img] : job.aovs)
    if (k == a) return &img;
  return nullptr;
}


}  // namespace

ReadbackPlan planReadback(const FrameTargets& t, bool linear, bool display, const std::vector<Aov>& aovs) {
  ReadbackPlan plan;
  // The same sources as Renderer's synchronous reads (render/gl/readback_convert.h); one
  // buffer per texture and format, shared by the AOVs that read it (normal + material).
  auto add = [&](const ReadbackSource& src) {
    for (size_t i = 0; i < plan.sources.size(); ++i)
      if (plan.sources[i].texture == src.texture && plan.sources[i].format == src.format) return int(i);
    plan.sources.push_back(src);
    return int(plan.sources.size() - 1);
  };
  if (linear) plan.items.push_back({RawKind::Linear, Aov::Depth, add(floatReadbackSource(t.composited))});
  if (display) plan.items.push_back({RawKind::Display, Aov::Depth, add(displayReadbackSource(t))});
  for (Aov a : aovs) {
    int b = -1;
    try {
      b = add(aovReadbackSource(a, t));
    } catch (const std::logic_error&) {
      b = -1;
    }
    if (b < 0) plan.syncAovs.push_back(a);
    else plan.items.push_back({RawKind::Aov, a, b});
  }
  return plan;
}

void straightenDisplayAlpha(Image& display) {
  for (size_t p = 0; p < size_t(display.width) * display.height; ++p) {
    float* px = &display.pixels[p * 4];
    const float a = px[3];
    if (!(a > 0.0f)) px[0] = px[1] = px[2] = 0.0f;
    else if (a < 1.0f)
      for (int c = 0; c < 3; ++c) px[c] = float(shading::srgbEncode(shading::srgbDecode(px[c]) / a));
  }
}

Image downsampleColour(Image src, int w, int h) {
  if (src.width == w && src.height == h) return src;
  return resizeBlackmanHarris(src, w, h);
}

Image downsampleData(Image src, int s) {
  if (s == 1) return src;
  Image out(src.width / s, src.height / s, src.channels, Image::Uninitialized{});  // every pixel copied below
  for (int y = 0; y < out.height; ++y)
    for (int x = 0; x < out.width; ++x) {
      const float* p = src.at(x * s + s / 2, y * s + s / 2);
      std::copy(p, p + src.channels, out.at(x, y));
    }
  return out;
}

Image downsampleDisplay(Image src, int w, int h) {
  if (src.width == w && src.height == h) return src;
  Image lin = std::move(src);
  for (size_t i = 0; i < lin.pixels.size(); ++i)
    if (i % size_t(lin.channels) != 3) lin.pixels[i] = float(shading::srgbDecode(lin.pixels[i]));
  Image out = downsampleColour(std::move(lin), w, h);
  for (size_t i = 0; i < out.pixels.size(); ++i) {
    float& v = out.pixels[i];
    v = i % size_t(out.channels) != 3 ? float(shading::srgbEncode(v)) : std::clamp(v, 0.0f, 1.0f);
  }
  return out;
}

namespace {

// A frame's header: compression, Cryptomatte's manifest, Software, the frame's attributes, the
// camera's matrices.
ExrWriteOptions frameWriteOptions(const Look& look, int w, int h, const FrameExrOptions& options) {
  ExrWriteOptions o;
  o.compression = options.compression;
  if (options.cryptomatte) {
    std::vector<std::string> names;
    for (const ShadingModelInfo& m : shadingModels()) names.push_back(m.name);
    for (auto& kv : cryptomatteAttributes(kCryptoLayer, names)) o.attributes.push_back(kv);
  }
  o.attributes.push_back({"Software", options.software.empty() ? std::string("eyetooth ") + EYETOOTH_VERSION : options.software});
  for (auto& kv : options.attributes) o.attributes.push_back(kv);
  const Camera cam = Camera::fromLook(look);
  o.worldToCamera = cam.view();
  o.worldToNDC = cam.projection(float(w) / float(h)) * cam.view();
  return o;
}

}  // namespace

void writeFrameExr(const std::string& path, Image beauty, const std::vector<std::pair<Aov, Image>>& aovs,
                   const Look& look, const FrameExrOptions& options) {
  if (beauty.channels != 4) throw std::runtime_error("'" + path + "': the beauty image needs RGBA");
  // A premultiplied beauty: opaque wherever a background is drawn; transparent: nothing but
  // the scene's coverage (a glow spilling onto the background would be light without alpha).
  Image& rgba = beauty;
  for (size_t p = 0; p < size_t(rgba.width) * rgba.height; ++p) {
    float* px = &rgba.pixels[p * 4];
    if (!options.transparent) px[3] = 1.0f;
    else if (!(px[3] > 0.0f)) px[0] = px[1] = px[2] = px[3] = 0.0f;
  }
  std::vector<ExrLayer> layers;
  layers.push_back({"", &rgba, {"R", "G", "B", "A"}, {0, 1, 2, 3}, false});
  std::vector<Image> depths;  // +inf where nothing was hit (alpha 0), as compositors expect
  depths.reserve(aovs.size());
  for (auto& [a, img] : aovs) {
    const AovLayout l = aovLayout(a);
    if (img.width != rgba.width || img.height != rgba.height)
      throw std::runtime_error("'" + path + "': AOV '" + aovName(a) + "' does not match the beauty's size");
    if (a == Aov::Depth && img.channels == 4) {
      Image& z = depths.emplace_back(img.width, img.height, 1);
      for (size_t p = 0; p < z.pixels.size(); ++p)
        z.pixels[p] = img.pixels[p * 4 + 3] > 0.0f ? img.pixels[p * 4] : std::numeric_limits<float>::infinity();
      layers.push_back({aovName(a), &z, l.channels, {0}, l.isFloat, true});
    } else {
      layers.push_back({aovName(a), &img, l.channels, l.source, l.isFloat});
    }
  }
  Image crypto;
  if (options.cryptomatte) {
    const Image* samples = options.cryptoSamples;
    int ss = options.cryptoSupersample;
    if (!samples) {
      for (auto& [a, img] : aovs)
        if (a == Aov::MaterialId) samples = &img;
      ss = 1;
    }
    if (!samples) throw std::runtime_error("'" + path + "': Cryptomatte needs the material AOV");
    crypto = cryptomatteRanks(*samples, ss, kCryptoRanks, 3, materialName);
    if (crypto.width != rgba.width || crypto.height != rgba.height)
      throw std::runtime_error("'" + path + "': the Cryptomatte samples do not match the beauty's size");
    for (int l = 0; l < kCryptoRanks / 2; ++l)
      layers.push_back({std::string(kCryptoLayer) + "0" + std::to_string(l), &crypto, {"R", "G", "B", "A"},
                        {4 * l, 4 * l + 1, 4 * l + 2, 4 * l + 3}, true});
  }
  writeExrLayers(path, layers, frameWriteOptions(look, rgba.width, rgba.height, options));
}

namespace {

// Half bits -> the bits the Image path writes for them: non-finite values 0, × scale (in float),
// clamped to ±65504, rounded to half (sanitizeAndExpose, then writeExrLayers). 128 KB, made once
// per writer thread and exposure (a turntable's frames share one).
const std::vector<uint16_t>& halfMap(float scale) {
  thread_local float madeFor = std::numeric_limits<float>::quiet_NaN();
  thread_local std::vector<uint16_t> m(65536);
  if (scale == madeFor) return m;
  madeFor = scale;
  for (uint32_t b = 0; b < 65536; ++b) {
    Imath::half h;
    h.setBits(uint16_t(b));
    float x = float(h);
    if (!std::isfinite(x)) x = 0.0f;
    x *= scale;
    if (!std::isfinite(x)) x = 0.0f;
    m[b] = Imath::half(std::clamp(x, -65504.0f, 65504.0f)).bits();
  }
  return m;
}

// halfMap(1): the sanitizing alone, for the buffers without exposure.
const std::vector<uint16_t>& plainHalfMap() {
  static const std::vector<uint16_t> m = [] {
    std::vector<uint16_t> t(65536);
    for (uint32_t b = 0; b < 65536; ++b) {
      Imath::half h;
      h.setBits(uint16_t(b));
      t[b] = std::isfinite(float(h)) ? uint16_t(b) : 0;  // a finite half is already within ±65504
    }
    return t;
  }();
  return m;
}

bool isHalfSource(const ReadbackSource& s, GLenum format) { return s.type == GL_HALF_FLOAT && s.format == format; }

// Whether encodeRawFrame can write this frame: no filter, no Cryptomatte, every image in raw
// buffers of the formats the renderer's targets have, EXR and opaque PNG outputs only.
bool rawEncodable(const FrameJob& job, const EncodeSettings& es) {
  if (es.supersample != 1 || es.cryptomatte || !job.plan.syncAovs.empty() || !job.aovs.empty()) return false;
  if (job.raw.size() != job.plan.sources.size()) return false;
  for (const FramePattern& p : es.outputs) {
    const ImageFileKind kind = imageFileKindFor(p.expand(job.frame));
    if (kind != ImageFileKind::Exr && !(kind == ImageFileKind::Png && !es.transparent)) return false;
  }
  for (const RawItem& it : job.plan.items) {
    const ReadbackSource& src = job.plan.sources.at(size_t(it.buffer));
    if (src.width != job.renderWidth || src.height != job.renderHeight) return false;
    if (job.raw.at(size_t(it.buffer)).size() != src.bytes()) return false;
    bool ok = false;
    if (it.kind == RawKind::Linear) ok = isHalfSource(src, GL_RGBA);
    else if (it.kind == RawKind::Display) ok = src.type == GL_UNSIGNED_BYTE && src.format == GL_RGBA;
    else if (it.aov == Aov::Ao) ok = isHalfSource(src, GL_RED);
    else if (it.aov == Aov::Depth) ok = src.type == GL_FLOAT && src.format == GL_DEPTH_COMPONENT;
    else ok = isHalfSource(src, GL_RGBA);
    if (!ok) return false;
  }
  return true;
}

// The frame's files straight from the raw readback (GL's rows, bottom-up): each buffer made
// what the Image path writes in place (the same arithmetic, so the files are byte-identical:
// tests/cli/test_turntable.sh compares this path with --no-async), then handed to the EXR and
// PNG encoders as strided channels. No float image of the frame is made: at 1280x720 with
// every AOV that was ~110 ms a frame of conversions and fresh pages (docs/PERFORMANCE.md).
EncodedFrame encodeRawFrame(FrameJob& job, const EncodeSettings& es, std::chrono::steady_clock::time_point t0) {
  const int w = job.renderWidth, h = job.renderHeight;
  const std::vector<uint16_t>& exposed = halfMap(std::exp2(job.look.f(P::post_exposure)));
  const std::vector<uint16_t>& plain = plainHalfMap();
  auto top = [&](int buffer, size_t pixelBytes) {  // the image's top row: the last in memory
    return job.raw[size_t(buffer)].data() + size_t(h - 1) * size_t(w) * pixelBytes;
  };
  const std::ptrdiff_t up8 = -std::ptrdiff_t(w) * 8;
  std::vector<ExrChannel> channels;
  std::vector<bool> sanitized(job.raw.size(), false);
  auto halves = [&](int buffer) { return reinterpret_cast<uint16_t*>(job.raw[size_t(buffer)].data()); };
  const size_t n = size_t(w) * size_t(h);
  static const uint16_t kOne = Imath::half(1.0f).bits();
  int display = -1;
  for (const RawItem& it : job.plan.items) {
    if (it.kind == RawKind::Display) {
      display = it.buffer;
      continue;
    }
    uint16_t* px = halves(it.buffer);
    if (it.kind == RawKind::Linear) {  // readLinear + writeFrameExr's alpha
      for (size_t p = 0; p < n; ++p) {
        uint16_t* q = px + 4 * p;
        q[0] = exposed[q[0]], q[1] = exposed[q[1]], q[2] = exposed[q[2]], q[3] = plain[q[3]];
        // Transparent: nothing where the (sanitized) alpha is not above 0, i.e. its sign bit is
        // set or it is zero. Opaque: A is written as the constant 1 below.
        if (es.transparent && ((q[3] & 0x8000u) || q[3] == 0)) q[0] = q[1] = q[2] = q[3] = 0;
      }
      const unsigned char* t = top(it.buffer, 8);
      for (int c = 0; c < 3; ++c) channels.push_back({std::string(1, "RGB"[c]), ExrPixel::Half, ExrPixel::Half, t + 2 * c, 8, up8});
      if (es.transparent) channels.push_back({"A", ExrPixel::Half, ExrPixel::Half, t + 6, 8, up8});
      else channels.push_back({"A", ExrPixel::Half, ExrPixel::Half, &kOne, 0, 0});
      continue;
    }
    const AovLayout l = aovLayout(it.aov);
    const std::string layer = aovName(it.aov);
    const ExrPixel fileType = l.isFloat ? ExrPixel::Float : ExrPixel::Half;
    switch (it.aov) {
      case Aov::Diffuse:
      case Aov::Specular: {
        for (size_t p = 0; p < n * 4; ++p) px[p] = exposed[px[p]];
        const unsigned char* t = top(it.buffer, 8);
        for (size_t c = 0; c < l.channels.size(); ++c)
          channels.push_back({layer + "." + l.channels[c], fileType, ExrPixel::Half, t + 2 * l.source[c], 8, up8});
        break;
      }
      case Aov::Ao: {
        for (size_t p = 0; p < n; ++p) px[p] = plain[px[p]];
        channels.push_back({layer + "." + l.channels[0], fileType, ExrPixel::Half, top(it.buffer, 2), 2,
                            -std::ptrdiff_t(w) * 2});
        break;
      }
      case Aov::Normal:
      case Aov::MaterialId: {  // one buffer: the normal in RGB, the material id in A
        if (!sanitized[size_t(it.buffer)])
          for (size_t p = 0; p < n * 4; ++p) px[p] = plain[px[p]];
        sanitized[size_t(it.buffer)] = true;
        const unsigned char* t = top(it.buffer, 8);
        if (it.aov == Aov::Normal)
          for (size_t c = 0; c < l.channels.size(); ++c)
            channels.push_back({layer + "." + l.channels[c], fileType, ExrPixel::Half, t + 2 * l.source[c], 8, up8});
        else
          channels.push_back({layer + "." + l.channels[0], fileType, ExrPixel::Half, t + 6, 8, up8});
        break;
      }
      case Aov::Depth: {  // readAov(Depth) + writeFrameExr's +inf behind the scene, in place
        auto* z = reinterpret_cast<float*>(job.raw[size_t(it.buffer)].data());
        const Camera cam = Camera::fromLook(job.look);
        for (size_t p = 0; p < n; ++p) {
          float v = z[p] >= 1.0f ? std::numeric_limits<float>::infinity()
                                 : viewDistanceFromWindowDepth(z[p], cam.nearPlane, cam.farPlane);
          if (std::isnan(v) || v == -std::numeric_limits<float>::infinity()) v = 0.0f;
          z[p] = v;
        }
        channels.push_back({layer + "." + l.channels[0], ExrPixel::Float, ExrPixel::Float, top(it.buffer, 4), 4,
                            -std::ptrdiff_t(w) * 4});
        break;
      }
    }
  }

  EncodedFrame done;
  done.frame = job.frame;
  FrameExrOptions fo;
  fo.transparent = es.transparent;
  fo.compression = es.compression;
  fo.software = es.software;
  fo.attributes = {{"eyetooth:frame", std::to_string(job.frame)}};
  for (const FramePattern& pattern : es.outputs) {
    const std::string path = pattern.expand(job.frame);
    if (imageFileKindFor(path) == ImageFileKind::Exr) {
      writeExrChannels(path, w, h, channels, frameWriteOptions(job.look, w, h, fo));
    } else {  // an opaque PNG: the tone map's RGBA8, its alpha dropped
      if (display < 0) throw std::runtime_error("'" + path + "': the display image was not read back");
      if (auto e = checkWritableImagePath(path); !e.empty()) throw std::runtime_error(e);
      std::vector<const unsigned char*> rows(static_cast<size_t>(h));
      for (int y = 0; y < h; ++y) rows[size_t(y)] = job.raw[size_t(display)].data() + size_t(h - 1 - y) * size_t(w) * 4;
      std::vector<unsigned char> bytes;
      if (auto e = encodePng8(rows.data(), w, h, 4, 3, bytes); !e.empty()) throw std::runtime_error("'" + path + "': " + e);
      writeFileAtomically(path, bytes.data(), bytes.size());
    }
    done.files.push_back(path);
  }
  done.encodeMs = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
  return done;
}

}  // namespace

EncodedFrame encodeFrame(FrameJob& job, const EncodeSettings& es) {
  const auto t0 = std::chrono::steady_clock::now();
  if (rawEncodable(job, es)) return encodeRawFrame(job, es, t0);
  convertRaw(job);
  const int w = es.width, h = es.height, s = es.supersample;
  // The read-back images are moved through the filters: without supersampling nothing is copied.
  Image linear = job.needLinear ? downsampleColour(std::move(job.linear), w, h) : Image();
  Image cryptoSamples;  // the material ids at the rendered size: fractional coverage at edges
  if (es.cryptomatte)
    if (const Image* m = findAov(job, Aov::MaterialId)) cryptoSamples = *m;
  std::vector<std::pair<Aov, Image>> aovs;
  for (Aov a : job.aovOrder) {
    Image* img = findAov(job, a);
    if (!img) throw std::runtime_error(std::string("frame ") + std::to_string(job.frame) + ": AOV '" + aovName(a) +
                                       "' was not read back");
    aovs.emplace_back(a, aovLayout(a).isData ? downsampleData(std::move(*img), s) : downsampleColour(std::move(*img), w, h));
  }
  Image display;
  if (job.needDisplay) {
    display = downsampleDisplay(std::move(job.display), w, h);
    if (es.transparent) {  // the tone map writes alpha 1: take coverage from the linear image
      for (int y = 0; y < h; ++y)
        for (int x = 0; x < w; ++x) display.at(x, y)[3] = std::clamp(linear.at(x, y)[3], 0.0f, 1.0f);
      straightenDisplayAlpha(display);
    } else {  // opaque 8-bit files: RGB only
      display = rgbOf(display);
    }
  }
  job.linear = {};
  job.display = {};
  job.aovs.clear();

  EncodedFrame done;
  done.frame = job.frame;
  std::vector<std::pair<std::string, ImageFileKind>> outputs;  // each path and its kind, once
  size_t exrLeft = 0;  // the last EXR output takes the beauty without a copy
  for (const FramePattern& pattern : es.outputs) {
    std::string path = pattern.expand(job.frame);
    const ImageFileKind kind = imageFileKindFor(path);
    outputs.emplace_back(std::move(path), kind);
    exrLeft += kind == ImageFileKind::Exr;
  }
  for (const auto& [path, kind] : outputs) {
    if (kind == ImageFileKind::Exr) {
      FrameExrOptions o;
      o.transparent = es.transparent;
      o.compression = es.compression;
      o.software = es.software;
      o.attributes = {{"eyetooth:frame", std::to_string(job.frame)}};
      o.cryptomatte = es.cryptomatte;
      o.cryptoSamples = cryptoSamples.pixels.empty() ? nullptr : &cryptoSamples;
      o.cryptoSupersample = s;
      writeFrameExr(path, --exrLeft == 0 ? std::move(linear) : Image(linear), aovs, job.look, o);
    } else {
      writeImage(path, display);
    }
    done.files.push_back(path);
  }
  done.encodeMs = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
  return done;
}

}  // namespace eyetooth
