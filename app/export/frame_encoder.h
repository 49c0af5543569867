// A rendered frame on its way to files: conversion of the raw readback, supersample
// filtering and encoding (EXR layers, PNG/JPEG). Runs on writer threads: no GL here.
//
// EXR layout (docs/TURNTABLE.md):
//   R G B A          beauty, half, linear × 2^post.exposure, premultiplied: A = 1 wherever a
//                    background is drawn; --transparent: A = coverage, RGB = 0 where A = 0
//   diffuse.R/G/B    half        specular.R/G/B  half
//   ao.Y             half (occlusion factor 0..1, 1 = open)
//   normal.X/Y/Z     half (the renderer's RGBA16F target), world space, -1..1
//   depth.Z          float, camera-space distance along the view axis, scene units (+inf: background)
//   material.R       float, ET_MATERIAL_* id (0: background)
//   any other AOV    aovName(a).R/G/B, half
#pragma once
#include <chrono>
#include <string>
#include <utility>
#include <vector>

#include "app/export/frame_pattern.h"
#include "render/core/image.h"
#include "render/gl/async_readback.h"
#include "render/core/params.h"
#include "render/gl/renderer.h"

namespace eyetooth {

struct AovLayout {
  std::vector<std::string> channels;  // file channel names within the layer
  std::vector<int> source;            // Image channel of each
  bool isFloat = false;               // float (data) or half (colour)
  bool isData = false;                // point-sampled, never filtered (ids, depth, normals)
  bool integers = false;              // small integers only (ids: exrCompressionAltersChannel)
};
AovLayout aovLayout(Aov a);
// Every AOV this exporter knows how to lay out, in Renderer::availableAovs() order.
const std::vector<Aov>& allAovs();
// "all", "none" or a comma-separated list of aovName()s ("diffuse,depth"), picked from
// `available` in its order; "" or a one-line error naming the bad entry and the choices.
// `render --aovs`, `turntable --aovs` and the editor's export dialog.
std::string parseAovList(const std::string& list, const std::vector<Aov>& available, std::vector<Aov>& out);
// Every channel name an EXR frame holds for these AOVs ("R", "G", "B", "A", "depth.Z", ...),
// and the Cryptomatte layers' when asked.
std::vector<std::string> exrChannelNames(const std::vector<Aov>& aovs, bool cryptomatte = false);
// The channels of the data layers (the isData AOVs: normal, depth, material; Cryptomatte's) whose
// values `compression` would change (exrCompressionAltersChannel: "dwaa" quantizes material.R,
// normal.Y and Cryptomatte's ids; "pxr24" rounds the float ones to 24 bits; "b44" the normal),
// in file order; empty for the lossless compressions. The turntable refuses Cryptomatte under
// such a compression and warns about the rest.
std::vector<std::string> alteredDataChannels(const std::string& compression, const std::vector<Aov>& aovs,
                                             bool cryptomatte);

// Header, every file: chromaticities (Rec.709, D65), worldToCamera and worldToNDC of the
// frame's camera (render/core/exr_writer.h has the conventions), Software, no capDate.
struct FrameExrOptions {
  bool transparent = false;
  // Cryptomatte of the materials (render/core/cryptomatte.h): CryptoMaterial00 and 01, four
  // ranks, from `cryptoSamples` (the material AOV at cryptoSupersample × the output size, so
  // edges get fractional coverage) or, when null, from the material AOV in `aovs`.
  bool cryptomatte = false;
  const Image* cryptoSamples = nullptr;
  int cryptoSupersample = 1;
  std::string compression = "zip";
  std::vector<std::pair<std::string, std::string>> attributes;  // besides Software
  std::string software;
};
// One frame's EXR (the layout above) from the beauty (RGBA, alpha = coverage) and its AOV
// images (alpha = coverage), at the size of `beauty`, for the camera of `look`. Used by
// turntables, `render` and the path tracer alike. Throws std::runtime_error naming the file.
// `beauty` is taken by value: its alpha is rewritten (pass an rvalue to spare the copy).
void writeFrameExr(const std::string& path, Image beauty, const std::vector<std::pair<Aov, Image>>& aovs,
                   const Look& look, const FrameExrOptions& options);

struct EncodeSettings {
  int width = 0, height = 0;  // output size; the job holds supersample × this
  int supersample = 1;
  bool transparent = false;
  std::string compression = "zip";
  std::vector<FramePattern> outputs;
  std::string software;  // EXR "Software" attribute
  bool cryptomatte = false;  // CryptoMaterial layers from the material AOV (before the filter)
};

// What the asynchronous path copies for a frame: the textures behind readLinear(),
// readDisplay() and readAov(), and how each output is made from them. The arithmetic
// mirrors those Renderer calls; tests/cli/test_turntable.sh checks that the asynchronous
// and the synchronous (--no-async) paths write byte-identical files.
enum class RawKind { Linear, Display, Aov };
struct RawItem {
  RawKind kind = RawKind::Linear;
  Aov aov = Aov::Depth;  // for RawKind::Aov
  int buffer = 0;        // index into ReadbackPlan::sources (a texture is copied once)
};
struct ReadbackPlan {
  std::vector<ReadbackSource> sources;
  std::vector<RawItem> items;
  std::vector<Aov> syncAovs;  // AOVs this table does not know: read with Renderer::readAov
};
ReadbackPlan planReadback(const FrameTargets& targets, bool linear, bool display, const std::vector<Aov>& aovs);

struct FrameJob {
  int frame = 0;
  Look look;                    // the frame's look: exposure, camera planes for depth
  int renderWidth = 0, renderHeight = 0;
  // Asynchronous path: the plan and its raw GL bytes (rows bottom-up), one per source.
  ReadbackPlan plan;
  std::vector<std::vector<unsigned char>> raw;
  // Synchronous path, and AOVs the plan reads synchronously: converted images.
  Image linear, display;
  std::vector<std::pair<Aov, Image>> aovs;  // every AOV in `aovOrder` once converted
  std::vector<Aov> aovOrder;                // layers to write, in availableAovs() order
  bool needLinear = false, needDisplay = false;
  double pupilMm = 0.0, renderMs = 0.0, readMs = 0.0;
  std::chrono::steady_clock::time_point started;
};

struct EncodedFrame {
  int frame = 0;
  std::vector<std::string> files;
  double encodeMs = 0.0;  // conversion + filtering + encoding + writing, on the writer thread
};

// Converts raw buffers (the same arithmetic as Renderer::readLinear/readDisplay/readAov,
// so both paths write identical files), filters, writes every output atomically.
// Throws std::runtime_error naming the file. `job.raw` is left allocated (its contents
// changed): the exporter hands the buffers to the next frame's readback.
EncodedFrame encodeFrame(FrameJob& job, const EncodeSettings& settings);

// Supersample filtering, exposed for tests. Colour: a separable Blackman-Harris filter
// (render/core/image_filter.h; positive everywhere: no ringing or negative lobes around bright highlights, which
// a Lanczos would add); data: the sample nearest the output pixel centre. Each takes its source
// by value and hands it back unchanged (moved, not copied, from an rvalue) when there is
// nothing to filter.
Image downsampleColour(Image src, int w, int h);

// A transparent display image (RGBA, sRGB-encoded colour of the premultiplied render, alpha =
// coverage) made straight, as PNG stores alpha: colour = encode(decode(colour) / alpha) where
// 0 < alpha < 1, 0 where alpha is 0. Un-premultiplied in linear light, so edges keep their
// colour instead of darkening against whatever they are composited over.
void straightenDisplayAlpha(Image& display);
Image downsampleData(Image src, int s);
// Display (sRGB-encoded) images are filtered in linear light, then re-encoded.
Image downsampleDisplay(Image src, int w, int h);

}  // namespace eyetooth
