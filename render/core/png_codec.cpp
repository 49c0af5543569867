// PNG reading with libpng 1.6, writing by our own chunk writer with libdeflate's zlib streams.
// libpng reports errors by longjmp: every function here that calls into it sets its jump buffer
// first and keeps no C++ object with a destructor alive between that setjmp and the libpng calls
// (the buffers they fill are made beforehand).
#include "render/core/png_codec.h"

#include <libdeflate.h>
#include <png.h>

#include <algorithm>
#include <cmath>
#include <csetjmp>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <memory>

#include "render/core/deflate.h"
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

// The PNG file format (ISO/IEC 15948, "PNG Specification, 2nd edition"): the signature, then
// chunks of a big-endian length, a four-byte type, the data and a CRC-32 of type and data.
void putU32(unsigned char* p, uint32_t v) {
  p[0] = (unsigned char)(v >> 24);
  p[1] = (unsigned char)(v >> 16);
  p[2] = (unsigned char)(v >> 8);
  p[3] = (unsigned char)v;
}

void appendChunk(std::vector<unsigned char>& out, const char type[4], const unsigned char* data, size_t n) {
  const size_t at = out.size();
  out.resize(at + 12 + n);
  unsigned char* p = out.data() + at;
  putU32(p, uint32_t(n));
  std::memcpy(p + 4, type, 4);
  if (n) std::memcpy(p + 8, data, n);
  putU32(p + 8 + n, libdeflate_crc32(0, p + 4, 4 + n));
}

// Filter type 2 ("Up") for every row: each byte less the byte above it (the first row: as is).
// A fixed filter instead of libpng's per-row choice among the five by the least sum of absolute
// values: on rendered 1280x720 frames the files are within -2..+3 % of libpng's at zlib level 4,
// and the choice alone cost more than the whole encode does now (docs/PERFORMANCE.md).
void filterUp(const unsigned char* row, const unsigned char* above, size_t n, unsigned char* out) {
  if (!above) {
    std::memcpy(out, row, n);
    return;
  }
  for (size_t i = 0; i < n; ++i) out[i] = (unsigned char)(row[i] - above[i]);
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
  bytes.clear();
  if (channels < 1 || channels > 4) return "a PNG holds 1 to 4 channels";
  if (inChannels != channels && !(inChannels == 4 && channels == 3)) return "rows of this many channels do not make this PNG";
  if (w <= 0 || h <= 0) return "image has no pixels";
  static const unsigned char kColourTypes[4] = {0, 4, 2, 6};  // grey, grey + alpha, RGB, RGBA
  const size_t rowBytes = size_t(w) * size_t(channels);
  // Kept per thread (a turntable's writer threads encode a frame each, and fresh memory costs
  // page faults), but not beyond this: a 4K bake's buffers are not held for the thread's life.
  constexpr size_t kKeepBytes = size_t(64) << 20;
  thread_local std::vector<unsigned char> filtered, strip[2], zlib;
  struct Trim {
    ~Trim() {
      for (std::vector<unsigned char>* v : {&filtered, &strip[0], &strip[1], &zlib})
        if (v->capacity() > kKeepBytes) std::vector<unsigned char>().swap(*v);
    }
  } trim;
  try {
    // The image data: a filter-type byte before each row, then the row filtered.
    filtered.resize((rowBytes + 1) * size_t(h));
    if (inChannels != channels) {
      strip[0].resize(rowBytes);
      strip[1].resize(rowBytes);
    }
    const unsigned char* above = nullptr;
    for (size_t y = 0; y < size_t(h); ++y) {
      const unsigned char* row = rows[y];
      if (inChannels != channels) {  // RGBA in, RGB out: drop each pixel's fourth byte first
        unsigned char* rgb = strip[y & 1].data();
        for (size_t x = 0; x < size_t(w); ++x) std::memcpy(rgb + 3 * x, row + 4 * x, 3);
        row = rgb;
      }
      unsigned char* out = filtered.data() + y * (rowBytes + 1);
      out[0] = 2;
      filterUp(row, above, rowBytes, out + 1);
      above = row;
    }
    libdeflate_compressor* z = deflateCompressorFor(std::clamp(level, 0, 12), "PNG");
    zlib.resize(libdeflate_zlib_compress_bound(z, filtered.size()));
    const size_t n = libdeflate_zlib_compress(z, filtered.data(), filtered.size(), zlib.data(), zlib.size());
    if (n == 0) return "PNG encoding failed: libdeflate compressed nothing";
    bytes.reserve(8 + 25 + 13 + 16 + 44 + n + 12 * (n / kIdatBytes + 1) + 12);
    static const unsigned char kSignature[8] = {137, 80, 78, 71, 13, 10, 26, 10};
    bytes.insert(bytes.end(), kSignature, kSignature + 8);
    unsigned char ihdr[13] = {};
    putU32(ihdr, uint32_t(w));
    putU32(ihdr + 4, uint32_t(h));
    ihdr[8] = 8;  // bits per sample; compression, filter method and interlace 0
    ihdr[9] = kColourTypes[channels - 1];
    appendChunk(bytes, "IHDR", ihdr, sizeof ihdr);
    // Tagged sRGB as libpng's png_set_sRGB_gAMA_and_cHRM does: sRGB (perceptual intent) and, for
    // readers that know only those, gAMA 1/2.2 and cHRM of the sRGB primaries and D65 (x 100000).
    const unsigned char intent = 0;
    appendChunk(bytes, "sRGB", &intent, 1);
    unsigned char gama[4];
    putU32(gama, kPngGamma);
    appendChunk(bytes, "gAMA", gama, 4);
    unsigned char chrm[32];
    for (int i = 0; i < 8; ++i) putU32(chrm + 4 * i, kPngChromaticities[i]);
    appendChunk(bytes, "cHRM", chrm, sizeof chrm);
    // The zlib stream in IDAT chunks of at most kIdatBytes (a chunk holds < 2^31 bytes).
    for (size_t at = 0; at < n; at += kIdatBytes)
      appendChunk(bytes, "IDAT", zlib.data() + at, std::min(kIdatBytes, n - at));
    appendChunk(bytes, "IEND", nullptr, 0);
  } catch (const std::bad_alloc&) {
    bytes.clear();
    return "out of memory for a " + std::to_string(w) + "x" + std::to_string(h) + " PNG";
  } catch (const std::exception& e) {
    bytes.clear();
    return std::string("PNG encoding failed: ") + e.what();
  }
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
