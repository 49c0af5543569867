// CPU images and their files. Pixels are float RGBA, row 0 at the top.
// Linear images hold scene-referred radiance; display images hold sRGB-encoded
// values in [0,1] (what an 8-bit file stores).
#pragma once
#include <memory>
#include <optional>
#include <type_traits>
#include <utility>
#include <string>
#include <vector>

namespace eyetooth {

// An allocator whose value-initialization is default-initialization: a vector<float, A>(n)
// leaves its floats unset instead of zero-filling them. Used by Image, whose buffers are mostly
// written whole right after they are made: the zero-fill was 76 % of a small still's page
// faults and a fifth of its CPU time (perf; docs/PERFORMANCE.md). resize(n) does not zero either.
template <class T>
struct DefaultInitAllocator : std::allocator<T> {
  template <class U>
  struct rebind {
    using other = DefaultInitAllocator<U>;
  };
  DefaultInitAllocator() noexcept = default;
  template <class U>
  DefaultInitAllocator(const DefaultInitAllocator<U>&) noexcept {}
  template <class U>
  void construct(U* p) noexcept(std::is_nothrow_default_constructible_v<U>) {
    ::new (static_cast<void*>(p)) U;
  }
  template <class U, class... Args>
  void construct(U* p, Args&&... args) {
    ::new (static_cast<void*>(p)) U(std::forward<Args>(args)...);
  }
};

using PixelBuffer = std::vector<float, DefaultInitAllocator<float>>;

struct Image {
  int width = 0, height = 0, channels = 4;
  PixelBuffer pixels;  // width * height * channels
  Image() = default;
  // Zeroed: callers may accumulate into it or leave pixels unwritten.
  Image(int w, int h, int c = 4) : width(w), height(h), channels(c), pixels(size_t(w) * h * c, 0.0f) {}
  // Unset values, for a caller that writes every one before reading any (readers, conversions).
  struct Uninitialized {};
  Image(int w, int h, int c, Uninitialized) : width(w), height(h), channels(c), pixels(size_t(w) * h * c) {}
  float* at(int x, int y) { return &pixels[(size_t(y) * width + x) * channels]; }
  const float* at(int x, int y) const { return &pixels[(size_t(y) * width + x) * channels]; }
};

// The first three channels of an RGBA image (an opaque picture is written as RGB: PNG
// stills, turntable frames and editor screenshots alike).
Image rgbOf(const Image& rgba);

enum class ImageFileKind { Exr, Png, Jpeg, Hdr, Unknown };
// From the file extension (case-insensitive).
ImageFileKind imageFileKindFor(const std::string& path);
// True for kinds that store 8-bit display-encoded values.
inline bool isDisplayKind(ImageFileKind k) { return k == ImageFileKind::Png || k == ImageFileKind::Jpeg; }

struct ImageWriteOptions {
  std::string exrCompression = "zip";   // none, rle, zip, zips, piz, pxr24, b44, b44a, dwaa, dwab
};

// Writes atomically: to a temporary file in the same directory, then renamed
// over `path`, so a failed or interrupted write never leaves a partial file
// under the final name. EXR: half float, linear Rec.709 (oiio:ColorSpace =
// "Linear"). PNG/JPEG: 8-bit, values taken as already display-encoded.
// Throws std::runtime_error with a one-line message naming the file.
void writeImage(const std::string& path, const Image& image, const ImageWriteOptions& options = {});

// Checks that `path` could be written (known extension, existing writable
// directory) without creating it; returns an error message or "".
std::string checkWritableImagePath(const std::string& path);

// Creates the folders above `filePath` that do not exist yet (as Blender does for its render
// output); "" when they exist or were made, else "cannot create the output folder 'D': why".
std::string makeOutputFolder(const std::string& filePath);

// Reads any image OIIO can read into float RGBA (missing channels filled:
// grey to RGB, alpha 1). Refuses images wider or taller than maxDim.
// Throws std::runtime_error naming the file.
Image readImage(const std::string& path, int maxDim = 16384);
// Same with separate limits; also refuses 0-size images. Checked before reading pixels.
Image readImage(const std::string& path, int maxWidth, int maxHeight);

// Reads the one channel named `channel` (e.g. "material.R", the material AOV of an EXR frame:
// app/export/frame_encoder.h) as a one-channel float image, with readImage()'s checks and
// limits; std::nullopt when the file has no channel of that name.
std::optional<Image> readImageChannel(const std::string& path, const std::string& channel, int maxDim = 16384);

}  // namespace eyetooth
