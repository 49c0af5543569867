// Reading untrusted image files with OpenImageIO, shared by readImage(), environment maps and
// mesh textures (core-internal: the only header besides the .cpp files that names OIIO).
// A file is opened only with the one reader its extension (or its magic bytes) names, never by
// OIIO's try-every-format fallback (a TIFF named .exr stays refused; /dev/zero never reaches
// the IFF reader), and the pixel buffer is sized from the header before it is allocated.
#pragma once
#include <OpenImageIO/imageio.h>

#include <memory>
#include <string>

#include "render/core/image.h"

namespace eyetooth::imageio {

// The OIIO reader for a kind: "openexr", "png", "jpeg", "hdr"; nullptr for Unknown.
const char* readerFor(ImageFileKind kind);

// Opens `path` with the reader `format` only. "" on success, else why not (the caller names
// the file). `proxy` reads from memory instead (embedded glTF images).
std::string open(const char* format, const std::string& path, OIIO::Filesystem::IOProxy* proxy,
                 std::unique_ptr<OIIO::ImageInput>& in);

// The bytes the R, G, B, A channels of `spec` take as float when read (the span of channels
// from the first to the last of them that exist; at least one channel).
size_t readBytes(const OIIO::ImageSpec& spec);

// Reads the opened image's R, G, B, A (by name; grey to RGB; alpha 1 when missing, or the
// last channel of a 2- or 4-channel file when `alphaFromLast`) as float RGBA. Refuses before
// allocating when readBytes(spec) exceeds maxBytes. "" or why not.
std::string readRgba(OIIO::ImageInput& in, size_t maxBytes, bool alphaFromLast, Image& out);

// The index of the channel named `name` ("material.R") in `spec`, or -1.
int findChannel(const OIIO::ImageSpec& spec, const std::string& name);

// Reads channel `channel` of the opened image as a one-channel float Image. Refuses before
// allocating when its floats exceed maxBytes. "" or why not.
std::string readChannel(OIIO::ImageInput& in, int channel, size_t maxBytes, Image& out);

}  // namespace eyetooth::imageio
