#include "cmd/trace_json.h"

namespace softgfx::cli {
namespace {

nlohmann::json value_json(const TraceColumn& c, const TraceValue& v, TraceRealJson real) {
  if (const auto* i = std::get_if<long long>(&v)) return *i;
  if (const auto* r = std::get_if<double>(&v)) return real(c, *r);
  if (const auto* s = std::get_if<std::string>(&v)) return *s;
  if (const auto* p = std::get_if<TracePoint>(&v))
    return nlohmann::json::array({p->x == 0 ? 0.0 : p->x, p->y == 0 ? 0.0 : p->y});
  return nullptr;
}

}  // namespace

nlohmann::json trace_row_json(const TraceTable& t, const TraceRow& row, TraceRealJson real) {
  nlohmann::json j = nlohmann::json::object();
  for (std::size_t c = 0; c < t.columns.size(); ++c) {
    const TraceValue& v = row.at(c);
    if (t.columns[c].optional && is_none(v)) continue;
    j[t.columns[c].name] = value_json(t.columns[c], v, real);
  }
  return j;
}

nlohmann::json trace_rows_json(const TraceTable& t, TraceRealJson real) {
  nlohmann::json a = nlohmann::json::array();
  for (const TraceRow& row : t.rows) a.push_back(trace_row_json(t, row, real));
  return a;
}

}  // namespace softgfx::cli
