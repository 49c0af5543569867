// The viewport's A/B pass: two display textures of the same size -> one
// (split at a divider, or an amplified difference). shaders/post_compare.frag.
#pragma once
#include "render/gl/gl_objects.h"
#include "render/core/image.h"

namespace eyetooth {
class ShaderLibrary;
}

namespace eyetooth::editor {

enum class CompareMode { Split = 0, Difference = 1 };  // values match u_mode

class ComparePass {
public:
  // split: fraction of the width showing A; gain: difference amplification.
  void run(ShaderLibrary& shaders, const Texture2D& a, const Texture2D& b, CompareMode mode, float split,
           float gain);
  const Texture2D& output() const { return out_; }
  Image read() const;  // RGBA display values, row 0 at the top

private:
  Texture2D out_;
  Framebuffer fbo_;
};

}  // namespace eyetooth::editor
