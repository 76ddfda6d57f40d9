// The per-step table of the teaching scan-conversion algorithms (`draw ... --trace`): for every
// step the pixel it chose, the value it computed to choose it (a decision variable, or the exact
// coordinate for the DDA and the explicit circle) and the name of the move.
#pragma once

#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

#include <softgfx/util/trace_table.h>

namespace softgfx {

struct DecisionStep {
  std::int64_t x = 0, y = 0;  // the lattice point this step produced (absolute coordinates, as Pixel)
  // The value computed to produce it: the decision variable tested (exact: integers or quarters);
  // DDA: the accumulated minor coordinate before rounding; explicit circle: √(R² − x²).
  double d = 0;
  double increment = 0;      // DDA: the slope added to the minor coordinate each step
  std::string_view step;     // the move in the algorithm's own frame: "E"/"NE", "E"/"SE", "S"/"SE"
  std::string_view move;     // the same move as a compass direction on the lattice ("N", "SW", ...)
  int region = 0;            // ellipse: region 1 or 2 of the midpoint algorithm; 0 elsewhere
  bool has_d = true;         // false for points no decision produced (the flat ellipse's finish)
};

using DecisionTrace = std::vector<DecisionStep>;

// The notes' names of the values in the table: d (Bresenham's line), h (midpoint circle), d1 or
// d2 by region (midpoint ellipse), the accumulated y (x-major DDA) or x (y-major DDA) with its
// increment, the exact y of the explicit circle, and the vertex angle of the polygon circle (which
// tests no decision: its d is that angle).
enum class DecisionName { D, H, Regions, DdaXMajor, DdaYMajor, Explicit, Polygon };

// The trace as data.  Columns: x, y (the pixel chosen), then by name
//   D:        d (the decision variable)
//   H:        d, h (the same value under the notes' name)
//   Regions:  d (none where no decision produced the point), d1 and d2 (optional, each in the
//             rows of its region)
//   DdaXMajor / DdaYMajor: y_real / x_real (the minor coordinate accumulated before rounding),
//             increment (Δy/Δx or Δx/Δy, added each step)
//   Explicit: y_real (√(R² − x²), which y rounds)
//   Polygon:  d (the vertex angle 360k/N in degrees: no decision is tested), angle (the same value
//             under its own name)
// then step, move (optional: missing where a step has no compass move), and region (Regions).
// `algorithm` names the table ("bresenham", "midpoint ellipse").
TraceTable decision_trace_table(const DecisionTrace& trace, std::string algorithm, DecisionName name);
// The same in parts, for front ends that stream a long trace (a line across the coordinate range
// has 2·10^6 steps): the columns without rows, and the row of one step.
TraceTable decision_trace_header(std::string algorithm, DecisionName name);
TraceRow decision_trace_row(const DecisionStep& step, DecisionName name);
// The same into `row`, reusing its storage (one row per step without an allocation each).
void decision_trace_row(const DecisionStep& step, DecisionName name, TraceRow& row);

}  // namespace softgfx
