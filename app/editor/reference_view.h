// The Reference view (docs/EDITOR.md): the path-traced image of the current look as B of the
// A/B compare, so Split and Difference show the live raster (A) against it. The trace runs on
// ReferenceJob's worker (app/editor/reference_job.h); this file turns the editor's state into
// its requests, mirrors its progress into CompareState::reference, uploads each new image to a
// texture (shown stretched, with linear filtering, when traced at a lower resolution) and draws
// the reference's row of the viewport toolbar.
#pragma once
#include <functional>
#include <string>

#include "app/editor/editor_state.h"
#include "app/editor/reference_job.h"
#include "render/gl/gl_objects.h"

namespace eyetooth::editor {

constexpr int kReferenceMaxSide = 1024;  // pixels: the traced image's longer side at most

// B = the reference (on), or back to the B it replaced (off). The toolbar, View menu and scripts.
void setReferenceB(EditorState& s, bool on);
bool referenceIsB(const CompareState& c);

// The traced size for a viewport of w x h pixels at `scale` (at least 1 x 1).
void referenceSize(int w, int h, float scale, int& rw, int& rh);

// "37/256 spp  1.21 Mrays/s  450x350", "restarting...", the error: the toolbar and the split's label.
std::string referenceStatusText(const ReferenceView& v);

struct ReferenceDisplay {
  explicit ReferenceDisplay(std::function<void()> wake = {}) : job(0.15, std::move(wake)) {}
  ReferenceJob job;
  Texture2D texture;  // display values, GL rows (bottom first); empty before the first image
  Texture2D black;    // B before the first image
  Image linear;       // the last image taken from the job
  float shownExposure = 0.0f;
  int shownTonemap = -1;  // post.tonemap the texture was made with; -1: upload again
};

// Once per frame, before the viewport renders: updates the job for a viewport of w x h pixels
// (its full size, not the smaller frame of an interaction) and uploads a new image.
void stepReference(EditorState& s, ReferenceDisplay& d, int w, int h);

// The texture to show as B (the black one until an image has arrived).
const Texture2D& referenceTexture(ReferenceDisplay& d);

// The viewport toolbar's reference row: the BRDF model, the target samples, the size and the status.
void drawReferenceToolbar(EditorState& s);

}  // namespace eyetooth::editor
