// Line scan conversion on the lattice: the DDA (Digital Differential Analyzer) and Bresenham's
// midpoint algorithm (J. E. Bresenham, "Algorithm for computer control of a digital plotter",
// IBM Systems Journal 4(1), 1965), in the contract's form: one pixel per step of the major axis
// (x when dx ≥ dy), both endpoints drawn, the octant-0 test d = 2·minor − major, NE when d > 0
// and E on a tie (d = 0), applied to the line walked from P0 towards P1.
#pragma once

#include <cstdint>
#include <optional>

#include <softgfx/raster2d/canvas.h>
#include <softgfx/raster2d/decision_trace.h>
#include <softgfx/raster2d/pixel.h>
#include <softgfx/util/enum_names.h>

namespace softgfx {

enum class LineAlgo { Bresenham, Dda };
inline constexpr EnumName<LineAlgo> kLineAlgoNames[] = {{LineAlgo::Bresenham, "bresenham"}, {LineAlgo::Dda, "dda"}};

// The pixels from p0 to p1 in drawing order (max(|dx|, |dy|) + 1 of them, no duplicates).
// With `trace`, one DecisionStep per step after the first pixel.  Coordinates must lie within
// ±kMaxLineCoordinate (checked: an Error beyond it).
PixelList bresenham_line(Pixel p0, Pixel p1, DecisionTrace* trace = nullptr);
// Incremental floating-point DDA: the minor coordinate advances by the slope each step
// (compensated summation, so its error does not grow with the length) and is rounded half up;
// every pixel is within 0.5 of the ideal line along the minor axis.  Trace: d is the minor
// coordinate accumulated before rounding, increment the slope added each step (the table's
// y_real / x_real and increment, named by dda_trace_name).
PixelList dda_line(Pixel p0, Pixel p1, DecisionTrace* trace = nullptr);
// The names of the DDA trace's values: DdaXMajor (y accumulated) when |dx| ≥ |dy|, else DdaYMajor.
DecisionName dda_trace_name(Pixel p0, Pixel p1);
PixelList line_pixels(LineAlgo algo, Pixel p0, Pixel p1, DecisionTrace* trace = nullptr);

// Endpoint range accepted by the line routines (keeps every decision product inside 64 bits).
inline constexpr int kMaxLineCoordinate = 1 << 29;

// Draws the Bresenham line onto the canvas, limited to its scissor rectangle.  Scissor mode
// walks the whole line and tests each pixel; Analytic mode first cuts the step range down to
// the part inside the rectangle and restarts Bresenham there with the decision variable it
// would have had (d_i = 2·minor·(i+1) − major·(2·v_i + 1)), so both modes write exactly the
// same pixels.
void draw_bresenham_line(Canvas& canvas, Pixel p0, Pixel p1, Rgba8 color,
                         ClipMode mode = ClipMode::Analytic);
void draw_dda_line(Canvas& canvas, Pixel p0, Pixel p1, Rgba8 color);

// The analytic clip of a Bresenham line against a rectangle: the steps first..last (0 = p0,
// max(|dx|,|dy|) = p1) whose pixels lie in `rect`, or nullopt when none does.  Exposed for
// tests and for clients that walk the line themselves.
struct StepRange {
  long long first = 0, last = -1;
};
std::optional<StepRange> clip_bresenham_steps(Pixel p0, Pixel p1, const LatticeRect& rect);

// The pixel Bresenham's line from p0 to p1 reaches after `step` steps (closed form of the walk:
// minor offset v = ceil((2·minor·step − major) / (2·major)), i.e. the nearest lattice value with
// ties toward p0's side).
Pixel bresenham_pixel_at(Pixel p0, Pixel p1, long long step);

}  // namespace softgfx
