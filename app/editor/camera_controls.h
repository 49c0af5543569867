// Viewport navigation as functions of the look's camera.position/target
// (up is +y, as in render/core/camera.cpp). Pixel deltas are screen pixels, y down.
#pragma once
#include "render/core/params.h"

namespace eyetooth::editor {

// Turntable orbit about camera.target: 0.25 deg per pixel; pitch stays within
// +-89 deg so the view never flips over the pole.
void orbitCamera(Look& look, float dxPixels, float dyPixels);
// Moves position and target together in the view plane so the point under
// the cursor follows it (viewport height in pixels sets the scale).
void panCamera(Look& look, float dxPixels, float dyPixels, float viewportHeight);
// Dollies towards the target: distance *= 0.9^steps (wheel notches), never
// closer than 1e-3 scene units.
void zoomCamera(Look& look, float steps);

}  // namespace eyetooth::editor
