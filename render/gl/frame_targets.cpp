#include "render/gl/frame_targets.h"

#include <chrono>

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

void FrameTargets::allocate(int target, int w, int h) {
  switch (target) {
    case 0: linear = Texture2D(GL_RGBA16F, w, h); break;
    case 1: diffuse = Texture2D(GL_RGBA16F, w, h); break;
    case 2: specular = Texture2D(GL_RGBA16F, w, h); break;
    case 3: normalMaterial = Texture2D(GL_RGBA16F, w, h); break;
    case 4: depth = Texture2D(GL_DEPTH32F_STENCIL8, w, h); break;  // stencil: which pixels show an eyeball (overlays)
    case 5: aoRaw = Texture2D(GL_RGBA32UI, (w + aoScale - 1) / aoScale, (h + aoScale - 1) / aoScale); break;
    case 6: ao = Texture2D(GL_R16F, w, h); break;
    case 7: composited = Texture2D(GL_RGBA16F, w, h); break;
    case 8: display = Texture2D(GL_RGBA8, w, h); break;
    default: break;
  }
}

void FrameTargets::attachAll(int w, int h) {
  width = w;
  height = h;
  pendingWidth_ = pendingHeight_ = pendingNext_ = 0;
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

void FrameTargets::ensure(int w, int h) {
  if (w == width && h == height) return;
  for (int t = 0; t < kSizedTargets; ++t) allocate(t, w, h);
  attachAll(w, h);
}

bool FrameTargets::ensureSome(int w, int h, double budgetMs) {
  if (w == width && h == height) return true;
  if (w != pendingWidth_ || h != pendingHeight_) {
    pendingWidth_ = w;
    pendingHeight_ = h;
    pendingNext_ = 0;
  }
  width = height = 0;  // some targets have another size until the last is allocated
  const auto t0 = std::chrono::steady_clock::now();
  do {
    allocate(pendingNext_++, w, h);
  } while (pendingNext_ < kSizedTargets &&
           std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count() < budgetMs);
  if (pendingNext_ < kSizedTargets) return false;
  attachAll(w, h);
  return true;
}

}  // namespace eyetooth
