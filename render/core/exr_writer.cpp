#include "render/core/exr_writer.h"

#include "render/core/atomic_file.h"

#include <OpenImageIO/filesystem.h>
#include <OpenImageIO/imageio.h>
#include <signal.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <filesystem>
#include <set>
#include <stdexcept>

namespace fs = std::filesystem;
OIIO_NAMESPACE_USING

namespace eyetooth {

bool isExrCompression(const std::string& name) {
  static const char* kNames[] = {"none", "rle", "zip", "zips", "piz", "pxr24", "b44", "b44a", "dwaa", "dwab"};
  const std::string base = name.substr(0, name.find(':'));
  for (const char* n : kNames)
    if (base == n) return true;
  return false;
}

void writeExrLayers(const std::string& path, const std::vector<ExrLayer>& layers, const ExrWriteOptions& options) {
  if (layers.empty() || !layers[0].image) throw std::runtime_error("'" + path + "': no layers to write");
  if (auto e = checkWritableImagePath(path); !e.empty()) throw std::runtime_error(e);
  if (imageFileKindFor(path) != ImageFileKind::Exr) throw std::runtime_error("'" + path + "': not an .exr name");
  if (!isExrCompression(options.compression))
    throw std::runtime_error("'" + path + "': unknown EXR compression '" + options.compression + "'");
  const int w = layers[0].image->width, h = layers[0].image->height;

  std::vector<std::string> names;
  std::vector<TypeDesc> formats;
  int alpha = -1, z = -1;
  for (const ExrLayer& l : layers) {
    if (!l.image || l.image->width != w || l.image->height != h || l.channels.size() != l.source.size())
      throw std::runtime_error("'" + path + "': layer '" + l.name + "' does not match the image size or channels");
    for (size_t c = 0; c < l.channels.size(); ++c) {
      if (l.source[c] < 0 || l.source[c] >= l.image->channels)
        throw std::runtime_error("'" + path + "': layer '" + l.name + "' reads a missing channel");
      const std::string n = l.name.empty() ? l.channels[c] : l.name + "." + l.channels[c];
      if (n == "A") alpha = int(names.size());
      if (n == "Z") z = int(names.size());
      names.push_back(n);
      formats.push_back(l.isFloat ? TypeDesc::FLOAT : TypeDesc::HALF);
    }
  }
  const int nc = int(names.size());
  ImageSpec spec(w, h, nc, TypeDesc::HALF);
  spec.channelnames = names;
  spec.channelformats = formats;
  spec.alpha_channel = alpha;
  spec.z_channel = z;
  spec.attribute("compression", options.compression);
  spec.attribute("oiio:ColorSpace", "Linear");
  // OpenImageIO stamps the current time unless DateTime is set; "" leaves it out, so the
  // same frame gives the same bytes (callers may pass a DateTime attribute of their own).
  spec.attribute("DateTime", "");
  for (auto& [k, v] : options.attributes) spec.attribute(k, v);

  // Interleave every channel as float; OIIO converts to the per-channel formats.
  std::vector<float> data(size_t(w) * h * nc);
  int base = 0;
  for (const ExrLayer& l : layers) {
    const int lc = int(l.channels.size());
    const bool isHalf = !l.isFloat;
    for (size_t p = 0; p < size_t(w) * h; ++p)
      for (int c = 0; c < lc; ++c) {
        float x = l.image->pixels[p * l.image->channels + l.source[c]];
        if (!std::isfinite(x)) x = 0.0f;  // never write NaN/Inf
        if (isHalf) x = std::clamp(x, -65504.0f, 65504.0f);
        data[p * nc + base + c] = x;
      }
    base += lc;
  }

  // Encoded in memory, then written by the one atomic-write helper (render/core/atomic_file.h).
  std::vector<unsigned char> bytes;
  Filesystem::IOVecOutput proxy(bytes);
  auto out = ImageOutput::create("exr");
  if (!out) throw std::runtime_error("'" + path + "': cannot create EXR writer: " + OIIO::geterror());
  if (!out->set_ioproxy(&proxy)) throw std::runtime_error("'" + path + "': the EXR writer cannot write to memory");
  if (!(out->open(path, spec) && out->write_image(TypeDesc::FLOAT, data.data()) && out->close()))
    throw std::runtime_error("'" + path + "': write failed: " + out->geterror());
  writeFileAtomically(path, bytes.data(), bytes.size());
}

std::string validateImageFile(const std::string& path, int w, int h, const std::vector<std::string>& channels,
                              ImageFileInfo* info) {
  std::error_code ec;
  if (!fs::is_regular_file(path, ec)) return "not a file";
  auto in = ImageInput::open(path);
  if (!in) {
    OIIO::geterror();  // clear the thread's error so it does not leak into a later message
    return "unreadable header";
  }
  const ImageSpec& spec = in->spec();
  if (info) {
    info->width = spec.width;
    info->height = spec.height;
    info->channels = spec.channelnames;
  }
  if (spec.width != w || spec.height != h)
    return "size " + std::to_string(spec.width) + "x" + std::to_string(spec.height) + ", expected " +
           std::to_string(w) + "x" + std::to_string(h);
  for (const std::string& c : channels)
    if (std::find(spec.channelnames.begin(), spec.channelnames.end(), c) == spec.channelnames.end())
      return "channel '" + c + "' missing";
  // A header can be intact while scanlines are missing. EXR: blocks are written in increasing
  // y, so a cut-off file lacks the last one; reading the first and last scanline finds it
  // without decoding the whole frame. Other formats decode sequentially: read everything.
  const bool exr = std::string(in->format_name()) == "openexr";
  std::vector<float> px(size_t(spec.width) * (exr ? 1 : spec.height) * spec.nchannels);
  const bool ok = exr ? in->read_scanline(spec.y, 0, TypeDesc::FLOAT, px.data()) &&
                            in->read_scanline(spec.y + spec.height - 1, 0, TypeDesc::FLOAT, px.data())
                      : in->read_image(0, 0, 0, spec.nchannels, TypeDesc::FLOAT, px.data());
  if (!ok) {
    in->geterror();
    return "truncated or corrupt pixels";
  }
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
