// A 2D point as a cell of a trace table (the clippers' traces show endpoints and crossings).
#pragma once

#include <softgfx/math/vec.h>
#include <softgfx/util/trace_table.h>

namespace softgfx {

inline TracePoint trace_point(Vec2 p) { return {p.x, p.y}; }

}  // namespace softgfx
