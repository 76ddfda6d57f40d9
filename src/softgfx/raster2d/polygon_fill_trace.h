// The trace of the scan-line polygon fill (`fill polygon --trace`), recorded by PolygonFiller as
// it fills: the edge table (per non-horizontal edge its y range, x at ymin, 1/m and direction)
// and, scan line by scan line, the active-edge list sorted by crossing, the spans filled between
// crossings and each edge's x on the next line (x += 1/m).  The rows of a large polygon are
// capped: past `limit` rows of a table the rest are counted but not kept.
#pragma once

#include <cstddef>
#include <span>
#include <vector>

#include <softgfx/math/vec.h>
#include <softgfx/raster2d/polygon_fill.h>
#include <softgfx/util/trace_table.h>

namespace softgfx {

// One edge-table entry (the order is the table's: by first scan line).
struct FillTraceEdge {
  double ymin = 0, ymax = 0;  // the edge's end points' y (ymin < ymax; horizontal edges have none)
  double x_at_ymin = 0;       // x of the lower end point
  double inv_slope = 0;       // 1/m = Δx/Δy, the step of x from one scan line to the next
  int winding = 0;            // +1 for an edge drawn upward, −1 downward (nonzero rule)
  int first_line = 0, last_line = 0;  // the scan lines ymin ≤ y < ymax: ceil(ymin) .. ceil(ymax) − 1
  double x_first = 0;         // x on the first scan line: x_at_ymin + (first_line − ymin)·(1/m)
};

// One entry of a scan line: a crossing of the active-edge list (in sorted order), or a span.
struct FillTraceEntry {
  int y = 0;
  bool span = false;
  // crossing:
  int edge = 0;             // its index in the edge table
  double x = 0;             // the edge's x on this line (incremental)
  int pixel = 0;            // the first pixel centre at or right of x (decided exactly)
  int winding = 0;          // the edge's direction
  int after = 0;            // crossings so far (evenodd) or the winding sum (nonzero), this one included
  bool leaves = false;      // the edge's last scan line: it leaves the list
  double next_x = 0;        // else x + 1/m, its x on the next line
  // span:
  int first = 0, last = 0;  // pixels first..last of row y filled
};

struct PolygonFillTrace {
  FillRule rule = FillRule::EvenOdd;
  std::size_t limit = 5000;  // rows kept per table
  std::vector<FillTraceEdge> edges;
  std::vector<FillTraceEntry> entries;
  std::size_t edge_count = 0, entry_count = 0;  // rows of the whole trace (above `limit`: cut)
  bool cut() const { return edge_count > edges.size() || entry_count > entries.size(); }
};

// The spans of fill_polygon_spans (the same input checks, the same result) and their trace.
std::vector<Span> fill_polygon_spans_traced(std::span<const Vec2> vertices, FillRule rule, PolygonFillTrace& trace,
                                            std::size_t max_pixels = 10'000'000);

// The edge table: edge (0, 1, ...), ymin, ymax, x_at_ymin, inv_slope, winding, first_line,
// last_line, x_first.
TraceTable polygon_fill_edge_table(const PolygonFillTrace& trace);
// The scan lines: y, entry ("crossing" or "span"), then for crossings (optional columns) edge,
// x, pixel, winding, count (evenodd) or winding_sum (nonzero), next_x (none where the edge
// leaves the list), and for spans first, last.
TraceTable polygon_fill_scan_table(const PolygonFillTrace& trace);

}  // namespace softgfx
