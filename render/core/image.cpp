#include "render/core/image.h"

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

void writeImage(const std::string& path, const Image& image, const ImageWriteOptions& options) {
  if (auto e = checkWritableImagePath(path); !e.empty()) throw std::runtime_error(e);
  const ImageFileKind kind = imageFileKindFor(path);
  const fs::path final(path);
  const fs::path tmp = final.parent_path() / ("." + final.filename().string() + ".tmp" + std::to_string(getpid()));

  auto out = ImageOutput::create(path);  // plugin chosen by the final name's extension
  if (!out) throw std::runtime_error("'" + path + "': cannot create image writer: " + OIIO::geterror());
  const bool display = isDisplayKind(kind);
  const int channels = kind == ImageFileKind::Jpeg ? 3 : image.channels;
  ImageSpec spec(image.width, image.height, channels, display ? TypeDesc::UINT8 : TypeDesc::HALF);
  if (kind == ImageFileKind::Exr) {
    spec.attribute("compression", options.exrCompression);
    spec.attribute("oiio:ColorSpace", "Linear");
  } else {
    spec.attribute("oiio:ColorSpace", "sRGB");
  }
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
  bool ok = out->open(tmp.string(), spec) && out->write_image(TypeDesc::FLOAT, src) && out->close();
  if (!ok) {
    std::string err = out->geterror();
    std::error_code ec;
    fs::remove(tmp, ec);
    throw std::runtime_error("'" + path + "': write failed: " + err);
  }
  std::error_code ec;
  fs::rename(tmp, final, ec);
  if (ec) {
    fs::remove(tmp, ec);
    throw std::runtime_error("'" + path + "': cannot rename temporary file: " + ec.message());
  }
}

Image readImage(const std::string& path, int maxDim) { return readImage(path, maxDim, maxDim); }

Image readImage(const std::string& path, int maxWidth, int maxHeight) {
  auto in = ImageInput::open(path);
  if (!in) {
    std::string e = OIIO::geterror();
    if (!fs::exists(path)) e = "no such file";
    throw std::runtime_error("'" + path + "': cannot read image: " + e);
  }
  const ImageSpec& spec = in->spec();
  if (spec.width <= 0 || spec.height <= 0 || spec.nchannels <= 0)
    throw std::runtime_error("'" + path + "': image has no pixels");
  if (spec.width > maxWidth || spec.height > maxHeight)
    throw std::runtime_error("'" + path + "': image is " + std::to_string(spec.width) + "x" +
                             std::to_string(spec.height) + ", larger than the limit " + std::to_string(maxWidth) +
                             "x" + std::to_string(maxHeight));
  // Look channels up by name: EXR channel order is not the written order.
  auto find = [&](const char* n) {
    for (int i = 0; i < spec.nchannels; ++i)
      if (spec.channelnames[i] == n) return i;
    return -1;
  };
  const int nc = spec.nchannels;
  std::vector<float> raw(size_t(spec.width) * spec.height * nc);
  if (!in->read_image(0, 0, 0, nc, TypeDesc::FLOAT, raw.data()))
    throw std::runtime_error("'" + path + "': truncated or corrupt image: " + in->geterror());
  int ch[4] = {find("R"), find("G"), find("B"), find("A")};
  if (ch[0] < 0) ch[0] = 0;
  if (ch[1] < 0) ch[1] = nc >= 3 ? 1 : ch[0];
  if (ch[2] < 0) ch[2] = nc >= 3 ? 2 : ch[0];
  Image img(spec.width, spec.height, 4);
  for (size_t p = 0; p < size_t(spec.width) * spec.height; ++p)
    for (int c = 0; c < 4; ++c) img.pixels[p * 4 + c] = ch[c] >= 0 ? raw[p * nc + ch[c]] : 1.0f;
  return img;
}

}  // namespace eyetooth
