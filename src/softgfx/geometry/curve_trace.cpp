// The curve construction tables (see curve_trace.h): one row per point of de Casteljau's triangle or
// of de Boor's levels, in the order the algorithm computes the levels.
#include <softgfx/geometry/curve_trace.h>

#include <string>

namespace softgfx {
namespace {

void add_coordinates(std::vector<TraceColumn>& columns, bool three_d, const std::string& of) {
  columns.push_back({"x", "x of " + of});
  columns.push_back({"y", "y of " + of});
  if (three_d) columns.push_back({"z", "z of " + of});
}

void push_coordinates(TraceRow& row, Vec3 p, bool three_d) {
  row.emplace_back(p.x);
  row.emplace_back(p.y);
  if (three_d) row.emplace_back(p.z);
}

}  // namespace

TraceTable de_casteljau_table(const std::vector<std::vector<Vec3>>& levels, double t, bool three_d) {
  TraceTable table;
  table.algorithm = "de casteljau";
  table.columns = {{"r", "the level: 0 the control points, n the curve's point"},
                   {"i", "the index of P_i^r, 0..n - r"}};
  add_coordinates(table.columns, three_d, "P_i^r = (1 - t) P_i^(r-1) + t P_(i+1)^(r-1)");
  for (std::size_t r = 0; r < levels.size(); ++r)
    for (std::size_t i = 0; i < levels[r].size(); ++i) {
      TraceRow row{static_cast<long long>(r), static_cast<long long>(i)};
      push_coordinates(row, levels[r][i], three_d);
      table.rows.push_back(std::move(row));
    }
  table.results = {{"t", t}};
  return table;
}

TraceTable de_boor_table(const DeBoorTrace& trace, int degree, bool three_d) {
  TraceTable table;
  table.algorithm = "de boor";
  const std::string k = std::to_string(degree);
  table.columns = {{"r", "the level: 0 the control points P_(s-K)..P_s, K the curve's point"},
                   {"i", "the index of d_i^r, s - K + r..s"},
                   {"t_i", "the knot t_i", true},
                   {"t_i+K+1-r", "the knot t_(i+K+1-r) (K = " + k + ")", true},
                   {"alpha", "(t - t_i)/(t_(i+K+1-r) - t_i)", true}};
  add_coordinates(table.columns, three_d, "d_i^r = (1 - alpha) d_(i-1)^(r-1) + alpha d_i^(r-1)");
  for (const DeBoorPoint& p : trace.points) {
    const bool combined = p.r > 0;
    const TraceValue none{TraceNone{}};
    TraceRow row{static_cast<long long>(p.r), static_cast<long long>(p.i), combined ? TraceValue(p.t_lo) : none,
                 combined ? TraceValue(p.t_hi) : none, combined ? TraceValue(p.alpha) : none};
    push_coordinates(row, p.point, three_d);
    table.rows.push_back(std::move(row));
  }
  table.results = {{"t", trace.t}, {"span", static_cast<long long>(trace.span)}};
  return table;
}

}  // namespace softgfx
