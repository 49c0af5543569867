// Reading untrusted image files, shared by readImage(), environment maps, mesh textures and the
// validation of finished frames (core-internal).
//
// Three readers, each chosen by the file's extension (or its magic bytes), never by probing:
//   - "openexr": OpenEXR itself (render/core/exr_reader.cpp),
//   - "png":     libpng (render/core/png_codec.cpp),
//   - others ("jpeg", "hdr"): OpenImageIO's reader of that one format, in the image module that
//     is loaded on first use (render/core/image_module.h: OIIO and its ~240 libraries cost every
//     process 0.4-0.6 s in the dynamic loader, so the formats eyetooth ships and writes do not
//     go through it; docs/PERFORMANCE.md "Process start").
// A TIFF named .exr stays refused, /dev/zero never reaches a reader, and a pixel buffer is
// sized from the header and checked against a limit before it is allocated.
#pragma once
#include <memory>
#include <string>
#include <vector>

#include "render/core/image.h"

namespace eyetooth::imageio {

// What a reader knows after the header: size and channel names, in the file's order
// (OpenEXR sorts names; PNG: "R","G","B","A" or "Y","A"; an OIIO reader's own names).
struct Header {
  int width = 0, height = 0;
  std::vector<std::string> channels;
};

class Input {
public:
  virtual ~Input() = default;
  const Header& header() const { return header_; }
  // Reads rows [y0, y1) (0 = top) of the channels listed, as float, interleaved in the order
  // listed: dst holds (y1 - y0) * width * channels.size() floats. 8- and 16-bit files give
  // value / 255 or / 65535 (no colour conversion). "" or why not (the caller names the file).
  virtual std::string read(int y0, int y1, const std::vector<int>& channels, float* dst) = 0;

protected:
  Header header_;
};

// The reader for a kind: "openexr", "png", "jpeg", "hdr"; nullptr for Unknown.
const char* readerFor(ImageFileKind kind);

// Opens `path` with the reader `format` only, reading the header. `memory` (with `size` bytes)
// reads from memory instead (embedded glTF images; `path` then only names it). "" on success,
// else why not, without the file's name.
std::string open(const char* format, const std::string& path, const unsigned char* memory, size_t size,
                 std::unique_ptr<Input>& in);

// The bytes the R, G, B, A channels of an image take as float when read by readRgba.
size_t readBytes(const Header& header);

// Reads the opened image's R, G, B, A (by name; grey to RGB; alpha 1 when missing, or the
// last channel of a 2- or 4-channel file when `alphaFromLast`) as float RGBA. Refuses before
// allocating when readBytes() exceeds maxBytes. "" or why not.
std::string readRgba(Input& in, size_t maxBytes, bool alphaFromLast, Image& out);

// The index of the channel named `name` ("material.R") in `header`, or -1.
int findChannel(const Header& header, const std::string& name);

// Reads channel `channel` of the opened image as a one-channel float Image. Refuses before
// allocating when its floats exceed maxBytes. "" or why not.
std::string readChannel(Input& in, int channel, size_t maxBytes, Image& out);

// The readers of the formats eyetooth itself ships and writes (no OIIO).
std::string openExr(const std::string& path, const unsigned char* memory, size_t size, std::unique_ptr<Input>& in);
std::string openPng(const std::string& path, const unsigned char* memory, size_t size, std::unique_ptr<Input>& in);

// The largest image any reader opens (either side); bigger headers are refused before the
// reader allocates anything sized by them (OpenEXR's line offset table, libpng's rows).
constexpr int kMaxReadDim = 65536;

}  // namespace eyetooth::imageio
