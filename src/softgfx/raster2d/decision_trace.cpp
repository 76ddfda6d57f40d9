#include <softgfx/raster2d/decision_trace.h>

#include <cmath>
#include <utility>

namespace softgfx {

TraceTable decision_trace_header(std::string algorithm, DecisionName name) {
  TraceTable t;
  t.algorithm = std::move(algorithm);
  t.columns = {{"x", "the x of the lattice point this step chose"},
               {"y", "the y of the lattice point this step chose"}};
  switch (name) {
    case DecisionName::D: t.columns.push_back({"d", "the decision variable tested to choose it"}); break;
    case DecisionName::H:
      t.columns.push_back({"d", "the decision variable tested to choose it"});
      t.columns.push_back({"h", "d under the notes' name h (midpoint circle)"});
      break;
    case DecisionName::Regions:
      t.columns.push_back({"d", "the decision variable tested to choose it"});
      t.columns.push_back({"d1", "d in region 1 (midpoint ellipse)", true});
      t.columns.push_back({"d2", "d in region 2 (midpoint ellipse)", true});
      break;
    case DecisionName::DdaXMajor:
      t.columns.push_back({"y_real", "y0 + i*m, the y accumulated before rounding (y = round half up)"});
      t.columns.push_back({"d", "y_real - y, what the rounding decided away (in [-1/2, 1/2))"});
      t.columns.push_back({"increment", "m = dy/dx, added to y_real each step"});
      break;
    case DecisionName::DdaYMajor:
      t.columns.push_back({"x_real", "x0 + i*m, the x accumulated before rounding (x = round half up)"});
      t.columns.push_back({"d", "x_real - x, what the rounding decided away (in [-1/2, 1/2))"});
      t.columns.push_back({"increment", "m = dx/dy, added to x_real each step"});
      break;
    case DecisionName::Polygon:
      // The polygon circle decides nothing: each row is a vertex, and the value it computed is the
      // vertex's angle (the d key stays, as in every decision table).
      t.columns.push_back({"d", "the vertex angle 360k/N in degrees (the polygon circle tests no decision)"});
      t.columns.push_back({"angle", "the vertex angle 360k/N in degrees: vertex k = round(centre + R (cos, sin))"});
      break;
    case DecisionName::Explicit:
      t.columns.push_back({"y_real", "sqrt(R^2 - x^2), which y rounds"});
      t.columns.push_back({"d", "y_real - y, what the rounding decided away (in [-1/2, 1/2])"});
      break;
  }
  t.columns.push_back({"step", "the move in the algorithm's own frame (E/NE, E/SE, S/SE; gap: the column skips rows)"});
  t.columns.push_back({"move", "the same move as a compass direction on the lattice", true});
  if (name == DecisionName::Regions) t.columns.push_back({"region", "region 1 or 2 of the midpoint ellipse"});
  return t;
}

void decision_trace_row(const DecisionStep& s, DecisionName name, TraceRow& row) {
  const TraceValue d = s.has_d ? TraceValue(s.d) : TraceValue(TraceNone{});
  const bool dda = name == DecisionName::DdaXMajor || name == DecisionName::DdaYMajor;
  const bool rounded = dda || name == DecisionName::Explicit;
  const bool twice = name == DecisionName::H || name == DecisionName::Polygon;  // d under a second name
  row.resize(twice ? 6 : dda ? 7 : name == DecisionName::Regions ? 8 : rounded ? 6 : 5);
  std::size_t i = 0;
  row[i++] = static_cast<long long>(s.x);
  row[i++] = static_cast<long long>(s.y);
  row[i++] = d;
  if (twice) row[i++] = d;
  // The rounding algorithms decide by rounding the ideal coordinate: their decision variable is
  // what that rounding removed (a tie is d = -1/2).
  // (y_real is the value rounded half up, relative to the circle's centre for the explicit
  // circle, so the rounded value is floor(y_real + 1/2) in both frames.)
  if (rounded) row[i++] = s.has_d ? TraceValue(s.d - std::floor(s.d + 0.5)) : TraceValue(TraceNone{});
  if (dda) row[i++] = s.increment;
  if (name == DecisionName::Regions) {
    row[i++] = s.region == 1 ? d : TraceValue(TraceNone{});
    row[i++] = s.region == 1 ? TraceValue(TraceNone{}) : d;
  }
  row[i++] = std::string(s.step);
  row[i++] = s.move.empty() ? TraceValue(TraceNone{}) : TraceValue(std::string(s.move));
  if (name == DecisionName::Regions) row[i++] = static_cast<long long>(s.region);
}

TraceRow decision_trace_row(const DecisionStep& s, DecisionName name) {
  TraceRow row;
  decision_trace_row(s, name, row);
  return row;
}

TraceTable decision_trace_table(const DecisionTrace& trace, std::string algorithm, DecisionName name) {
  TraceTable t = decision_trace_header(std::move(algorithm), name);
  t.rows.reserve(trace.size());
  for (const DecisionStep& s : trace) t.rows.push_back(decision_trace_row(s, name));
  return t;
}

}  // namespace softgfx
