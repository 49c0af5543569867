// The frame's render targets, one set per output size. Inputs and outputs of
// every pass are named here.
#pragma once
#include "render/gl_objects.h"

namespace eyetooth {

struct FrameTargets {
  int width = 0, height = 0;
  Texture2D linear;        // RGBA16F scene-referred radiance, before exposure
  Texture2D depth;         // DEPTH32F
  Texture2D display;       // RGBA8, exposure + tone map + sRGB encoding
  Framebuffer surfaceFbo;  // linear + depth
  Framebuffer displayFbo;  // display

  // (Re)allocates when the size changed.
  void ensure(int w, int h);
};

}  // namespace eyetooth
