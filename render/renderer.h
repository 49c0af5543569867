// The frame: scene -> surface pass -> tone-map pass, into the renderer's own
// framebuffers. The same code runs in the editor, the CLI and the tests; it
// needs a current GL 4.5 context and never knows whether it is headless.
#pragma once
#include <memory>
#include <string>

#include "render/frame_targets.h"
#include "render/image.h"
#include "render/scene.h"

namespace eyetooth {

class Look;
class ShaderLibrary;

// Largest accepted output width or height, in pixels.
constexpr int kMaxImageDim = 16384;

class Renderer {
public:
  explicit Renderer(ShaderLibrary& shaders);
  ~Renderer();

  // Renders one frame of `look` at w×h (1..kMaxImageDim).
  void render(const Look& look, int width, int height);

  // Linear radiance × 2^post.exposure, RGBA (alpha: coverage), NaN/Inf-free.
  Image readLinear(const Look& look) const;
  // Tone-mapped, sRGB-encoded values in [0,1], RGBA.
  Image readDisplay() const;
  // The display texture of the last frame (the editor's viewport shows it).
  const Texture2D& displayTexture() const { return targets_.display; }
  const FrameTargets& targets() const { return targets_; }

private:
  ShaderLibrary& shaders_;
  SceneAssets assets_;
  FrameTargets targets_;
};

}  // namespace eyetooth
