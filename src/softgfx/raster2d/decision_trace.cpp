#include <softgfx/raster2d/decision_trace.h>

#include <utility>

namespace softgfx {

TraceTable decision_trace_header(std::string algorithm, DecisionName name) {
  TraceTable t;
  t.algorithm = std::move(algorithm);
  t.columns = {{"x", "the x of the lattice point this step chose"},
               {"y", "the y of the lattice point this step chose"},
               {"d", "the decision variable tested to choose it"}};
  if (name == DecisionName::H) t.columns.push_back({"h", "d under the notes' name h (midpoint circle)"});
  if (name == DecisionName::Regions) {
    t.columns.push_back({"d1", "d in region 1 (midpoint ellipse)", true});
    t.columns.push_back({"d2", "d in region 2 (midpoint ellipse)", true});
  }
  t.columns.push_back({"step", "the move in the algorithm's own frame (E/NE, E/SE, S/SE)"});
  t.columns.push_back({"move", "the same move as a compass direction on the lattice", true});
  if (name == DecisionName::Regions) t.columns.push_back({"region", "region 1 or 2 of the midpoint ellipse"});
  return t;
}

void decision_trace_row(const DecisionStep& s, DecisionName name, TraceRow& row) {
  const TraceValue d = s.has_d ? TraceValue(s.d) : TraceValue(TraceNone{});
  row.resize(name == DecisionName::D ? 5 : name == DecisionName::H ? 6 : 8);
  std::size_t i = 0;
  row[i++] = static_cast<long long>(s.x);
  row[i++] = static_cast<long long>(s.y);
  row[i++] = d;
  if (name == DecisionName::H) row[i++] = d;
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
