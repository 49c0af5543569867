// Image differences for `eyetooth compare` (issue #13): how far one render is from another
// (the GL renderer from the path-traced reference), over the image and per material.
//
// For two linear RGB(A) images a and b of the same size and a set of pixels P (a region):
//   MAE      = 1/(3|P|) Σ_{p∈P} Σ_{c∈RGB} |a_pc − b_pc|             linear units (scene radiance)
//   RMSE     = sqrt(1/(3|P|) Σ_{p∈P} Σ_{c∈RGB} (a_pc − b_pc)²)       linear units
//   max_abs  = max_{p∈P, c∈RGB} |a_pc − b_pc|                        linear units
//   relative = 1/(3|P|) Σ Σ |a_pc − b_pc| / (|b_pc| + 0.01)          unitless; b is the reference
//   SSIM     = 1/|P| Σ_{p∈P} SSIM(p)                                 unitless, ≤ 1 (1: identical)
// Alpha is never compared (premultiplied beauty carries coverage in RGB already).
//
// SSIM (Wang, Bovik, Sheikh & Simoncelli 2004, "Image Quality Assessment: From Error
// Visibility to Structural Similarity", IEEE TIP 13(4), eq. 13) is computed on what a viewer
// sees: display values d = sRGB(filmic(linear × 2^exposure)) (shading::filmic and
// shading::srgbEncode, the CPU twins of shaders/post_tonemap.frag), reduced to one channel as
// Rec. 709 luma Y' = 0.2126 R' + 0.7152 G' + 0.0722 B' of the encoded values (the paper's
// grey-scale SSIM; colour shifts show up in MAE/RMSE). Local statistics use the paper's 11×11
// Gaussian window, σ = 1.5 px, normalised; C1 = (0.01 L)², C2 = (0.03 L)², L = 1. The map is
// computed for every pixel of the whole image (a region's SSIM is the mean of the map over the
// region, so windows at a mask's edge see the real neighbours); at the image border the window
// is cut to the image and renormalised (the paper's code drops a 5-pixel border instead).
//
// Pixels where a or b holds a NaN or Inf in R, G or B are left out of every metric and counted
// in `nonFinite`; their display value is 0, as the tone-map pass writes them.
#pragma once
#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include "render/core/image.h"

namespace eyetooth {

// How linear values become the display values SSIM is computed on.
enum class DisplayTransform {
  Filmic,      // × 2^exposure, ACES filmic fit, sRGB encode: a linear (EXR) render as shown
  EncodeOnly,  // sRGB encode only: inputs that were display images (PNG) decoded to linear
};

struct MetricsOptions {
  double exposure = 0.0;  // stops (post.exposure), Filmic only; EXR beauty already carries the render's
  DisplayTransform display = DisplayTransform::Filmic;
};

struct ImageMetrics {
  size_t pixels = 0;     // pixels counted
  size_t nonFinite = 0;  // pixels of the region left out: NaN or Inf in a or b
  // NaN when pixels == 0 (an empty region has no error, not a zero one).
  double mae = 0.0, rmse = 0.0, maxAbs = 0.0, relative = 0.0, ssim = 1.0;
};

// One-channel display luma of a linear image (see the header comment); non-finite values give 0.
Image displayLuma(const Image& linear, const MetricsOptions& options = {});

// The SSIM map of two same-size display-luma images (channel 0 of each): one value per pixel.
std::vector<float> ssimMap(const Image& lumaA, const Image& lumaB);

// The metrics over the pixels where mask[y * width + x] != 0 (empty mask: every pixel), with the
// SSIM map computed over the whole image. Throws std::invalid_argument when the sizes differ.
ImageMetrics compareImages(const Image& a, const Image& b, const std::vector<uint8_t>& mask = {},
                           const MetricsOptions& options = {});

struct RegionMetrics {
  std::string name;     // "all", "foreground", a shading model's name, or "material_N" for an unknown id
  int materialId = -1;  // ET_MATERIAL_* for a material region, -1 for "all" and "foreground"
  ImageMetrics metrics;
};

// The material id of a pixel of a material AOV (channel 0 holds ET_MATERIAL_* as a float; 0 is
// the background); -1 for a non-finite or negative value.
int materialIdAt(const Image& materialIds, int x, int y);

// The metrics for "all", "foreground" (id != 0) and each material id present in `materialIds`
// (ascending id; named by shadingModelForMaterialId), with one SSIM map for all of them.
// Throws std::invalid_argument when the three sizes differ.
std::vector<RegionMetrics> compareByMaterial(const Image& a, const Image& b, const Image& materialIds,
                                             const MetricsOptions& options = {});

// The same for chosen material ids only (in the given order; an id absent from the image gives
// a region of 0 pixels).
std::vector<RegionMetrics> compareMaterials(const Image& a, const Image& b, const Image& materialIds,
                                            const std::vector<int>& ids, const MetricsOptions& options = {});

// |a − b| per channel (RGB; alpha 1), linear: the --diff EXR.
Image absoluteDifference(const Image& a, const Image& b);
// The per-pixel mean |a − b| over RGB as a false-colour display image (black 0 → blue → red →
// yellow → white at `scale` and above, sRGB-encoded for PNG): the --diff PNG.
Image falseColourDifference(const Image& a, const Image& b, double scale);

}  // namespace eyetooth
