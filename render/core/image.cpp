#include "render/core/image.h"

#include "render/core/atomic_file.h"
#include "render/core/exr_writer.h"
#include "render/core/image_read.h"

#include <OpenImageIO/filesystem.h>
#include <OpenImageIO/imageio.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <stdexcept>

namespace fs = std::filesystem;
OIIO_NAMESPACE_USING

namespace eyetooth {

ImageFileKind imageFileKindFor(const std::string& path) {
  std::string ext = fs::path(path).extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(), ::tolower);
  if (ext == ".exr") return ImageFileKind::Exr;
  if (ext == ".png") return ImageFileKind::Png;
  if (ext == ".jpg" || ext == ".jpeg") return ImageFileKind::Jpeg;
  if (ext == ".hdr") return ImageFileKind::Hdr;
  return ImageFileKind::Unknown;
}

std::string checkWritableImagePath(const std::string& path) {
  if (path.empty()) return "output path is empty";
  if (imageFileKindFor(path) == ImageFileKind::Unknown || imageFileKindFor(path) == ImageFileKind::Hdr)
    return "'" + path + "': unknown image extension (use .exr, .png or .jpg)";
  fs::path dir = fs::path(path).parent_path();
  if (dir.empty()) dir = ".";
  std::error_code ec;
  if (!fs::is_directory(dir, ec)) return "'" + path + "': directory '" + dir.string() + "' does not exist";
  if (access(dir.c_str(), W_OK) != 0) return "'" + path + "': directory '" + dir.string() + "' is not writable";
  if (fs::is_directory(path, ec)) return "'" + path + "' is a directory";
  return "";
}

std::string makeOutputFolder(const std::string& filePath) {
  const fs::path dir = fs::path(filePath).parent_path();
  if (dir.empty()) return "";
  std::error_code ec;
  if (fs::is_directory(dir, ec)) return "";
  fs::create_directories(dir, ec);
  if (ec || !fs::is_directory(dir)) {
    const std::string why = ec ? ec.message() : "a file of that name is in the way";
    return "cannot create the output folder '" + dir.string() + "': " + why;
  }
  return "";
}

Image rgbOf(const Image& src) {
  if (src.channels <= 3) return src;
  Image rgb(src.width, src.height, 3);
  for (size_t p = 0; p < size_t(src.width) * src.height; ++p)
    for (int c = 0; c < 3; ++c) rgb.pixels[p * 3 + c] = src.pixels[p * size_t(src.channels) + c];
  return rgb;
}

void writeImage(const std::string& path, const Image& image, const ImageWriteOptions& options) {
  if (auto e = checkWritableImagePath(path); !e.empty()) throw std::runtime_error(e);
  const ImageFileKind kind = imageFileKindFor(path);
  if (kind == ImageFileKind::Exr) {  // one EXR writer for the project (chromaticities, no capDate)
    ExrLayer layer;
    layer.image = &image;
    static const char* kNames[] = {"R", "G", "B", "A"};
    for (int c = 0; c < image.channels; ++c) {
      layer.channels.push_back(image.channels == 1 ? std::string("Y")
                               : c < 4             ? std::string(kNames[c])
                                                   : "channel" + std::to_string(c));
      layer.source.push_back(c);
    }
    ExrWriteOptions o;
    o.compression = options.exrCompression;
    writeExrLayers(path, {layer}, o);
    return;
  }
  auto out = ImageOutput::create(path);  // plugin chosen by the final name's extension
  if (!out) throw std::runtime_error("'" + path + "': cannot create image writer: " + OIIO::geterror());
  const bool display = isDisplayKind(kind);
  const int channels = kind == ImageFileKind::Jpeg ? 3 : image.channels;
  ImageSpec spec(image.width, image.height, channels, display ? TypeDesc::UINT8 : TypeDesc::HALF);
  spec.attribute("oiio:ColorSpace", display ? "sRGB" : "Linear");
  if (channels == 4) spec.alpha_channel = 3;

  std::vector<float> data;
  const float* src = image.pixels.data();
  if (channels != image.channels || !display) {
    data.resize(size_t(image.width) * image.height * channels);
    for (size_t p = 0; p < size_t(image.width) * image.height; ++p)
      for (int c = 0; c < channels; ++c) {
        float x = c < image.channels ? image.pixels[p * image.channels + c] : 1.0f;
        if (!std::isfinite(x)) x = 0.0f;  // never write NaN/Inf
        data[p * channels + c] = std::clamp(x, -65504.0f, 65504.0f);
      }
    src = data.data();
  }
  // Encoded in memory, then written by the one atomic-write helper (render/core/atomic_file.h).
  std::vector<unsigned char> bytes;
  Filesystem::IOVecOutput proxy(bytes);
  if (!out->set_ioproxy(&proxy)) throw std::runtime_error("'" + path + "': the image writer cannot write to memory");
  if (!(out->open(path, spec) && out->write_image(TypeDesc::FLOAT, src) && out->close()))
    throw std::runtime_error("'" + path + "': write failed: " + out->geterror());
  writeFileAtomically(path, bytes.data(), bytes.size());
}

