// Tone-map pass: FrameTargets::linear -> FrameTargets::display
// (exposure in stops, post.tonemap curve, sRGB encoding).
#pragma once

namespace eyetooth {

struct FrameTargets;
class Look;
class ShaderLibrary;

void runTonemapPass(ShaderLibrary& shaders, const Look& look, FrameTargets& targets);

}  // namespace eyetooth
