// The trace tables of the library (util/trace_table.h) in the CLI's JSON: one object per row,
// keys in nlohmann's sorted order, TraceNone as null or, in an optional column, no key.
#pragma once

#include <nlohmann/json.hpp>

#include <softgfx/util/trace_table.h>

namespace softgfx::cli {

// How a command writes a real of a column (draw: integral values as integers; clip: doubles).
using TraceRealJson = nlohmann::json (*)(const TraceColumn& column, double v);

// One row; points as [x, y] with negative zeros written as 0.
nlohmann::json trace_row_json(const TraceTable& t, const TraceRow& row, TraceRealJson real);
// Every row, as an array.
nlohmann::json trace_rows_json(const TraceTable& t, TraceRealJson real);

}  // namespace softgfx::cli