namespace imageio {

const char* readerFor(ImageFileKind kind) {
  switch (kind) {
    case ImageFileKind::Exr: return "openexr";
    case ImageFileKind::Png: return "png";
    case ImageFileKind::Jpeg: return "jpeg";
    case ImageFileKind::Hdr: return "hdr";
    case ImageFileKind::Unknown: return nullptr;
  }
  return nullptr;
}

std::string open(const char* format, const std::string& path, Filesystem::IOProxy* proxy,
                 std::unique_ptr<ImageInput>& in) {
  in = ImageInput::create(format);  // by format name: this reader, no other
  if (!in) return std::string("no ") + format + " reader: " + OIIO::geterror();
  // OIIO's thread pool only converts pixels here, and waking it costs more than it saves.
  in->threads(1);
  if (proxy && !in->set_ioproxy(proxy)) return std::string("the ") + format + " reader cannot read from memory";
  ImageSpec config, spec;
  config.attribute("oiio:UnassociatedAlpha", 1);
  if (!in->open(path, spec, config)) {
    std::string e = in->geterror();
    OIIO::geterror();  // clear the thread's error so it does not leak into a later message
    in.reset();
    return "not a valid " + std::string(format) + " file" + (e.empty() ? std::string() : ": " + e.substr(0, 200));
  }
  return "";
}

namespace {

struct ChannelSpan {
  int ch[4];      // file channel of R, G, B, A (-1: A missing)
  int lo, hi;     // span read: [lo, hi)
};

ChannelSpan channelSpan(const ImageSpec& spec, bool alphaFromLast) {
  const int nc = spec.nchannels;
  auto find = [&](const char* n) {
    for (int i = 0; i < nc; ++i)
      if (spec.channelnames[size_t(i)] == n) return i;
    return -1;
  };
  ChannelSpan s{{find("R"), find("G"), find("B"), find("A")}, 0, 1};
  if (s.ch[0] < 0) s.ch[0] = 0;
  if (s.ch[1] < 0) s.ch[1] = nc >= 3 ? 1 : s.ch[0];
  if (s.ch[2] < 0) s.ch[2] = nc >= 3 ? 2 : s.ch[0];
  if (s.ch[3] < 0 && alphaFromLast && (nc == 2 || nc == 4)) s.ch[3] = nc - 1;
  s.lo = nc;
  s.hi = 0;
  for (int c : s.ch)
    if (c >= 0) s.lo = std::min(s.lo, c), s.hi = std::max(s.hi, c + 1);
  return s;
}

}  // namespace

size_t readBytes(const ImageSpec& spec) {
  const ChannelSpan s = channelSpan(spec, true);
  return size_t(std::max(spec.width, 0)) * size_t(std::max(spec.height, 0)) * size_t(s.hi - s.lo) * sizeof(float);
}

std::string readRgba(ImageInput& in, size_t maxBytes, bool alphaFromLast, Image& out) {
  const ImageSpec& spec = in.spec();
  if (spec.width <= 0 || spec.height <= 0 || spec.nchannels <= 0) return "image has no pixels";
  const ChannelSpan s = channelSpan(spec, alphaFromLast);
  const int n = s.hi - s.lo;
  // What the header claims, checked before anything is allocated: a header may claim
  // 8192x4096 x 16 channels in a file of a few bytes.
  const size_t bytes = size_t(spec.width) * size_t(spec.height) * size_t(n) * sizeof(float);
  if (bytes > maxBytes)
    return "image claims " + std::to_string(spec.width) + "x" + std::to_string(spec.height) + " x " +
           std::to_string(n) + " channels (" + std::to_string(bytes >> 20) + " MiB as float), over the limit of " +
           std::to_string(maxBytes >> 20) + " MiB";
  try {
    std::vector<float> raw(size_t(spec.width) * spec.height * size_t(n));
    if (!in.read_image(0, 0, s.lo, s.hi, TypeDesc::FLOAT, raw.data())) {
      const std::string e = in.geterror();
      return "truncated or corrupt image" + (e.empty() ? std::string() : ": " + e.substr(0, 200));
    }
    out = Image(spec.width, spec.height, 4);
    for (size_t p = 0; p < size_t(spec.width) * spec.height; ++p)
      for (int c = 0; c < 4; ++c) out.pixels[p * 4 + c] = s.ch[c] >= 0 ? raw[p * n + size_t(s.ch[c] - s.lo)] : 1.0f;
  } catch (const std::bad_alloc&) {
    return "out of memory for " + std::to_string(spec.width) + "x" + std::to_string(spec.height) + " pixels";
  }
  return "";
}

int findChannel(const ImageSpec& spec, const std::string& name) {
  for (int i = 0; i < spec.nchannels; ++i)
    if (spec.channelnames[size_t(i)] == name) return i;
  return -1;
}

std::string readChannel(ImageInput& in, int channel, size_t maxBytes, Image& out) {
  const ImageSpec& spec = in.spec();
  if (spec.width <= 0 || spec.height <= 0 || channel < 0 || channel >= spec.nchannels) return "no such channel";
  const size_t bytes = size_t(spec.width) * size_t(spec.height) * sizeof(float);
  if (bytes > maxBytes)
    return "image claims " + std::to_string(spec.width) + "x" + std::to_string(spec.height) + " (" +
           std::to_string(bytes >> 20) + " MiB as float), over the limit of " + std::to_string(maxBytes >> 20) + " MiB";
  try {
    out = Image(spec.width, spec.height, 1);
    if (!in.read_image(0, 0, channel, channel + 1, TypeDesc::FLOAT, out.pixels.data())) {
      const std::string e = in.geterror();
      return "truncated or corrupt image" + (e.empty() ? std::string() : ": " + e.substr(0, 200));
    }
  } catch (const std::bad_alloc&) {
    return "out of memory for " + std::to_string(spec.width) + "x" + std::to_string(spec.height) + " pixels";
  }
  return "";
}

}  // namespace imageio

