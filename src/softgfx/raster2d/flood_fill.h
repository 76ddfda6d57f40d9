// Seed fill and boundary fill (the notes' area fill "from a point (seed)"), span-based with an
// explicit stack in the manner of Smith (1979) and Heckbert ("A Seed Fill Algorithm", Graphics
// Gems, 1990): each popped entry scans one row range, fills the maximal runs it finds and pushes
// the rows above and below (only the parts not already known to be outside for the row it came
// from).  No recursion: the stack lives on the heap and holds O(number of runs) entries, so any
// region a canvas can hold (16384² included) fills without overflowing anything.
//   Seed (flood) fill: the connected region of pixels with the seed's colour takes the new colour.
//   Boundary fill: the connected region of pixels that are neither the boundary colour nor already
//   the fill colour (the textbook test `c ≠ boundary && c ≠ fill`) takes the fill colour.
// Connectivity 4 joins pixels sharing an edge, 8 also those sharing a corner.
#pragma once

#include <cstddef>
#include <string_view>
#include <vector>

#include <softgfx/raster2d/canvas.h>
#include <softgfx/raster2d/pattern_fill.h>
#include <softgfx/raster2d/polygon_fill.h>
#include <softgfx/util/enum_names.h>
#include <softgfx/util/trace_table.h>

namespace softgfx {

enum class Connectivity { Four = 4, Eight = 8 };
inline constexpr EnumName<Connectivity> kConnectivityNames[] = {{Connectivity::Four, "4"}, {Connectivity::Eight, "8"}};

// Rows of packed pixels: row r starts at data + r·stride.  The fills only use adjacency, so the
// same code serves a Canvas (row = lattice y, y up) and an image (row 0 at the top).
struct PixelGrid {
  Rgba8* data = nullptr;
  int width = 0, height = 0;
  std::ptrdiff_t stride = 0;

  static PixelGrid of(Canvas& c) { return {c.data(), c.width(), c.height(), c.stride()}; }
  Rgba8* row(int r) const { return data + static_cast<std::ptrdiff_t>(r) * stride; }
};

// The visiting order of a span fill (`fill flood --trace`): every range popped from the stack,
// every run filled and every range pushed, with the stack's size after it.  A huge region has
// millions of steps: past `limit` steps the rest are counted, not kept, so the trace's memory is
// bounded whatever the region.
struct FloodTraceStep {
  std::string_view action;  // "fill" (a run), "push" (a range of a neighbouring row), "pop", "skip" (popped, row outside)
  int row = 0, x_first = 0, x_last = 0;
  int dy = 0;               // push/pop: the direction the range continues in (+1: rows increasing)
  std::size_t stack = 0;    // entries on the stack after this step
};

struct FloodTrace {
  std::size_t limit = 5000;
  std::vector<FloodTraceStep> steps;
  std::size_t count = 0;  // steps of the whole fill
  bool cut() const { return count > steps.size(); }
};

// The trace as data: step (1, 2, ...), action, y, x_first, x_last, dy (optional: push and pop),
// stack.  Rows are the grid's; with `flip_height` > 0 they are named as an image's instead
// (row flip_height − 1 − r, and dy reversed): a Canvas's rows go up, an image's go down.
TraceTable flood_trace_table(const FloodTrace& trace, int flip_height = 0);

struct FloodResult {
  std::size_t pixels = 0;  // pixels that changed region membership (were filled)
  std::size_t runs = 0;    // maximal runs filled
};

// (x, y) is a (column, row) of the grid; outside it is an Error.  Filling with the colour the
// region already has changes nothing (0 pixels).
// With `trace`, the visiting order is recorded (the result is the same).
FloodResult seed_fill(PixelGrid g, int x, int y, Rgba8 fill, Connectivity conn = Connectivity::Four,
                      FloodTrace* trace = nullptr);
FloodResult boundary_fill(PixelGrid g, int x, int y, Rgba8 boundary, Rgba8 fill,
                          Connectivity conn = Connectivity::Four, FloodTrace* trace = nullptr);

// The region the seed fill would change, as spans (row, first, last) sorted by row then column,
// without changing the grid (uses a visited mask).  For pattern fills and for inspection.
std::vector<Span> seed_region(const PixelGrid& g, int x, int y, Connectivity conn = Connectivity::Four,
                              FloodTrace* trace = nullptr);

// Seed fill with a pattern instead of a colour (the tile may contain the region's own colour, so
// the region is found first, then painted).  (x, y) is a canvas lattice point.
FloodResult seed_fill_pattern(Canvas& canvas, int x, int y, const Pattern& pattern,
                              Connectivity conn = Connectivity::Four, FloodTrace* trace = nullptr);

}  // namespace softgfx
