// The frame's render targets, one set per output size. Inputs and outputs of
// every pass are named here:
//   surface pass    -> linear, diffuse, specular, normalMaterial, depth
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
  Texture2D composited;      // RGBA16F: linear with AO applied
  Texture2D display;         // RGBA8, exposure + tone map + sRGB encoding
  Framebuffer surfaceFbo;    // linear, diffuse, specular, normalMaterial + depth
  Framebuffer backgroundFbo; // linear + depth
  Framebuffer aoRawFbo, aoFbo, compositeFbo, displayFbo;

  // (Re)allocates when the size changed (aoRaw: ceil(w / aoScale) × ceil(h / aoScale)).
  void ensure(int w, int h);
  // (Re)allocates aoRaw when its scale (1 or 2) changed.
  void ensureAoScale(int scale);
};

}  // namespace eyetooth
