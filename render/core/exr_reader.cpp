// The EXR reader of imageio::open (render/core/image_read.h): OpenEXR itself, scanline or
// tiled, from a file or from memory. Deep and subsampled images are refused.
#include "render/core/image_read.h"

#include <OpenEXR/ImfChannelList.h>
#include <OpenEXR/ImfFrameBuffer.h>
#include <OpenEXR/ImfHeader.h>
#include <OpenEXR/ImfIO.h>
#include <OpenEXR/ImfInputFile.h>
#include <OpenEXR/ImfPartType.h>

#include <algorithm>
#include <cstring>
#include <mutex>

namespace eyetooth::imageio {

namespace {

// Imf input from bytes in memory (an embedded glTF image); never reads past the end.
class MemoryIStream : public Imf::IStream {
public:
  MemoryIStream(const unsigned char* data, size_t size) : Imf::IStream("memory"), data_(data), size_(size) {}
  bool read(char c[], int n) override {
    if (n < 0 || pos_ + uint64_t(n) > size_) throw std::runtime_error("unexpected end of file");
    std::memcpy(c, data_ + pos_, size_t(n));
    pos_ += uint64_t(n);
    return pos_ < size_;
  }
  uint64_t tellg() override { return pos_; }
  void seekg(uint64_t pos) override { pos_ = pos; }

private:
  const unsigned char* data_;
  uint64_t size_, pos_ = 0;
};

std::string shortened(const char* what) {
  std::string s = what ? what : "";
  return s.size() > 200 ? s.substr(0, 200) : s;
}

class ExrInput : public Input {
public:
  std::unique_ptr<MemoryIStream> memory;
  std::unique_ptr<Imf::InputFile> file;
  Imath::Box2i window;
  void setHeader(Header h) { header_ = std::move(h); }

  std::string read(int y0, int y1, const std::vector<int>& channels, float* dst) override {
    if (y0 < 0 || y1 > header_.height || y0 >= y1) return "no such rows";
    const size_t n = channels.size();
    if (n == 0) return "";
    const size_t xStride = n * sizeof(float), yStride = size_t(header_.width) * xStride;
    // The rows asked for, in the file's pixel coordinates (the data window need not start at 0).
    const Imath::Box2i rows(Imath::V2i(window.min.x, window.min.y + y0), Imath::V2i(window.max.x, window.min.y + y1 - 1));
    try {
      Imf::FrameBuffer fb;
      for (size_t i = 0; i < n; ++i) {
        const int c = channels[i];
        if (c < 0 || c >= int(header_.channels.size())) return "no such channel";
        fb.insert(header_.channels[size_t(c)], Imf::Slice::Make(Imf::FLOAT, dst + i, rows, xStride, yStride));
      }
      file->setFrameBuffer(fb);
      file->readPixels(rows.min.y, rows.max.y);
    } catch (const std::exception& e) {
      return "truncated or corrupt image: " + shortened(e.what());
    }
    return "";
  }
};

}  // namespace

std::string openExr(const std::string& path, const unsigned char* memory, size_t size, std::unique_ptr<Input>& in) {
  // OpenEXR sizes its line offset table from the header: a few bytes may claim 2^31 rows.
  static std::once_flag limits;
  std::call_once(limits, [] {
    Imf::Header::setMaxImageSize(kMaxReadDim, kMaxReadDim);
    Imf::Header::setMaxTileSize(kMaxReadDim, kMaxReadDim);
  });
  auto exr = std::make_unique<ExrInput>();
  try {
    if (memory) {
      exr->memory = std::make_unique<MemoryIStream>(memory, size);
      exr->file = std::make_unique<Imf::InputFile>(*exr->memory, Imf::globalThreadCount());
    } else {
      exr->file = std::make_unique<Imf::InputFile>(path.c_str(), Imf::globalThreadCount());
    }
  } catch (const std::exception& e) {
    return "not a valid openexr file: " + shortened(e.what());
  }
  const Imf::Header& h = exr->file->header();
  if (h.hasType() && Imf::isDeepData(h.type())) return "deep EXR images are not supported";
  exr->window = h.dataWindow();
  const int64_t w = int64_t(exr->window.max.x) - exr->window.min.x + 1;
  const int64_t hgt = int64_t(exr->window.max.y) - exr->window.min.y + 1;
  if (w <= 0 || hgt <= 0 || w > kMaxReadDim || hgt > kMaxReadDim) return "image has no pixels or an impossible size";
  Header header;
  header.width = int(w);
  header.height = int(hgt);
  for (auto it = h.channels().begin(); it != h.channels().end(); ++it) {
    if (it.channel().xSampling != 1 || it.channel().ySampling != 1)
      return std::string("channel '") + it.name() + "' is subsampled, which is not supported";
    header.channels.push_back(it.name());
  }
  if (header.channels.empty()) return "image has no channels";
  exr->setHeader(std::move(header));
  in = std::move(exr);
  return "";
}

}  // namespace eyetooth::imageio
