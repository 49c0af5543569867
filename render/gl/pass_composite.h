// Composite pass (spec 1.2.3): FrameTargets::linear × the AO term ->
// ::composited, on every material except skin (its occlusion is baked into
// its hybrid normals, spec 1.4) and the background; skin pixels pass through
// bit for bit. Also draws the ao / mask debug views.
#pragma once

namespace eyetooth {

struct FrameTargets;
class Look;
class ShaderLibrary;

void runCompositePass(ShaderLibrary& shaders, const Look& look, FrameTargets& targets);

}  // namespace eyetooth
