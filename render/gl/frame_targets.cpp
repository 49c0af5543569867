#include "render/gl/frame_targets.h"

namespace eyetooth {

void FrameTargets::ensureAoScale(int scale) {
  if (scale == aoScale) return;
  aoScale = scale;
  aoRaw = Texture2D(GL_RGBA32UI, (width + aoScale - 1) / aoScale, (height + aoScale - 1) / aoScale);
  glTextureParameteri(aoRaw.id(), GL_TEXTURE_MIN_FILTER, GL_NEAREST);
  glTextureParameteri(aoRaw.id(), GL_TEXTURE_MAG_FILTER, GL_NEAREST);
  aoRawFbo.attach({&aoRaw}, nullptr);
}

void FrameTargets::ensureShadowMask() {
  const int w = (width + 1) / 2, h = (height + 1) / 2;
  if (shadowMask.id() && shadowMask.width() == w && shadowMask.height() == h) return;
  shadowMask = Texture2D(GL_RGBA32UI, w, h);
  glTextureParameteri(shadowMask.id(), GL_TEXTURE_MIN_FILTER, GL_NEAREST);
  glTextureParameteri(shadowMask.id(), GL_TEXTURE_MAG_FILTER, GL_NEAREST);
  shadowMaskDepth = Texture2D(GL_DEPTH_COMPONENT32F, w, h);
  shadowMaskFbo.attach({&shadowMask}, &shadowMaskDepth);
}

void FrameTargets::ensure(int w, int h) {
  if (w == width && h == height) return;
  width = w;
  height = h;
  linear = Texture2D(GL_RGBA16F, w, h);
  diffuse = Texture2D(GL_RGBA16F, w, h);
  specular = Texture2D(GL_RGBA16F, w, h);
  normalMaterial = Texture2D(GL_RGBA16F, w, h);
  depth = Texture2D(GL_DEPTH32F_STENCIL8, w, h);  // stencil: which pixels show an eyeball (overlays)
  aoRaw = Texture2D(GL_RGBA32UI, (w + aoScale - 1) / aoScale, (h + aoScale - 1) / aoScale);
  ao = Texture2D(GL_R16F, w, h);
  composited = Texture2D(GL_RGBA16F, w, h);
  display = Texture2D(GL_RGBA8, w, h);
  for (const Texture2D* t : {&normalMaterial, &aoRaw, &ao}) {
    // exact texel fetches: no filtering across material edges
    glTextureParameteri(t->id(), GL_TEXTURE_MIN_FILTER, GL_NEAREST);
    glTextureParameteri(t->id(), GL_TEXTURE_MAG_FILTER, GL_NEAREST);
  }
  surfaceFbo.attach({&linear, &diffuse, &specular, &normalMaterial}, &depth, true);
  backgroundFbo.attach({&linear}, &depth, true);
  aoRawFbo.attach({&aoRaw}, nullptr);
  aoFbo.attach({&ao}, nullptr);
  compositeFbo.attach({&composited}, nullptr);
  displayFbo.attach({&display}, nullptr);
}

}  // namespace eyetooth
