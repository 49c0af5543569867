#include "render/core/exr_writer.h"

#include "render/core/atomic_file.h"
#include "render/core/exr_zip.h"
#include "render/core/image_read.h"

#include <OpenEXR/ImfChannelList.h>
#include <OpenEXR/ImfFrameBuffer.h>
#include <OpenEXR/ImfHeader.h>
#include <OpenEXR/ImfIO.h>
#include <OpenEXR/ImfOutputFile.h>
#include <OpenEXR/ImfStandardAttributes.h>
#include <OpenEXR/ImfStringAttribute.h>
#include <signal.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <memory>
#include <set>
#include <stdexcept>

namespace fs = std::filesystem;

namespace eyetooth {

std::string exrCompressionName(const std::string& compression) { return compression.substr(0, compression.find(':')); }

bool isExrCompression(const std::string& name) {
  static const char* kNames[] = {"none", "rle", "zip", "zips", "piz", "pxr24", "b44", "b44a", "dwaa", "dwab"};
  const std::string base = exrCompressionName(name);
  for (const char* n : kNames)
    if (base == n) return true;
  return false;
}

bool exrCompressionAltersChannel(const std::string& compression, const std::string& channel, ExrPixel type,
                                 bool smallIntegers) {
  const std::string base = exrCompressionName(compression);
  if (base == "pxr24") return type == ExrPixel::Float && !smallIntegers;
  if (base == "b44" || base == "b44a") return type == ExrPixel::Half;
  if (base == "dwaa" || base == "dwab") {
    const auto dot = channel.rfind('.');
    const std::string suffix = dot == std::string::npos ? channel : channel.substr(dot + 1);
    return suffix == "R" || suffix == "G" || suffix == "B" || suffix == "Y" || suffix == "BY" || suffix == "RY";
  }
  return false;
}

namespace {

Imf::Compression compressionFor(const std::string& base) {
  static const std::pair<const char*, Imf::Compression> kMap[] = {
      {"none", Imf::NO_COMPRESSION}, {"rle", Imf::RLE_COMPRESSION},     {"zip", Imf::ZIP_COMPRESSION},
      {"zips", Imf::ZIPS_COMPRESSION}, {"piz", Imf::PIZ_COMPRESSION},   {"pxr24", Imf::PXR24_COMPRESSION},
      {"b44", Imf::B44_COMPRESSION},   {"b44a", Imf::B44A_COMPRESSION}, {"dwaa", Imf::DWAA_COMPRESSION},
      {"dwab", Imf::DWAB_COMPRESSION}};
  for (auto& [n, c] : kMap)
    if (base == n) return c;
  return Imf::ZIP_COMPRESSION;
}

Imath::M44f toImath(const glm::mat4& m) {
  // GLM stores column vectors column by column; Imath multiplies row vectors (p * M), so the
  // same 16 floats in the same order are the same transform.
  Imath::M44f r;
  std::memcpy(&r[0][0], &m[0][0], sizeof(float) * 16);
  return r;
}

}  // namespace

void writeExrChannels(const std::string& path, int w, int h, const std::vector<ExrChannel>& channels,
                      const ExrWriteOptions& options) {
  if (auto e = checkWritableImagePath(path); !e.empty()) throw std::runtime_error(e);
  if (imageFileKindFor(path) != ImageFileKind::Exr) throw std::runtime_error("'" + path + "': not an .exr name");
  if (!isExrCompression(options.compression))
    throw std::runtime_error("'" + path + "': unknown EXR compression '" + options.compression + "'");
  if (w < 1 || h < 1) throw std::runtime_error("'" + path + "': empty image");
  if (channels.empty()) throw std::runtime_error("'" + path + "': no channels to write");

  // The header holds exactly what is asked (not OpenImageIO's writer, which stamps capDate with
  // the clock), so the same frame gives the same bytes.
  Imf::Header header(w, h);
  const std::string base = exrCompressionName(options.compression);
  header.compression() = compressionFor(base);
  if (const auto colon = options.compression.find(':'); colon != std::string::npos) {
    const std::string level = options.compression.substr(colon + 1);
    char* end = nullptr;
    const double v = std::strtod(level.c_str(), &end);
    if (level.empty() || *end != '\0' || !std::isfinite(v) || v < 0 || v > 1e6)
      throw std::runtime_error("'" + path + "': compression level '" + level + "' is not a number");
    if (base == "dwaa" || base == "dwab") header.dwaCompressionLevel() = float(v);
    else if (base == "zip" || base == "zips") header.zipCompressionLevel() = std::clamp(int(v), 0, 9);
  }
  // Linear Rec.709 / sRGB primaries, D65 white: the renderer's working space.
  Imf::addChromaticities(header, Imf::Chromaticities());
  if (options.worldToCamera) Imf::addWorldToCamera(header, toImath(*options.worldToCamera));
  if (options.worldToNDC) Imf::addWorldToNDC(header, toImath(*options.worldToNDC));
  for (auto& [k, v] : options.attributes) header.insert(k, Imf::StringAttribute(v));
  for (const ExrChannel& c : channels) {
    if (c.name.empty() || header.channels().findChannel(c.name))
      throw std::runtime_error("'" + path + "': channel '" + c.name + "' is " + (c.name.empty() ? "unnamed" : "given twice"));
    if (!c.base) throw std::runtime_error("'" + path + "': channel '" + c.name + "' has no pixels");
    header.channels().insert(c.name, Imf::Channel(c.file == ExrPixel::Float ? Imf::FLOAT : Imf::HALF));
  }
  // The file stores its channels sorted by name: the memory in that order.
  std::vector<const ExrChannel*> inFileOrder;
  for (auto it = header.channels().begin(); it != header.channels().end(); ++it)
    for (const ExrChannel& c : channels)
      if (c.name == it.name()) inFileOrder.push_back(&c);

  std::vector<char> bytes;
  try {
    if (exrOwnEncoderLines(header.compression()) > 0) {
      bytes = encodeScanlineExr(header, inFileOrder, header.zipCompressionLevel());
    } else {
      // OpenEXR's own encoders (piz, dwaa, ...) from planes in the file's types, top row first.
      std::vector<std::vector<unsigned char>> planes(inFileOrder.size());
      Imf::FrameBuffer fb;
      for (size_t k = 0; k < inFileOrder.size(); ++k) {
        const ExrChannel& c = *inFileOrder[k];
        const size_t size = c.file == ExrPixel::Float ? 4 : 2;
        const char* base = static_cast<const char*>(c.base);
        // A plane already in the file's type, top row first, is used as it is.
        if (c.memory != c.file || c.xStride != std::ptrdiff_t(size) || c.yStride != std::ptrdiff_t(size) * w) {
          gatherExrBlock({&c}, w, 0, h, planes[k]);
          base = reinterpret_cast<const char*>(planes[k].data());
        }
        fb.insert(c.name, Imf::Slice(c.file == ExrPixel::Float ? Imf::FLOAT : Imf::HALF, const_cast<char*>(base), size,
                                     size * size_t(w)));
      }
      ExrMemoryStream stream;
      Imf::OutputFile file(stream, header, /*numThreads*/ 0);
      file.setFrameBuffer(fb);
      file.writePixels(h);
      bytes = std::move(stream.bytes);
    }
  } catch (const std::exception& e) {
    throw std::runtime_error("'" + path + "': write failed: " + e.what());
  }
  writeFileAtomically(path, bytes.data(), bytes.size());
}

void writeExrLayers(const std::string& path, const std::vector<ExrLayer>& layers, const ExrWriteOptions& options) {
  if (layers.empty() || !layers[0].image) throw std::runtime_error("'" + path + "': no layers to write");
  const int w = layers[0].image->width, h = layers[0].image->height;
  if (w < 1 || h < 1) throw std::runtime_error("'" + path + "': empty image");
  // One plane per channel in the file's own type, its values made safe: the channels then go
  // to the file as they are.
  const size_t n = size_t(w) * h;
  // Uninitialized (new T[n], not vector(n)): every value is written below, and zero-filling
  // ~15 planes of a 1280x720 frame was a tenth of a turntable's CPU time (perf: memset).
  std::vector<std::unique_ptr<float[]>> floats;
  std::vector<std::unique_ptr<Imath::half[]>> halves;
  std::vector<ExrChannel> channels;
  for (const ExrLayer& l : layers) {
    if (!l.image || l.image->width != w || l.image->height != h || l.channels.size() != l.source.size())
      throw std::runtime_error("'" + path + "': layer '" + l.name + "' does not match the image size or channels");
    for (size_t c = 0; c < l.channels.size(); ++c) {
      if (l.source[c] < 0 || l.source[c] >= l.image->channels)
        throw std::runtime_error("'" + path + "': layer '" + l.name + "' reads a missing channel");
      const int src = l.source[c], stride = l.image->channels;
      auto value = [&](size_t p) {
        float x = l.image->pixels[p * size_t(stride) + size_t(src)];
        if (std::isnan(x) || (!std::isfinite(x) && !(l.allowInfinity && x > 0))) x = 0.0f;  // never NaN, -inf
        return l.isFloat ? x : std::clamp(x, -65504.0f, 65504.0f);
      };
      ExrChannel ch;
      ch.name = l.name.empty() ? l.channels[c] : l.name + "." + l.channels[c];
      ch.file = ch.memory = l.isFloat ? ExrPixel::Float : ExrPixel::Half;
      if (l.isFloat) {
        float* plane = floats.emplace_back(new float[n]).get();
        for (size_t p = 0; p < n; ++p) plane[p] = value(p);
        ch.base = plane;
        ch.xStride = sizeof(float);
      } else {
        Imath::half* plane = halves.emplace_back(new Imath::half[n]).get();
        for (size_t p = 0; p < n; ++p) plane[p] = Imath::half(value(p));
        ch.base = plane;
        ch.xStride = sizeof(Imath::half);
      }
      ch.yStride = ch.xStride * w;
      channels.push_back(std::move(ch));
    }
  }
  writeExrChannels(path, w, h, channels, options);
}

std::string validateImageFile(const std::string& path, int w, int h, const std::vector<std::string>& channels,
                              ImageFileInfo* info) {
  if (!regularFileError(path).empty()) return "not a file";
  const char* format = imageio::readerFor(imageFileKindFor(path));
  if (!format) return "unknown image extension";
  std::unique_ptr<imageio::Input> in;
  if (!imageio::open(format, path, nullptr, 0, in).empty()) return "unreadable header";
  const imageio::Header& spec = in->header();
  if (info) {
    info->width = spec.width;
    info->height = spec.height;
    info->channels = spec.channels;
  }
  if (spec.width != w || spec.height != h)
    return "size " + std::to_string(spec.width) + "x" + std::to_string(spec.height) + ", expected " +
           std::to_string(w) + "x" + std::to_string(h);
  for (const std::string& c : channels)
    if (std::find(spec.channels.begin(), spec.channels.end(), c) == spec.channels.end())
      return "channel '" + c + "' missing";
  // A header can be intact while scanlines are missing. EXR: blocks are written in increasing
  // y, so a cut-off file lacks the last one; reading the first and last scanline finds it
  // without decoding the whole frame. Other formats decode sequentially: read everything.
  const bool exr = std::string(format) == "openexr";
  std::vector<int> all(spec.channels.size());
  for (size_t c = 0; c < all.size(); ++c) all[c] = int(c);
  std::vector<float> px(size_t(spec.width) * (exr ? 1 : spec.height) * all.size());
  const bool ok = exr ? in->read(0, 1, all, px.data()).empty() && in->read(h - 1, h, all, px.data()).empty()
                      : in->read(0, h, all, px.data()).empty();
  if (!ok) return "truncated or corrupt pixels";
  return "";
}

int removeStaleTemporaries(const std::string& dir, const std::set<std::string>& finalNames) {
  int removed = 0;
  std::error_code ec;
  for (fs::directory_iterator it(dir.empty() ? "." : dir, ec), end; !ec && it != end; it.increment(ec)) {
    long pid = 0;
    if (!isAtomicTemporaryOf(it->path().filename().string(), finalNames, pid)) continue;
    const pid_t p = pid_t(pid);
    if (p == getpid() || ::kill(p, 0) == 0 || errno == EPERM) continue;  // a live writer owns it
    std::error_code rc;
    if (fs::remove(it->path(), rc)) ++removed;
  }
  return removed;
}

}  // namespace eyetooth
