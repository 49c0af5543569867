// The editor's interaction frame (issue 14): what the viewport draws while a slider or the
// camera moves, before it refines to the full frame at rest. GL-free so the bench measures
// exactly the frame the editor draws. Four things change while moving, no other parameter:
// fewer pixels (a divisor per axis that adapts to the frame budget), trilinear instead of
// anisotropic texture filtering (shading.texture_anisotropy = 1: on llvmpipe a third of a frame,
// invisible at reduced resolution), the fast shadow filter (shadow.quality = fast: fewer PCSS
// taps, noisier penumbrae) and skin's shadows filtered per pixel (shadow.skin_resolution = full:
// at so few pixels the half-size mask's extra pass over the skin costs more than it saves; the
// same shadows). Once refined, the viewport shows the same image as a full render of the look.
#pragma once
#include <vector>

namespace eyetooth {

class Look;

// The frame time interaction aims at: 30 frames per second, ms.
inline constexpr double kInteractionBudgetMs = 1000.0 / 30.0;
// The divisors per axis interaction frames use: 1 (full size, a fast GPU) .. 6 (a 36th of the
// pixels: llvmpipe at a 1280x720 viewport settles at 5, 256x144, ~28 ms); 2 before any frame
// was measured.
inline constexpr int kInteractionMinDivisor = 1;
inline constexpr int kInteractionMaxDivisor = 6;
inline constexpr int kInteractionStartDivisor = 2;

struct InteractionFrame {
  int width = 0, height = 0;  // render size; the viewport scales it up to its own
  int divisor = kInteractionStartDivisor;
};

// The look an interaction frame renders: `look` with shading.texture_anisotropy = 1,
// shadow.quality = fast and shadow.skin_resolution = full.
Look interactionLook(const Look& look);

// Adapts the divisor to the measured interaction frames: one step coarser when a frame misses
// kInteractionBudgetMs, one step finer when the finer frame (its render × (d / (d-1))^2, plus
// the rest) would still take at most 70 % of it. One step per frame, so a noisy frame moves it
// only once.
class InteractionScale {
public:
  InteractionFrame frame(int width, int height) const;  // the size to render (at least 1x1)
  // An interaction frame's render time, and the rest of its UI frame's work that does not scale
  // with the frame's pixels (the editor: the window's own drawing, ~6.5 ms at 1600x900 on
  // llvmpipe, timed before the buffer swap so that vsync's wait is not counted; 30 fps is the
  // window's). ms; NaN or negative render times are ignored, other times as 0.
  void record(double renderMs, double otherMs = 0.0);
  // Sets the divisor at once to the smallest one that a frame of `frameMs` at divisor
  // `atDivisor` predicts within kInteractionBudgetMs (time in proportion to the pixels),
  // clamped to kInteraction{Min,Max}Divisor, instead of one step per frame as record(): the
  // editor's warm-up frame at startup, so the first drag starts near the size it settles to.
  // NaN or negative times and divisors below 1 are ignored.
  void settle(double frameMs, int atDivisor);
  int divisor() const { return divisor_; }

private:
  int divisor_ = kInteractionStartDivisor;
};

// The refined frame's surface pass in bands (Renderer::beginFrame): row boundaries, bottom up
// (bands + 1 values from 0 to height, strictly increasing), for `bands` bands of about equal
// cost, from the last frame's bands of the same height: their boundaries `rows` (m + 1 values)
// and times `ms` (m values, each spread evenly over its band's rows). The eyes and the mouth
// cost several times the forehead per row, so bands equal in rows are not equal in time, and
// the dearest one was the editor's longest UI frame at rest. Equal rows when the measurement
// does not fit (another height, no time, wrong counts). No band has more than twice the rows of
// equal bands (a wrong guess, the band prior's or a measurement's, costs at most that). The
// renderer also passes the band prior's per-row costs (render/core/band_prior.h) as a
// measurement of one-row bands. `bands` is clamped to 1..height.
std::vector<int> equalCostBands(const std::vector<int>& rows, const std::vector<double>& ms, int height, int bands);

}  // namespace eyetooth