Image readImage(const std::string& path, int maxDim) { return readImage(path, maxDim, maxDim); }

namespace {

std::runtime_error readError(const std::string& path, const std::string& why) {
  return std::runtime_error("'" + path + "': cannot read image: " + why);
}

// Opens `path` with the one reader its extension names and checks the header's size against
// the limits, before any pixel is read. Throws naming the file.
std::unique_ptr<ImageInput> openChecked(const std::string& path, int maxWidth, int maxHeight) {
  if (auto e = regularFileError(path); !e.empty()) throw readError(path, e);
  const char* format = imageio::readerFor(imageFileKindFor(path));
  if (!format) throw readError(path, "unknown image extension (use .exr, .hdr, .png or .jpg)");
  std::unique_ptr<ImageInput> in;
  if (auto e = imageio::open(format, path, nullptr, in); !e.empty()) throw readError(path, e);
  const ImageSpec& spec = in->spec();
  if (spec.width <= 0 || spec.height <= 0 || spec.nchannels <= 0)
    throw std::runtime_error("'" + path + "': image has no pixels");
  if (spec.width > maxWidth || spec.height > maxHeight)
    throw std::runtime_error("'" + path + "': image is " + std::to_string(spec.width) + "x" +
                             std::to_string(spec.height) + ", larger than the limit " + std::to_string(maxWidth) +
                             "x" + std::to_string(maxHeight));
  return in;
}

}  // namespace

Image readImage(const std::string& path, int maxWidth, int maxHeight) {
  std::unique_ptr<ImageInput> in = openChecked(path, maxWidth, maxHeight);
  // At most the float RGBA image the caller accepts.
  const size_t maxBytes = size_t(maxWidth) * size_t(maxHeight) * 4 * sizeof(float);
  Image img;
  if (auto e = imageio::readRgba(*in, maxBytes, false, img); !e.empty()) throw std::runtime_error("'" + path + "': " + e);
  return img;
}

std::optional<Image> readImageChannel(const std::string& path, const std::string& channel, int maxDim) {
  std::unique_ptr<ImageInput> in = openChecked(path, maxDim, maxDim);
  const int c = imageio::findChannel(in->spec(), channel);
  if (c < 0) return std::nullopt;
  Image img;
  if (auto e = imageio::readChannel(*in, c, size_t(maxDim) * size_t(maxDim) * sizeof(float), img); !e.empty())
    throw std::runtime_error("'" + path + "': channel " + channel + ": " + e);
  return img;
}

}  // namespace eyetooth
