#include "render/core/exr_zip.h"

#include <Imath/half.h>
#include <OpenEXR/ImfChannelList.h>
#include <OpenEXR/ImfIO.h>
#include <OpenEXR/ImfVersion.h>
#include <libdeflate.h>

#include <algorithm>
#include <cstdint>
#include <cstring>
#include <stdexcept>
#include <string>

#include "render/core/deflate.h"

namespace eyetooth {

static_assert(sizeof(Imath::half) == 2, "half is 16 bits");
#if defined(__BYTE_ORDER__) && __BYTE_ORDER__ != __ORDER_LITTLE_ENDIAN__
#error "the EXR encoder writes memory as is: EXR is little-endian"
#endif

namespace {

template <typename T>
void append(std::vector<char>& out, T v) {
  const char* p = reinterpret_cast<const char*>(&v);
  out.insert(out.end(), p, p + sizeof(T));
}

size_t fileBytes(ExrPixel p) { return p == ExrPixel::Half ? 2 : 4; }

// One channel's row y in its file type.
unsigned char* gatherRow(const ExrChannel& c, int w, int y, unsigned char* out) {
  const auto* row = static_cast<const unsigned char*>(c.base) + std::ptrdiff_t(y) * c.yStride;
  const size_t fb = fileBytes(c.file);
  if (c.file == c.memory) {
    if (c.xStride == std::ptrdiff_t(fb)) {
      std::memcpy(out, row, size_t(w) * fb);
    } else if (fb == 2) {
      for (int x = 0; x < w; ++x) std::memcpy(out + 2 * size_t(x), row + std::ptrdiff_t(x) * c.xStride, 2);
    } else {
      for (int x = 0; x < w; ++x) std::memcpy(out + 4 * size_t(x), row + std::ptrdiff_t(x) * c.xStride, 4);
    }
  } else if (c.memory == ExrPixel::Half) {  // half -> float: exact
    for (int x = 0; x < w; ++x) {
      uint16_t bits;
      std::memcpy(&bits, row + std::ptrdiff_t(x) * c.xStride, 2);
      Imath::half h;
      h.setBits(bits);
      const float f = float(h);
      std::memcpy(out + 4 * size_t(x), &f, 4);
    }
  } else {  // float -> half: nearest
    for (int x = 0; x < w; ++x) {
      float f;
      std::memcpy(&f, row + std::ptrdiff_t(x) * c.xStride, 4);
      const uint16_t bits = Imath::half(f).bits();
      std::memcpy(out + 2 * size_t(x), &bits, 2);
    }
  }
  return out + size_t(w) * fb;
}

}  // namespace

void ExrMemoryStream::write(const char c[], int n) {
  if (pos_ + uint64_t(n) > bytes.size()) bytes.resize(size_t(pos_) + size_t(n));
  std::memcpy(bytes.data() + pos_, c, size_t(n));
  pos_ += uint64_t(n);
}

int exrOwnEncoderLines(Imf::Compression c) {
  switch (c) {
    case Imf::NO_COMPRESSION:
    case Imf::ZIPS_COMPRESSION: return 1;
    case Imf::ZIP_COMPRESSION: return 16;
    default: return 0;
  }
}

void gatherExrBlock(const std::vector<const ExrChannel*>& inFileOrder, int w, int y0, int y1,
                    std::vector<unsigned char>& out) {
  size_t pixelBytes = 0;
  for (const ExrChannel* c : inFileOrder) pixelBytes += fileBytes(c->file);
  out.resize(size_t(w) * pixelBytes * size_t(y1 - y0));
  unsigned char* p = out.data();
  for (int y = y0; y < y1; ++y)
    for (const ExrChannel* c : inFileOrder) p = gatherRow(*c, w, y, p);
}

size_t zipExrBlock(const std::vector<unsigned char>& data, int level, std::vector<unsigned char>& scratch,
                   std::vector<unsigned char>& out) {
  const size_t n = data.size();
  if (n < 2) return 0;
  if (scratch.size() < n) scratch.resize(n);
  // OpenEXR's ZipCompressor: the even bytes to the first half and the odd bytes to the second,
  // then each byte replaced by its difference from the one before it, + 128. In one pass from
  // the data: the byte before an even byte 2k (k > 0) in the split is 2k - 2, the byte before
  // odd byte 2k + 1 is 2k - 1, and the second half's first byte follows the first half's last.
  const size_t half1 = (n + 1) / 2;
  const unsigned char* d = data.data();
  unsigned char* t = scratch.data();
  t[0] = d[0];
  for (size_t k = 1; k < half1; ++k) t[k] = (unsigned char)(d[2 * k] - d[2 * k - 2] + 128);
  t[half1] = (unsigned char)(d[1] - d[2 * (half1 - 1)] + 128);
  for (size_t k = 1; half1 + k < n; ++k) t[half1 + k] = (unsigned char)(d[2 * k + 1] - d[2 * k - 1] + 128);
  if (out.size() < n) out.resize(n);
  // Room for one byte less than the data: a stream that is not smaller does not fit, and the
  // chunk keeps the data (the reader tells the two apart by the size).
  return libdeflate_zlib_compress(deflateCompressorFor(std::clamp(level, 0, 12), "EXR zip"), scratch.data(), n, out.data(), n - 1);
}

std::vector<char> encodeScanlineExr(const Imf::Header& header, const std::vector<const ExrChannel*>& inFileOrder,
                                    int zipLevel) {
  const int lines = exrOwnEncoderLines(header.compression());
  if (lines == 0) throw std::logic_error("encodeScanlineExr: a compression it does not write");
  const Imath::Box2i dw = header.dataWindow();
  const int w = dw.max.x - dw.min.x + 1, h = dw.max.y - dw.min.y + 1;
  header.sanityCheck(false);

  bool longNames = false;
  for (auto it = header.begin(); it != header.end(); ++it)
    longNames = longNames || std::strlen(it.name()) > 31 || std::strlen(it.attribute().typeName()) > 31;
  for (auto it = header.channels().begin(); it != header.channels().end(); ++it)
    longNames = longNames || std::strlen(it.name()) > 31;

  std::vector<char> out;
  size_t pixelBytes = 0;
  for (const ExrChannel* c : inFileOrder) pixelBytes += fileBytes(c->file);
  const int chunks = (h + lines - 1) / lines;
  // Reserved, not filled: an upper bound (a chunk is never larger than its data).
  out.reserve((size_t(1) << 16) + size_t(w) * size_t(h) * pixelBytes + size_t(chunks) * 16);
  append<int32_t>(out, Imf::MAGIC);
  append<int32_t>(out, Imf::EXR_VERSION | (longNames ? Imf::LONG_NAMES_FLAG : 0));
  {
    ExrMemoryStream hs;
    header.writeTo(hs, false);
    out.insert(out.end(), hs.bytes.begin(), hs.bytes.end());
  }
  const size_t table = out.size();
  out.resize(table + size_t(chunks) * sizeof(uint64_t));

  std::vector<unsigned char> data, scratch, zipped;
  const bool zip = header.compression() != Imf::NO_COMPRESSION;
  for (int k = 0; k < chunks; ++k) {
    const int y0 = k * lines, y1 = std::min(h, y0 + lines);
    const uint64_t offset = out.size();
    std::memcpy(out.data() + table + size_t(k) * sizeof(uint64_t), &offset, sizeof(offset));
    gatherExrBlock(inFileOrder, w, y0, y1, data);
    const size_t z = zip ? zipExrBlock(data, zipLevel, scratch, zipped) : 0;
    const unsigned char* bytes = z ? zipped.data() : data.data();
    const size_t size = z ? z : data.size();
    if (size > size_t(INT32_MAX)) throw std::runtime_error("EXR block over 2 GB");
    append<int32_t>(out, dw.min.y + y0);
    append<int32_t>(out, int32_t(size));
    out.insert(out.end(), bytes, bytes + size);
  }
  return out;
}

}  // namespace eyetooth
