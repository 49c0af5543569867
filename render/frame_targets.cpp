#include "render/frame_targets.h"

namespace eyetooth {

void FrameTargets::ensure(int w, int h) {
  if (w == width && h == height) return;
  width = w;
  height = h;
  linear = Texture2D(GL_RGBA16F, w, h);
  depth = Texture2D(GL_DEPTH_COMPONENT32F, w, h);
  display = Texture2D(GL_RGBA8, w, h);
  surfaceFbo.attach({&linear}, &depth);
  displayFbo.attach({&display}, nullptr);
}

}  // namespace eyetooth
