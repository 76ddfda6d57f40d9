// The per-step decision table of the teaching algorithms (`draw ... --trace`): for every step
// the pixel it chose, the decision variable it tested to choose it and the name of the move.
#pragma once

#include <string>
#include <string_view>
#include <vector>

#include <softgfx/util/trace_table.h>

namespace softgfx {

struct DecisionStep {
  int x = 0, y = 0;          // the lattice point this step produced (absolute coordinates)
  double d = 0;              // the decision variable tested to produce it (exact: integers or quarters)
  bool has_d = true;         // false for points no decision produced (the flat ellipse's finish)
  std::string_view step;     // the move in the algorithm's own frame: "E"/"NE", "E"/"SE", "S"/"SE"
  std::string_view move;     // the same move as a compass direction on the lattice ("N", "SW", ...)
  int region = 0;            // ellipse: region 1 or 2 of the midpoint algorithm; 0 elsewhere
};

using DecisionTrace = std::vector<DecisionStep>;

// The notes' name of the decision variable: d (lines, explicit and polygon circle), h (midpoint
// circle), d1 or d2 by region (midpoint ellipse).  The table always has d, and the value again
// under that name.
enum class DecisionName { D, H, Regions };

// The trace as data.  Columns: x, y (the pixel chosen), d (the decision variable; none where no
// decision produced the point), then h (DecisionName::H) or d1 and d2 (DecisionName::Regions;
// optional, each in the rows of its region), then step, move (optional: missing where a step has no compass move), and
// region (DecisionName::Regions).  `algorithm` names the table ("bresenham", "midpoint ellipse").
TraceTable decision_trace_table(const DecisionTrace& trace, std::string algorithm, DecisionName name);
// The same in parts, for front ends that stream a long trace (a line across the coordinate range
// has 2·10^6 steps): the columns without rows, and the row of one step.
TraceTable decision_trace_header(std::string algorithm, DecisionName name);
TraceRow decision_trace_row(const DecisionStep& step, DecisionName name);
// The same into `row`, reusing its storage (one row per step without an allocation each).
void decision_trace_row(const DecisionStep& step, DecisionName name, TraceRow& row);

}  // namespace softgfx
