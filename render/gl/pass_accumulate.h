// The running mean of frames (the editor's viewport at rest: frames jittered by a sub-pixel
// offset each, Renderer::beginFrame's jitterPx, average into an antialiased image). Input: a
// display texture (RGBA8) per frame; output: an RGBA16F texture of the mean so far.
#pragma once
#include <glm/vec2.hpp>

#include "render/gl/gl_objects.h"

namespace eyetooth {

class ShaderLibrary;

// The sub-pixel offset of sample k (pixels, each in [-0.5, 0.5)): 0 for k = 0 (the refined
// frame, pixel centres), then the Halton (2, 3) points, so any first n samples cover the pixel
// evenly.
glm::vec2 accumulationJitter(int k);

class AccumulatePass {
public:
  // Sample 0 replaces the mean; sample n (n > 0) weighs 1 / (n + 1). Sizes must match from one
  // sample to the next (a new size starts again at 0).
  void add(ShaderLibrary& shaders, const Texture2D& frame, int sample);
  const Texture2D& mean() const { return mean_; }

private:
  Texture2D mean_;
  Framebuffer fbo_;
};

}  // namespace eyetooth
