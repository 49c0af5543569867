// The scanline blocks of an EXR file encoded here instead of by OpenEXR's OutputFile, for the
// three compressions a render pipeline uses most: NO_COMPRESSION, ZIPS (one scanline a block)
// and ZIP (16). OpenEXR 3.1 deflates with zlib; libdeflate makes the same format ~1.7x faster
// at the same size (a 1280x720 frame with every AOV: zlib level 4 239 ms, libdeflate level 4
// 140 ms, 6.8 vs 6.9 MB; docs/PERFORMANCE.md), and the pixels come straight from strided
// memory (GL's bottom-up readbacks) without a copy into planes first.
//
// The file (OpenEXR's "Technical Introduction", single-part scanline): magic 20000630, version
// 2 (+ the long-names flag), the header's attributes (Imf::Header::writeTo), the table of chunk
// offsets (uint64 each), then per chunk: int32 first y, int32 byte count, the data. A block's
// data: its scanlines in order, each holding every channel's row in the channel list's
// (alphabetical) order, little-endian. ZIP then splits the bytes into even and odd positions,
// replaces each by its difference from the one before (+128) and deflates the result as a
// zlib stream; a block whose stream is not smaller than its data is stored as the data.
// Used by writeExrChannels (render/core/exr_writer.h); no GL.
#pragma once
#include <cstddef>
#include <cstdint>
#include <vector>

#include <OpenEXR/ImfHeader.h>
#include <OpenEXR/ImfIO.h>

#include "render/core/exr_writer.h"

namespace eyetooth {

// OpenEXR's output into memory (a header, or OpenEXR's own encoders' whole file): the bytes then
// go through the one atomic-write helper (render/core/atomic_file.h).
class ExrMemoryStream : public Imf::OStream {
public:
  ExrMemoryStream() : Imf::OStream("memory") {}
  void write(const char c[], int n) override;
  uint64_t tellp() override { return pos_; }
  void seekp(uint64_t pos) override { pos_ = pos; }
  std::vector<char> bytes;

private:
  uint64_t pos_ = 0;
};

// Scanlines per block of a compression this encoder writes, 0 for one it does not.
int exrOwnEncoderLines(Imf::Compression c);

// One block's data in the file's layout: rows y0..y1-1 of `inFileOrder` (each channel's
// memory converted to its file type). `out` is resized to the block's bytes.
void gatherExrBlock(const std::vector<const ExrChannel*>& inFileOrder, int w, int y0, int y1,
                    std::vector<unsigned char>& out);

// OpenEXR's zip of one block's data (split, predictor, zlib stream at `level` 0..12 of
// libdeflate) into the first bytes of `out` (grown to the data's size, never shrunk, so that
// blocks reuse it without a fill). Returns the stream's size, or 0 when it would not be
// smaller than the data: the chunk then stores the data itself.
size_t zipExrBlock(const std::vector<unsigned char>& data, int level, std::vector<unsigned char>& scratch,
                   std::vector<unsigned char>& out);

// The whole file: `header` (its channel list, compression, windows and attributes, complete)
// and its channels' memory in the channel list's order. Throws std::runtime_error.
std::vector<char> encodeScanlineExr(const Imf::Header& header, const std::vector<const ExrChannel*>& inFileOrder,
                                    int zipLevel);

}  // namespace eyetooth
