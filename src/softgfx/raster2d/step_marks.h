// Step numbers and tested midpoints of the teaching algorithms, for the teaching view's
// --steps and --midpoints: each step of a decision trace chose one of two candidate pixels by
// the sign of the decision variable at the midpoint M between them (Bresenham / the midpoint
// line: M = P + major + ½·minor; the midpoint circle, octant x ≤ y: M = (x + 1, y − ½); the
// midpoint ellipse: (x + 1, y − ½) in region 1, (x + ½, y − 1) in region 2, P the pixel before).
// Invariants: step k is the trace's row k (the trace table's step column); the start pixel,
// which no decision chose, is step 0.
#pragma once

#include <optional>
#include <vector>

#include <softgfx/math/vec.h>
#include <softgfx/raster2d/decision_trace.h>
#include <softgfx/raster2d/pixel.h>

namespace softgfx {

struct StepMark {
  Pixel pixel;
  int step = 0;
  std::optional<Vec2> midpoint;  // lattice coordinates of the midpoint this step tested
};

// Numbers only (the DDA line, the explicit and polygon circles): row k is step k, from 1.
std::vector<StepMark> numbered_steps(const DecisionTrace& trace);
// Bresenham's line from p0 to p1 (the trace of bresenham_line): p0 is step 0.
std::vector<StepMark> line_steps(Pixel p0, Pixel p1, const DecisionTrace& trace);
// The midpoint circle about c of radius r (trace of midpoint_circle): (c.x, c.y + r) is step 0.
std::vector<StepMark> circle_steps(Pixel c, int r, const DecisionTrace& trace);
// The midpoint ellipse about c with semi-axis b along y (trace of midpoint_ellipse): (c.x, c.y + b)
// is step 0; the finishing points of a flat ellipse tested no midpoint.
std::vector<StepMark> ellipse_steps(Pixel c, int b, const DecisionTrace& trace);

}  // namespace softgfx
