// The traces of the polygon clippers (`clip polygon --trace`), recorded by the algorithms of
// clip_polygon.h as they run, and their tables (util/trace_table.h).  Sutherland–Hodgman: per
// boundary every vertex pair s → p with its case and crossing, and the polygon each pass leaves.
// Weiler–Atherton: the intersection vertices labelled entry/exit, the subject and clip vertex
// lists with them inserted, and the traversal that turns the lists into output polygons.
#pragma once

#include <cstddef>
#include <string>
#include <vector>

#include <softgfx/math/vec.h>
#include <softgfx/raster2d/polygon2d.h>
#include <softgfx/util/trace_table.h>

namespace softgfx {

// ---- Sutherland–Hodgman --------------------------------------------------------------------

// One vertex pair of a pass: the edge s → p of the pass's input polygon against one boundary.
// The four cases: in→in emits p; in→out emits the crossing I; out→in emits I and p; out→out
// emits nothing.
struct SutherlandHodgmanStep {
  std::size_t pass = 0;  // index into SutherlandHodgmanTrace::passes
  Vec2 s{}, p{};
  bool s_in = false, p_in = false;
  Vec2 crossing{};  // I, where s → p crosses the boundary line (in→out and out→in only)
};

struct SutherlandHodgmanPass {
  std::string boundary;  // "left (x >= 0)", ..., or "edge 1 (4, 0) -> (0, 4)" for a convex clip
  Polygon2 output;       // the polygon this pass leaves (before repeats are removed at the end)
};

struct SutherlandHodgmanTrace {
  std::vector<SutherlandHodgmanPass> passes;  // in the order the algorithm clips
  std::vector<SutherlandHodgmanStep> steps;   // pass by pass, pairs in the input's order
};

// Rows per vertex pair: pass (1, 2, ...), boundary, s, p, case ("in->in", "in->out", "out->in",
// "out->out"), crossing (optional: the two crossing cases), emitted ("p", "I", "I, p" or "-").
TraceTable sutherland_hodgman_table(const SutherlandHodgmanTrace& trace);
// Rows per vertex of each pass's output: pass, boundary, vertices (the output's size), index
// (optional), point (optional); an empty output is one row without index and point.
TraceTable sutherland_hodgman_passes_table(const SutherlandHodgmanTrace& trace);

// ---- Weiler–Atherton ------------------------------------------------------------------------

enum class WeilerAthertonLabel { None, Entry, Exit };

// One entry of a vertex list: a vertex of the polygon or an intersection inserted into an edge.
// An intersection is a vertex of both lists (a crossing of the boundaries, or a vertex of one
// lying on the other's boundary); Entry where the subject boundary enters the clip region
// there (the subject piece after it is inside, the one before it is not), Exit where it leaves.
struct WeilerAthertonVertex {
  Vec2 point{};
  bool intersection = false;
  WeilerAthertonLabel label = WeilerAthertonLabel::None;
  int other = -1;  // intersection: its index in the other list
};

// One step of the traversal: from vertex `index` of `list` (0 subject, 1 clip) the output goes
// along that list's next edge.  `switched` marks a vertex where the walk changed lists.
struct WeilerAthertonMove {
  int polygon = 0;     // the loop being traced, 1, 2, ...
  int list = 0;
  int index = 0;
  Vec2 point{};
  bool switched = false;
};

// A loop as closed: `output` is its number among the result polygons (1, 2, ...), or 0 when it
// has no area and is left out.
struct WeilerAthertonLoop {
  int output = 0;
};

struct WeilerAthertonTrace {
  // Both lists counterclockwise, starting at the polygon's first vertex (a clockwise polygon is
  // reversed first, so its list starts at its last vertex given).
  std::vector<WeilerAthertonVertex> subject, clip;
  std::vector<WeilerAthertonMove> moves;
  std::vector<WeilerAthertonLoop> loops;  // per polygon number − 1
};

// Rows per intersection in subject-list order: intersection (1, 2, ...), point, label ("entry",
// "exit" or "touch": the subject stays on one side), subject and clip (its indices there).
TraceTable weiler_atherton_intersections_table(const WeilerAthertonTrace& trace);
// Rows per list entry: index, point, kind ("vertex" or "intersection"), label (optional:
// intersections only), other (optional: its index in the other list).  `list` 0 or 1.
TraceTable weiler_atherton_list_table(const WeilerAthertonTrace& trace, int list);
// Rows per traversal step, loop after loop: polygon, list ("subject" or "clip"), index, point,
// action ("start", "follow", "switch to clip at exit", "switch to subject at entry"), then per
// loop a row "close" (result: the output polygon's number) or "discard" (no area).
TraceTable weiler_atherton_traversal_table(const WeilerAthertonTrace& trace);

}  // namespace softgfx
