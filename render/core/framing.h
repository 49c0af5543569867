// Camera views computed from the parts' bounds and the fitted eyes and teeth:
// face, eyes, eye_right, eye_left, mouth, three_quarter, profile (editor buttons,
// `--view NAME` on render and turntable). A view writes camera.position and
// camera.target (and keeps camera.fov): it is an action on the look, not a mode.
#pragma once
#include <string>
#include <vector>

#include "render/core/scene_parts.h"

namespace eyetooth {

class Look;

const std::vector<std::string>& viewNames();

// Sets the look's camera to `view` of `scene` for an image of the given aspect (w/h).
// Returns "" or an error naming the view (unknown name, e.g. "did you mean").
std::string applyView(const SceneParts& scene, const std::string& view, float aspect, Look& look);

}  // namespace eyetooth
