// The scan-line fill's trace as tables (see polygon_fill_trace.h).
#include <softgfx/raster2d/polygon_fill_trace.h>

#include <string>

namespace softgfx {

TraceTable polygon_fill_edge_table(const PolygonFillTrace& trace) {
  TraceTable t;
  t.algorithm = "edge table";
  t.columns = {{"edge", "0, 1, ...: the non-horizontal edges, sorted by first scan line"},
               {"ymin", "the lower end point's y"},
               {"ymax", "the upper end point's y (the edge covers scan lines ymin <= y < ymax)"},
               {"x_at_ymin", "the lower end point's x"},
               {"inv_slope", "1/m = dx/dy, added to x from one scan line to the next"},
               {"winding", "+1 for an edge drawn upward, -1 downward"},
               {"first_line", "ceil(ymin), the first scan line"},
               {"last_line", "ceil(ymax) - 1, the last scan line"},
               {"x_first", "x on the first scan line: x_at_ymin + (first_line - ymin) * inv_slope"}};
  for (std::size_t i = 0; i < trace.edges.size(); ++i) {
    const FillTraceEdge& e = trace.edges[i];
    t.rows.push_back({static_cast<long long>(i), e.ymin, e.ymax, e.x_at_ymin, e.inv_slope,
                      static_cast<long long>(e.winding), static_cast<long long>(e.first_line),
                      static_cast<long long>(e.last_line), e.x_first});
  }
  return t;
}

TraceTable polygon_fill_scan_table(const PolygonFillTrace& trace) {
  const bool even_odd = trace.rule == FillRule::EvenOdd;
  TraceTable t;
  t.algorithm = "scan lines";
  t.columns = {{"y", "the scan line"},
               {"entry", "crossing (an edge of the active-edge list, in sorted order) or span (pixels filled)"},
               {"edge", "the crossing's edge-table index", true},
               {"x", "the edge's x on this scan line", true},
               {"pixel", "the first pixel centre at or right of x", true},
               {"winding", "the edge's direction, +1 up or -1 down", true},
               even_odd ? TraceColumn{"count", "crossings so far on this line: inside after an odd count", true}
                        : TraceColumn{"winding_sum", "the winding number after this crossing: inside when not 0", true},
               {"next_x", "x + 1/m, the edge's x on the next scan line (none: the edge leaves the list)", true},
               {"first", "the span's first pixel", true},
               {"last", "the span's last pixel", true}};
  const TraceValue none = TraceNone{};
  for (const FillTraceEntry& e : trace.entries) {
    const auto y = static_cast<long long>(e.y);
    if (e.span) {
      t.rows.push_back({y, std::string("span"), none, none, none, none, none, none, static_cast<long long>(e.first),
                        static_cast<long long>(e.last)});
    } else {
      t.rows.push_back({y, std::string("crossing"), static_cast<long long>(e.edge), e.x, static_cast<long long>(e.pixel),
                        static_cast<long long>(e.winding), static_cast<long long>(e.after),
                        e.leaves ? none : TraceValue(e.next_x), none, none});
    }
  }
  return t;
}

}  // namespace softgfx
