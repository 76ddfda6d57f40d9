// Traces as data: the per-step table of a teaching algorithm (Bresenham's decisions, the
// outcodes of Cohen–Sutherland, ...) as rows of named values, which every front end shows in its
// own way.  Invariant: every row has one value per column, in the columns' order.
#pragma once

#include <cstddef>
#include <iosfwd>
#include <optional>
#include <string>
#include <string_view>
#include <variant>
#include <vector>

namespace softgfx {

// A 2D point in a trace (an endpoint, an intersection, a normal).
struct TracePoint {
  double x = 0, y = 0;
  friend bool operator==(const TracePoint&, const TracePoint&) = default;
};

// No value in this row (a step that tested no decision, a boundary parallel to the segment).
struct TraceNone {
  friend bool operator==(const TraceNone&, const TraceNone&) = default;
};

// One cell: none, an integer, a real, a text or a point.
using TraceValue = std::variant<TraceNone, long long, double, std::string, TracePoint>;
using TraceRow = std::vector<TraceValue>;

struct TraceColumn {
  std::string name;       // the key front ends use: "x", "d", "code0", "t_enter"
  std::string meaning;    // one line for legends: "the decision variable tested"
  // An optional column applies to some rows only: a row without it has TraceNone there, which
  // JSON leaves out instead of writing null (the boundary of a Cohen–Sutherland "accept").
  bool optional = false;
};

// A value the algorithm ends with, after its rows (Liang–Barsky's final t_enter and t_leave).
struct TraceResult {
  std::string name;
  TraceValue value;
};

struct TraceTable {
  std::string algorithm;  // "bresenham", "midpoint circle", "cohen-sutherland", ...
  std::vector<TraceColumn> columns;
  std::vector<TraceRow> rows;
  std::vector<TraceResult> results;

  // The index of the column `name`; nullopt if there is none.
  std::optional<std::size_t> find_column(std::string_view name) const;
  // The same, an Error when the table has no such column.
  std::size_t column(std::string_view name) const;
  // The value at `row` of the column `name` (Error for an unknown column or row).
  const TraceValue& at(std::size_t row, std::string_view name) const;
  // The result `name`; nullptr if the table has none of that name.
  const TraceValue* result(std::string_view name) const;
};

// Typed reads of a cell; each is an Error when the value holds another kind (as_real also reads
// an integer).
bool is_none(const TraceValue& v);
long long as_integer(const TraceValue& v);
double as_real(const TraceValue& v);
const std::string& as_text(const TraceValue& v);
TracePoint as_point(const TraceValue& v);

// ---- formatting helpers for front ends ----------------------------------------------------

// A cell as text: integers in decimal, reals in their shortest round-trip form (format_number),
// points as "(x, y)", none as "-".
std::string trace_value_text(const TraceValue& v);

// The table as fixed-width text: a header line of column names, then one line per row, each
// line indented by two spaces, columns two spaces apart; numbers right-aligned, the rest left.
std::string trace_table_text(const TraceTable& t);

// One row as a JSON object, keys in column order: integers as integers, reals in their shortest
// round-trip form (non-finite ones as null), texts as strings, points as [x, y], none as null
// (left out in an optional column).
void write_trace_row_json(std::ostream& out, const TraceTable& t, const TraceRow& row);
// All rows as a JSON array of those objects.
void write_trace_rows_json(std::ostream& out, const TraceTable& t);

}  // namespace softgfx
