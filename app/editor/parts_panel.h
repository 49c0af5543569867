// The panel's Scene tab: the scene's parts (shading model, visibility, isolate, texture
// slots, warnings) and its blendshape sliders. Every edit goes through
// app/editor/scene_actions.h, so it is one undo step and marks the document dirty.
#pragma once
#include "app/editor/editor_state.h"

namespace eyetooth::editor {

void drawScenePanel(EditorState& s);

// "right eye" for "eye_right", "3/4" for "three_quarter": the view buttons' labels.
const char* viewLabel(const std::string& view);

}  // namespace eyetooth::editor
