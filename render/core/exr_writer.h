// Multi-layer OpenEXR files (OpenEXR naming: channel C of layer L is "L.C"; the
// beauty layer's channels are plain R, G, B, A) and validation of finished frames.
// Writes are atomic like writeImage(): a temporary file in the same directory,
// renamed over the final name only when complete.
#pragma once
#include <cstddef>
#include <optional>
#include <set>
#include <string>
#include <utility>
#include <vector>

#include <glm/glm.hpp>

#include "render/core/image.h"

namespace eyetooth {

// Channels taken from one Image into the file.
struct ExrLayer {
  std::string name;                   // "" for the beauty layer (plain R, G, B, A)
  const Image* image = nullptr;       // same size for every layer of a file
  std::vector<std::string> channels;  // e.g. {"R","G","B"} or {"Z"}; written as name + "." + channel
  std::vector<int> source;            // the Image channel each file channel comes from
  bool isFloat = false;               // 32-bit float (data) instead of half (colour)
  bool allowInfinity = false;         // keep +inf (depth of the background); otherwise written as 0
};

// The header always holds `chromaticities` (Rec.709 primaries, D65 white: linear sRGB, the
// renderer's working space) and never a capture date (`capDate`), so identical frames stay
// byte-identical.
struct ExrWriteOptions {
  std::string compression = "zip";  // none, rle, zip, zips, piz, pxr24, b44, b44a, dwaa, dwab ("dwaa:45", "zip:9")
  // Extra string attributes for the header (e.g. "eyetooth:frame" -> "12").
  std::vector<std::pair<std::string, std::string>> attributes;
  // The camera, as the standard attributes `worldToCamera` and `worldToNDC` (OpenGL convention:
  // right-handed camera space looking down -Z, +Y up; NDC is the clip cube -1..1 after the
  // divide by w). GLM matrices for column vectors; stored as OpenEXR's row-vector M44f.
  std::optional<glm::mat4> worldToCamera, worldToNDC;
};

// The compression names OpenEXR accepts (without a ":level" suffix).
bool isExrCompression(const std::string& name);
// The compression's name without its level: "dwaa:45" -> "dwaa".
std::string exrCompressionName(const std::string& compression);

enum class ExrPixel { Half, Float };
// Whether `compression` ("dwaa:45" as well) may change the values of a channel of this name and
// type, by OpenEXR 3.1's rules: piz, zip, zips, rle and none never do; pxr24 rounds float
// channels to 24 bits (half is exact); b44 and b44a quantize half channels (float is stored as
// it is); dwaa and dwab quantize the half and float channels whose name ends in R, G, B, Y, BY or
// RY after its last '.' (case-sensitive: DwaCompressor's default rules), so "material.R" and
// "normal.Y" are lossy under them and "normal.X", "depth.Z" and "A" are not. `smallIntegers`:
// the channel holds only integers below 65536 (material ids), which pxr24's 24-bit floats keep.
// Data layers (ids, normals, depth, Cryptomatte) need every value kept;
// tests/cpu/test_exr_zip.cpp pins the rules against OpenEXR itself.
bool exrCompressionAltersChannel(const std::string& compression, const std::string& channel, ExrPixel type,
                                 bool smallIntegers = false);

// One file channel read straight from memory: pixel (x, y), y = 0 the top row, is the value of
// type `memory` at base + x * xStride + y * yStride (bytes). A negative yStride reads rows
// bottom-up, as GL's readbacks hold them (base then points at the last row in memory); xStride =
// yStride = 0 gives every pixel the one value at base. Half memory may be stored as float (exact).
struct ExrChannel {
  std::string name;                  // as stored: "R", "depth.Z"
  ExrPixel file = ExrPixel::Half;    // the file's type
  ExrPixel memory = ExrPixel::Half;  // the type at base
  const void* base = nullptr;
  std::ptrdiff_t xStride = 0, yStride = 0;
};

// Writes a w×h scanline EXR of `channels` (their values as they are: no clamping or NaN
// filtering), atomically. zip, zips and none are encoded here (render/core/exr_zip.h:
// libdeflate for the zip blocks), the other compressions by OpenEXR. Throws std::runtime_error
// naming the file.
void writeExrChannels(const std::string& path, int w, int h, const std::vector<ExrChannel>& channels,
                      const ExrWriteOptions& options = {});

// Writes all layers into one scanline EXR, atomically. Non-finite values are written as 0;
// +inf stays only in layers that allow it; half channels are clamped to ±65504. Throws std::runtime_error naming the file.
void writeExrLayers(const std::string& path, const std::vector<ExrLayer>& layers, const ExrWriteOptions& options = {});

// The file's channel names, as stored (OpenEXR sorts them), plus width and height.
struct ImageFileInfo {
  int width = 0, height = 0;
  std::vector<std::string> channels;
};

// "" when `path` is a complete image of exactly w×h holding every channel in
// `channels` (checked by name; extra channels are allowed), else why not. Catches a
// truncated file, not just a broken header: EXR by decoding its first and last scanline
// (blocks are written in increasing y), other formats by decoding every pixel.
std::string validateImageFile(const std::string& path, int w, int h, const std::vector<std::string>& channels,
                              ImageFileInfo* info = nullptr);

// Removes stale temporary files in `dir` that writeImage/writeExrLayers left for one of
// `finalNames` (AtomicFile: ".<name>.tmp<pid>.<random>", or older ".<name>.tmp<pid>") when their
// process died; a live process's are kept.
// Returns how many were removed. One directory scan, whatever the number of names.
int removeStaleTemporaries(const std::string& dir, const std::set<std::string>& finalNames);

}  // namespace eyetooth
