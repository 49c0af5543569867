#include "render/core/image.h"

#include "render/core/atomic_file.h"
#include "render/core/exr_writer.h"
#include "render/core/image_module.h"
#include "render/core/image_read.h"
#include "render/core/png_codec.h"

#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <stdexcept>

namespace fs = std::filesystem;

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
  Image rgb(src.width, src.height, 3, Image::Uninitialized{});  // every value copied below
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
  // 8-bit display files: PNG by our own writer (png_codec.h), JPEG (RGB only) through the image module.
  std::vector<unsigned char> bytes;
  const std::string e = kind == ImageFileKind::Png
                            ? encodePng(image, image.channels, bytes)
                            : imageio::imageModule("JPEG").encode8("jpeg", image, 3, bytes);
  if (!e.empty()) throw std::runtime_error("'" + path + "': " + e);
  // Encoded in memory, then written by the one atomic-write helper (render/core/atomic_file.h).
  writeFileAtomically(path, bytes.data(), bytes.size());
}


Image readImage(const std::string& path, int maxDim) { return readImage(path, maxDim, maxDim); }

namespace {

std::runtime_error readError(const std::string& path, const std::string& why) {
  return std::runtime_error("'" + path + "': cannot read image: " + why);
}

// Opens `path` with the one reader its extension names and checks the header's size against
// the limits, before any pixel is read. Throws naming the file.
std::unique_ptr<imageio::Input> openChecked(const std::string& path, int maxWidth, int maxHeight) {
  if (auto e = regularFileError(path); !e.empty()) throw readError(path, e);
  const char* format = imageio::readerFor(imageFileKindFor(path));
  if (!format) throw readError(path, "unknown image extension (use .exr, .hdr, .png or .jpg)");
  std::unique_ptr<imageio::Input> in;
  if (auto e = imageio::open(format, path, nullptr, 0, in); !e.empty()) throw readError(path, e);
  const imageio::Header& spec = in->header();
  if (spec.width > maxWidth || spec.height > maxHeight)
    throw std::runtime_error("'" + path + "': image is " + std::to_string(spec.width) + "x" +
                             std::to_string(spec.height) + ", larger than the limit " + std::to_string(maxWidth) +
                             "x" + std::to_string(maxHeight));
  return in;
}

}  // namespace

Image readImage(const std::string& path, int maxWidth, int maxHeight) {
  std::unique_ptr<imageio::Input> in = openChecked(path, maxWidth, maxHeight);
  // At most the float RGBA image the caller accepts.
  const size_t maxBytes = size_t(maxWidth) * size_t(maxHeight) * 4 * sizeof(float);
  Image img;
  if (auto e = imageio::readRgba(*in, maxBytes, false, img); !e.empty()) throw std::runtime_error("'" + path + "': " + e);
  return img;
}

std::optional<Image> readImageChannel(const std::string& path, const std::string& channel, int maxDim) {
  std::unique_ptr<imageio::Input> in = openChecked(path, maxDim, maxDim);
  const int c = imageio::findChannel(in->header(), channel);
  if (c < 0) return std::nullopt;
  Image img;
  if (auto e = imageio::readChannel(*in, c, size_t(maxDim) * size_t(maxDim) * sizeof(float), img); !e.empty())
    throw std::runtime_error("'" + path + "': channel " + channel + ": " + e);
  return img;
}

}  // namespace eyetooth
