// The parameter panel, generated from paramTable(): one collapsing section per
// group, one widget per parameter by type, reset per parameter and per group.
// Only what the table cannot say is hand-written (focal length).
#pragma once
#include "app/editor/editor_state.h"

namespace eyetooth::editor {

void drawParamPanel(EditorState& s);

// "light0" -> "Light 0", "specular_exponent" -> "specular exponent".
std::string groupTitle(const std::string& group);
std::string fieldTitle(const std::string& field);

}  // namespace eyetooth::editor
