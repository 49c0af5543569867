// PNG reading and writing with libpng 1.6. libpng reports errors by longjmp: every function
// here that calls into it sets its jump buffer first and keeps no C++ object with a destructor
// alive between that setjmp and the libpng calls (the buffers they fill are made beforehand).
#include "render/core/png_codec.h"

#include <png.h>

#include <algorithm>
#include <cmath>
#include <csetjmp>
#include <cstdio>
#include <cstring>
#include <memory>

#include "render/core/image_read.h"

namespace eyetooth {

namespace {

// Where libpng's error message goes before it jumps back.
struct ErrorSink {
  char message[256] = {};
};

void onError(png_structp png, png_const_charp msg) {
  auto* sink = static_cast<ErrorSink*>(png_get_error_ptr(png));
  if (sink) std::snprintf(sink->message, sizeof sink->message, "%s", msg ? msg : "libpng error");
  png_longjmp(png, 1);
}
void onWarning(png_structp, png_const_charp) {}  // warnings (bad CRC in an ancillary chunk, ...) are not errors

// The bytes libpng reads: a FILE or a span of memory.
struct Source {
  std::FILE* file = nullptr;
  const unsigned char* data = nullptr;
  size_t size = 0, pos = 0;
};

void readBytes(png_structp png, png_bytep out, png_size_t n) {
  auto* s = static_cast<Source*>(png_get_io_ptr(png));
  if (s->file) {
    if (std::fread(out, 1, n, s->file) != n) png_error(png, "unexpected end of file");
    return;
  }
  if (n > s->size - s->pos) png_error(png, "unexpected end of file");
  std::memcpy(out, s->data + s->pos, n);
  s->pos += n;
}

class PngInput : public imageio::Input {
public:
  ~PngInput() override {
    png_destroy_read_struct(&png_, &info_, nullptr);
    if (source_.file) std::fclose(source_.file);
  }

  // Reads the header and sets the transforms: palette and tRNS to RGB(A), grey below 8 bits
  // to 8, 16-bit samples in host order. "" or why not.
  std::string open(const std::string& path, const unsigned char* memory, size_t size) {
    if (memory) {
      source_.data = memory;
      source_.size = size;
    } else if (!(source_.file = std::fopen(path.c_str(), "rb"))) {
      return "cannot open the file";
    }
    unsigned char sig[8];
    png_structp png = png_ = png_create_read_struct(PNG_LIBPNG_VER_STRING, &sink_, onError, onWarning);
    if (!png || !(info_ = png_create_info_struct(png))) return "out of memory";
    png_infop info = info_;
    if (setjmp(png_jmpbuf(png))) return std::string("not a valid png file: ") + sink_.message;
    png_set_read_fn(png, &source_, readBytes);
    readBytes(png, sig, 8);
    if (png_sig_cmp(sig, 0, 8) != 0) png_error(png, "not a PNG signature");
    png_set_sig_bytes(png, 8);
    png_set_user_limits(png, imageio::kMaxReadDim, imageio::kMaxReadDim);
    png_set_chunk_malloc_max(png, size_t(64) << 20);  // text and ICC chunks: no decompression bombs
    png_read_info(png, info);
    const int type = png_get_color_type(png, info);
    depth_ = png_get_bit_depth(png, info);
    if (type == PNG_COLOR_TYPE_PALETTE) png_set_palette_to_rgb(png);
    if (type == PNG_COLOR_TYPE_GRAY && depth_ < 8) png_set_expand_gray_1_2_4_to_8(png);
    if (png_get_valid(png, info, PNG_INFO_tRNS)) png_set_tRNS_to_alpha(png);
    if (depth_ == 16) png_set_swap(png);  // host (little-endian) order for uint16_t access
    png_set_interlace_handling(png);  // png_read_image then runs the passes itself
    png_read_update_info(png, info);
    depth_ = png_get_bit_depth(png, info);
    const int nc = png_get_channels(png, info);
    rowBytes_ = png_get_rowbytes(png, info);
    header_.width = int(png_get_image_width(png, info));
    header_.height = int(png_get_image_height(png, info));
    static const char* kNames[4][4] = {{"Y"}, {"Y", "A"}, {"R", "G", "B"}, {"R", "G", "B", "A"}};
    if (nc < 1 || nc > 4 || (depth_ != 8 && depth_ != 16)) return "unsupported PNG layout";
    header_.channels.assign(kNames[nc - 1], kNames[nc - 1] + nc);
    return "";
  }

  std::string read(int y0, int y1, const std::vector<int>& channels, float* dst) override {
    if (y0 < 0 || y1 > header_.height || y0 >= y1) return "no such rows";
    if (auto e = decode(); !e.empty()) return e;
    const size_t nc = header_.channels.size(), w = size_t(header_.width);
    for (int c : channels)
      if (c < 0 || size_t(c) >= nc) return "no such channel";
    const float scale = depth_ == 16 ? 1.0f / 65535.0f : 1.0f / 255.0f;
    for (int y = y0; y < y1; ++y) {
      const unsigned char* row = pixels_.get() + size_t(y) * rowBytes_;
      for (size_t x = 0; x < w; ++x)
        for (size_t i = 0; i < channels.size(); ++i) {
          const size_t s = x * nc + size_t(channels[i]);
          const float v = depth_ == 16 ? float(reinterpret_cast<const uint16_t*>(row)[s]) : float(row[s]);
          *dst++ = v * scale;
        }
    }
    return "";
  }

private:
  // Decodes every row once (PNG rows come in order, interlaced ones in passes).
  std::string decode() {
    if (decoded_) return decodeError_;
    decoded_ = true;
    const size_t h = size_t(header_.height);
    try {
      pixels_.reset(new unsigned char[rowBytes_ * h]);
      rows_.reset(new png_bytep[h]);
    } catch (const std::bad_alloc&) {
      return decodeError_ = "out of memory for " + std::to_string(header_.width) + "x" + std::to_string(header_.height) +
                            " pixels";
    }
    for (size_t y = 0; y < h; ++y) rows_[y] = pixels_.get() + y * rowBytes_;
    if (!decodeRows()) decodeError_ = std::string("truncated or corrupt image: ") + sink_.message;
    return decodeError_;
  }

