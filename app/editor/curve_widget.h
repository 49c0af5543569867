// A reusable ImGui curve editor for Curve parameters: double-click adds a
// point, drag moves it, right-click or Delete removes it, and the selected
// point can be typed in. Draws evalCurve() (monotone cubic, render/core/params.h).
#pragma once
#include <imgui.h>

#include "render/core/params.h"

namespace eyetooth::editor {

struct CurveWidgetState {
  int selected = -1;  // selected point index, -1: none
  int dragging = -1;  // point being dragged
};

// What happened this frame, for undo: a drag is one gesture.
struct CurveWidgetResult {
  bool changed = false;
  bool activated = false;    // a gesture (drag or typing) began
  bool deactivated = false;  // it ended
};

// `size.x <= 0` takes the available width.
CurveWidgetResult curveWidget(const char* id, Curve& curve, CurveWidgetState& state, ImVec2 size);

}  // namespace eyetooth::editor
