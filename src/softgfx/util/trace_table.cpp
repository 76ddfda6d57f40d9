#include <softgfx/util/trace_table.h>

#include <algorithm>
#include <cmath>
#include <ostream>

#include <softgfx/util/error.h>
#include <softgfx/util/format.h>

namespace softgfx {

std::optional<std::size_t> TraceTable::find_column(std::string_view name) const {
  for (std::size_t i = 0; i < columns.size(); ++i)
    if (columns[i].name == name) return i;
  return std::nullopt;
}

std::size_t TraceTable::column(std::string_view name) const {
  const auto i = find_column(name);
  if (!i) fail("trace " + algorithm + ": no column '" + std::string(name) + "'");
  return *i;
}

const TraceValue& TraceTable::at(std::size_t row, std::string_view name) const {
  const std::size_t c = column(name);
  if (row >= rows.size())
    fail("trace " + algorithm + ": row " + std::to_string(row) + " is out of range (" + std::to_string(rows.size()) +
         " rows)");
  return rows[row].at(c);
}

const TraceValue* TraceTable::result(std::string_view name) const {
  for (const TraceResult& r : results)
    if (r.name == name) return &r.value;
  return nullptr;
}

namespace {

[[noreturn]] void wrong_kind(const char* wanted) { fail(std::string("trace value: not ") + wanted); }

bool is_number(const TraceValue& v) {
  return std::holds_alternative<long long>(v) || std::holds_alternative<double>(v);
}

std::string point_text(TracePoint p) {
  std::string s = "(";  // appended piecewise: GCC 12 mis-warns (-Wrestrict) on "(" + std::string&&
  s += format_number(p.x);
  s += ", ";
  s += format_number(p.y);
  s += ")";
  return s;
}

void write_json_real(std::ostream& out, double v) {
  if (std::isfinite(v))
    out << format_number(v);
  else
    out << "null";
}

void write_json_string(std::ostream& out, std::string_view s) {
  out << '"';
  for (char ch : s) {
    const auto c = static_cast<unsigned char>(ch);
    if (c == '"' || c == '\\') {
      out << '\\' << ch;
    } else if (c < 0x20) {
      const char* hex = "0123456789abcdef";
      out << "\\u00" << hex[c >> 4] << hex[c & 15];
    } else {
      out << ch;
    }
  }
  out << '"';
}

void write_json_value(std::ostream& out, const TraceValue& v) {
  if (const auto* i = std::get_if<long long>(&v)) {
    out << *i;
  } else if (const auto* r = std::get_if<double>(&v)) {
    write_json_real(out, *r);
  } else if (const auto* s = std::get_if<std::string>(&v)) {
    write_json_string(out, *s);
  } else if (const auto* p = std::get_if<TracePoint>(&v)) {
    out << '[';
    write_json_real(out, p->x);
    out << ',';
    write_json_real(out, p->y);
    out << ']';
  } else {
    out << "null";
  }
}

}  // namespace

bool is_none(const TraceValue& v) { return std::holds_alternative<TraceNone>(v); }

long long as_integer(const TraceValue& v) {
  if (const auto* i = std::get_if<long long>(&v)) return *i;
  wrong_kind("an integer");
}

double as_real(const TraceValue& v) {
  if (const auto* r = std::get_if<double>(&v)) return *r;
  if (const auto* i = std::get_if<long long>(&v)) return static_cast<double>(*i);
  wrong_kind("a number");
}

const std::string& as_text(const TraceValue& v) {
  if (const auto* s = std::get_if<std::string>(&v)) return *s;
  wrong_kind("a text");
}

TracePoint as_point(const TraceValue& v) {
  if (const auto* p = std::get_if<TracePoint>(&v)) return *p;
  wrong_kind("a point");
}

std::string trace_value_text(const TraceValue& v) {
  if (const auto* i = std::get_if<long long>(&v)) return std::to_string(*i);
  if (const auto* r = std::get_if<double>(&v)) return format_number(*r);
  if (const auto* s = std::get_if<std::string>(&v)) return *s;
  if (const auto* p = std::get_if<TracePoint>(&v)) return point_text(*p);
  return "-";
}

std::string trace_table_text(const TraceTable& t) {
  const std::size_t n = t.columns.size();
  std::vector<std::vector<std::string>> cells(t.rows.size());
  std::vector<std::size_t> width(n);
  std::vector<bool> numeric(n, true);  // right-aligned: every value a number (or none)
  for (std::size_t c = 0; c < n; ++c) width[c] = t.columns[c].name.size();
  for (std::size_t r = 0; r < t.rows.size(); ++r) {
    for (std::size_t c = 0; c < n; ++c) {
      const TraceValue& v = t.rows[r].at(c);
      cells[r].push_back(trace_value_text(v));
      width[c] = std::max(width[c], cells[r].back().size());
      if (!is_number(v) && !is_none(v)) numeric[c] = false;
    }
  }
  auto line = [&](auto&& cell) {
    std::string s;
    for (std::size_t c = 0; c < n; ++c) {
      const std::string& text = cell(c);
      const std::string pad(width[c] - text.size(), ' ');
      s += "  ";
      s += numeric[c] ? pad + text : text + (c + 1 < n ? pad : "");
    }
    return s + "\n";
  };
  std::string out = line([&](std::size_t c) -> const std::string& { return t.columns[c].name; });
  for (const auto& row : cells) out += line([&](std::size_t c) -> const std::string& { return row[c]; });
  return out;
}

void write_trace_row_json(std::ostream& out, const TraceTable& t, const TraceRow& row) {
  out << '{';
  bool first = true;
  for (std::size_t c = 0; c < t.columns.size(); ++c) {
    const TraceValue& v = row.at(c);
    if (t.columns[c].optional && is_none(v)) continue;
    if (!first) out << ',';
    first = false;
    write_json_string(out, t.columns[c].name);
    out << ':';
    write_json_value(out, v);
  }
  out << '}';
}

void write_trace_rows_json(std::ostream& out, const TraceTable& t) {
  out << '[';
  for (std::size_t r = 0; r < t.rows.size(); ++r) {
    if (r) out << ',';
    write_trace_row_json(out, t, t.rows[r]);
  }
  out << ']';
}

}  // namespace softgfx
