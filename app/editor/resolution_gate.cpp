#include "app/editor/resolution_gate.h"

#include <algorithm>
#include <cmath>

namespace eyetooth::editor {

GateLayout resolutionGate(float viewportAspect, float renderAspect) {
  GateLayout g;
  if (!(viewportAspect > 0.0f) || !(renderAspect > 0.0f) || !std::isfinite(viewportAspect) ||
      !std::isfinite(renderAspect))
    return g;
  if (renderAspect <= viewportAspect) {  // narrower: the middle, full height
    const float w = renderAspect / viewportAspect;
    g.x0 = 0.5f - 0.5f * w;
    g.x1 = 0.5f + 0.5f * w;
  } else {  // wider: full width, the viewport sees more above and below
    const float h = viewportAspect / renderAspect;
    g.y0 = 0.5f - 0.5f * h;
    g.y1 = 0.5f + 0.5f * h;
    g.fovScale = renderAspect / viewportAspect;
  }
  return g;
}

Look gatedLook(const Look& look, const GateLayout& gate) {
  if (gate.fovScale == 1.0f) return look;
  Look l = look;
  constexpr double kDeg = 3.14159265358979323846 / 180.0;
  const double half = std::tan(0.5 * double(look.f(P::camera_fov)) * kDeg) * double(gate.fovScale);
  l.setF(P::camera_fov, float(std::min(2.0 * std::atan(half) / kDeg, 179.0)));
  return l;
}

}  // namespace eyetooth::editor
