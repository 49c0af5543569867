// The frame's render targets, one set per output size. Inputs and outputs of
// every pass are named here:
//   shadow mask     -> shadowMask (half size; shadow.skin_resolution = half)  inputs: scene, shadow maps
//   surface pass    -> linear, diffuse, specular, normalMaterial, depth      inputs: scene, shadowMask
//   background pass -> linear (where depth = 1)
//   AO pass         -> aoRaw (full or half size) -> ao (edge-aware blur + upsample)  inputs: depth, normalMaterial
//   composite pass  -> composited = linear × AO (masked) inputs: linear, ao, normalMaterial
//   tone-map pass   -> display                          input: composited
#pragma once
#include "render/gl/gl_objects.h"

namespace eyetooth {

struct FrameTargets {
  int width = 0, height = 0;
  Texture2D linear;          // RGBA16F scene-referred radiance before exposure; alpha = coverage
  Texture2D diffuse;         // RGBA16F: the D terms (AOV)
  Texture2D specular;        // RGBA16F: the S terms (AOV)
  Texture2D normalMaterial;  // RGBA16F: world normal, material id (ET_MATERIAL_*, 0 = background)
  Texture2D depth;           // DEPTH32F_STENCIL8; stencil 1 where an eyeball part is the nearest surface
  Texture2D aoRaw;           // RGBA32UI ambient occlusion estimate (1 = unoccluded) and the blur's guide
                             // (shaders/post_ao.frag); aoScale times smaller
  Texture2D ao;              // R16F ambient occlusion factor at full size (blurred, upsampled)
  int aoScale = 1;           // full-size pixels per aoRaw texel along each axis (1 or 2)
  Texture2D shadowMask;      // RGBA32UI skin's shadow visibilities and camera distance (shaders/shadow_mask.frag),
                             // ceil(w / 2) × ceil(h / 2); allocated by ensureShadowMask, empty until then
  Texture2D shadowMaskDepth; // DEPTH32F of the mask pass
  Texture2D composited;      // RGBA16F: linear with AO applied
  Texture2D display;         // RGBA8, exposure + tone map + sRGB encoding
  Framebuffer surfaceFbo;    // linear, diffuse, specular, normalMaterial + depth
  Framebuffer backgroundFbo; // linear + depth
  Framebuffer aoRawFbo, aoFbo, compositeFbo, displayFbo, shadowMaskFbo;

  // (Re)allocates when the size changed (aoRaw: ceil(w / aoScale) × ceil(h / aoScale)).
  void ensure(int w, int h);
  // The same over several calls: each allocates targets of the new size while it has spent less
  // than `budgetMs` (at least one a call; llvmpipe zero-fills new storage, ~1.6 ms/MB here: a
  // 1280×720 set was 85 ms in one UI frame of the editor). True when every target has the size;
  // until then width and height are 0, so that an ensure() of any size allocates them all.
  bool ensureSome(int w, int h, double budgetMs);
  // (Re)allocates aoRaw when its scale (1 or 2) changed.
  void ensureAoScale(int scale);
  // Allocates shadowMask at this size the first time a frame needs it (a frame at the largest
  // size without the mask spares its memory).
  void ensureShadowMask();

private:
  static constexpr int kSizedTargets = 9;  // linear ... display, in allocate()'s order
  void allocate(int target, int w, int h);
  void attachAll(int w, int h);  // the filters and framebuffers once all are allocated
  int pendingWidth_ = 0, pendingHeight_ = 0, pendingNext_ = 0;  // ensureSome's progress
};

}  // namespace eyetooth
