// The editor's interaction frame (issue 14): what the viewport draws while a slider or the
// camera moves, before it refines to the full frame at rest. GL-free so the bench measures
// exactly the frame the editor draws. Only the resolution changes, never the look: once
// refined, the viewport shows the same image as a full render of the look.
#pragma once

namespace eyetooth {

class Look;

struct InteractionFrame {
  int width = 0, height = 0;  // render size; the viewport scales it up to its own
};

// Half the resolution on each axis (a quarter of the pixels, at least 1x1).
InteractionFrame interactionFrame(const Look& look, int width, int height);

}  // namespace eyetooth