  bool decodeRows() {
    png_structp png = png_;
    if (setjmp(png_jmpbuf(png))) return false;
    png_read_image(png, rows_.get());
    return true;
  }

  png_structp png_ = nullptr;
  png_infop info_ = nullptr;
  Source source_;
  ErrorSink sink_;
  int depth_ = 8;
  size_t rowBytes_ = 0;
  bool decoded_ = false;
  std::string decodeError_;
  std::unique_ptr<unsigned char[]> pixels_;
  std::unique_ptr<png_bytep[]> rows_;
};

struct Sink {
  std::vector<unsigned char>* bytes;
  bool outOfMemory = false;
};

void writeBytes(png_structp png, png_bytep data, png_size_t n) {
  auto* s = static_cast<Sink*>(png_get_io_ptr(png));
  try {
    s->bytes->insert(s->bytes->end(), data, data + n);
  } catch (const std::bad_alloc&) {
    s->outOfMemory = true;
    png_error(png, "out of memory");
  }
}
void flushBytes(png_structp) {}

// The libpng calls of encodePng8, after every buffer is made (see the top of the file).
// stripFiller: each input pixel has a fourth byte that the file (RGB) does not keep.
bool encodeRows(png_structp png, png_infop info, int w, int h, int type, int level, bool stripFiller,
                png_bytep* rows) {
  if (setjmp(png_jmpbuf(png))) return false;
  png_set_IHDR(png, info, png_uint_32(w), png_uint_32(h), 8, type, PNG_INTERLACE_NONE, PNG_COMPRESSION_TYPE_DEFAULT,
               PNG_FILTER_TYPE_DEFAULT);
  png_set_sRGB_gAMA_and_cHRM(png, info, PNG_sRGB_INTENT_PERCEPTUAL);
  png_set_compression_level(png, level);
  png_write_info(png, info);
  if (stripFiller) png_set_filler(png, 0, PNG_FILLER_AFTER);
  png_write_image(png, rows);
  png_write_end(png, info);
  return true;
}

}  // namespace

namespace imageio {

std::string openPng(const std::string& path, const unsigned char* memory, size_t size, std::unique_ptr<Input>& in) {
  auto png = std::make_unique<PngInput>();
  if (auto e = png->open(path, memory, size); !e.empty()) return e;
  in = std::move(png);
  return "";
}

}  // namespace imageio

std::string encodePng8(const unsigned char* const* rows, int w, int h, int inChannels, int channels,
                       std::vector<unsigned char>& bytes, int level) {
  if (channels < 1 || channels > 4) return "a PNG holds 1 to 4 channels";
  if (inChannels != channels && !(inChannels == 4 && channels == 3)) return "rows of this many channels do not make this PNG";
  if (w <= 0 || h <= 0) return "image has no pixels";
  static const int kTypes[4] = {PNG_COLOR_TYPE_GRAY, PNG_COLOR_TYPE_GRAY_ALPHA, PNG_COLOR_TYPE_RGB,
                                PNG_COLOR_TYPE_RGB_ALPHA};
  std::vector<png_bytep> rowPointers(static_cast<size_t>(h));
  for (int y = 0; y < h; ++y) rowPointers[size_t(y)] = const_cast<png_bytep>(rows[y]);  // libpng only reads them
  bytes.clear();
  bytes.reserve(size_t(w) * size_t(h) * size_t(channels) / 2);
  ErrorSink sink;
  Sink out{&bytes};
  png_structp png = png_create_write_struct(PNG_LIBPNG_VER_STRING, &sink, onError, onWarning);
  png_infop info = png ? png_create_info_struct(png) : nullptr;
  if (!info) {
    png_destroy_write_struct(&png, nullptr);
    return "out of memory";
  }
  png_set_write_fn(png, &out, writeBytes, flushBytes);
  const bool ok = encodeRows(png, info, w, h, kTypes[channels - 1], std::clamp(level, 0, 9), inChannels != channels,
                             rowPointers.data());
  png_destroy_write_struct(&png, &info);
  if (!ok) return std::string("PNG encoding failed: ") + sink.message;
  return "";
}

std::string encodePng(const Image& image, int channels, std::vector<unsigned char>& bytes, int level) {
  if (channels < 1 || channels > 4) return "a PNG holds 1 to 4 channels";
  if (image.width <= 0 || image.height <= 0) return "image has no pixels";
  const size_t w = size_t(image.width), h = size_t(image.height), nc = size_t(channels);
  std::vector<unsigned char> px(w * h * nc);
  std::vector<const unsigned char*> rows(h);
  for (size_t p = 0; p < w * h; ++p)
    for (size_t c = 0; c < nc; ++c) {
      const float x = c < size_t(image.channels) ? image.pixels[p * size_t(image.channels) + c] : 1.0f;
      // !(x > 0) also takes NaN to 0; nearest of 256 levels.
      px[p * nc + c] = !(x > 0.0f) ? 0 : x >= 1.0f ? 255 : (unsigned char)(x * 255.0f + 0.5f);
    }
  for (size_t y = 0; y < h; ++y) rows[y] = px.data() + y * w * nc;
  return encodePng8(rows.data(), image.width, image.height, channels, channels, bytes, level);
}

}  // namespace eyetooth
