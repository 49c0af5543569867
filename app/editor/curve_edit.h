// Control-point editing for Curve parameters, kept out of the widget so a CPU
// test covers it. Invariants after every call: x strictly increasing (at least
// kCurveMinGap apart), every point in [0,1]^2, kCurveMinPoints..kCurveMaxPoints.
#pragma once
#include "render/core/params.h"

namespace eyetooth::editor {

constexpr int kCurveMinPoints = 2;
constexpr int kCurveMaxPoints = 64;
constexpr float kCurveMinGap = 1e-3f;  // smallest x distance between neighbours

// Inserts (x, y) clamped to [0,1]^2; returns its index, or -1 when the curve is
// full or a point already sits within kCurveMinGap of x.
int curveInsert(Curve& c, glm::vec2 p);
// Moves point i towards p, clamped to [0,1] in y and between its neighbours in
// x; returns the index (unchanged: order is kept, points never swap).
int curveMove(Curve& c, int i, glm::vec2 p);
// Removes point i; false when it would leave fewer than kCurveMinPoints.
bool curveDelete(Curve& c, int i);
// Index of the point nearest to p within `radius` (same units as p), or -1.
int curveHit(const Curve& c, glm::vec2 p, glm::vec2 scale, float radius);
// Repairs any curve to the invariants (sorts, clamps, drops duplicates, pads
// to two points): for values that came from elsewhere.
void curveSanitize(Curve& c);

}  // namespace eyetooth::editor
