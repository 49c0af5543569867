// The resolution gate: the frame the export (File > Export Turntable, its Size) will show,
// drawn over the viewport, with the outside dimmed. GL- and ImGui-free, so it is tested alone.
//
// The camera keeps its vertical field of view at every aspect (render/core/camera.h). A
// render narrower than the viewport therefore shows the middle of it at full height. A
// render wider than the viewport would show more at the sides than the viewport does: then
// the viewport widens its own vertical field of view until the render's horizontal extent
// fits, and the gate spans the full width with bands above and below (as "fit horizontal"
// gates in DCCs). The document's camera is never changed.
#pragma once
#include "render/core/params.h"

namespace eyetooth::editor {

struct GateLayout {
  float x0 = 0.0f, y0 = 0.0f, x1 = 1.0f, y1 = 1.0f;  // the render's frame, fractions of the viewport
  float fovScale = 1.0f;  // tan(fov/2) multiplier the viewport renders with (1: unchanged)
};

// viewportAspect, renderAspect: width / height (> 0).
GateLayout resolutionGate(float viewportAspect, float renderAspect);

// `look` as the viewport renders it under the gate (camera.fov widened by fovScale).
Look gatedLook(const Look& look, const GateLayout& gate);

}  // namespace eyetooth::editor
