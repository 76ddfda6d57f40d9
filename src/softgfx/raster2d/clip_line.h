// Analytic line clipping (the notes' "decupare analitică"): Cohen–Sutherland with the notes'
// 4-bit outcodes b1b2b3b4 (b1: y > ymax, b2: x > xmax, b3: y < ymin, b4: x < xmin), trivial
// accept/reject and iterative clipping; Liang–Barsky (1984) on the parametric form; Cyrus–Beck
// (1978) against any convex polygon with PE/PL classification of the edge intersections.
// Invariants: the window is closed (boundary points are visible), the clipped segment keeps the
// original direction (P0 end stays first), and every output point lies inside the window.
#pragma once

#include <span>
#include <string>
#include <vector>

#include <softgfx/math/transform2d.h>
#include <softgfx/math/vec.h>
#include <softgfx/util/trace_table.h>

namespace softgfx {

struct Segment2 {
  Vec2 p0, p1;
};

// A clipped segment: `visible` false means nothing of it lies inside the window.
struct LineClip {
  bool visible = false;
  Segment2 segment{};
};

// The window must have xmin ≤ xmax and ymin ≤ ymax (a zero-size window is allowed here; the CLI
// rejects it).  Throws Error otherwise.
void check_clip_window(const Rect2& w, const char* what = "window");

// ---- Cohen–Sutherland --------------------------------------------------------------------

// The notes' outcode bits, b1 being the most significant of the four.
enum OutcodeBit : unsigned { kTop = 8, kRight = 4, kBottom = 2, kLeft = 1 };
unsigned outcode(Vec2 p, const Rect2& w);
// "b1b2b3b4" as text, e.g. "1001" for a point above and left of the window.
std::string outcode_bits(unsigned code);

// One iteration of the algorithm as the notes tell it: the codes of the current endpoints and
// the decision taken ("accept", "reject", or clipping endpoint P0/P1 against one boundary line).
struct CohenSutherlandStep {
  Segment2 segment;             // the current segment at the start of the iteration
  unsigned code0 = 0, code1 = 0;
  std::string action;           // "accept" | "reject" | "clip"
  int endpoint = -1;            // 0 or 1: which end was moved (action "clip")
  std::string boundary;         // "top" (y = ymax) | "right" | "bottom" | "left"
  Vec2 point{};                 // the intersection that replaced that endpoint
};

LineClip cohen_sutherland(Segment2 s, const Rect2& w, std::vector<CohenSutherlandStep>* trace = nullptr);

// The trace as data, one row per iteration: iteration (1, 2, ...), p0, p1 (points), code0, code1
// (the outcodes as "b1b2b3b4"), action, and for "clip" only (optional columns) endpoint ("P0" or
// "P1"), boundary and point.
TraceTable cohen_sutherland_table(const std::vector<CohenSutherlandStep>& steps);

// ---- Liang–Barsky ------------------------------------------------------------------------

// p_k·t ≤ q_k for k = left, right, bottom, top with p = (−Δx, Δx, −Δy, Δy),
// q = (x0 − xmin, xmax − x0, y0 − ymin, ymax − y0).
struct LiangBarskyStep {
  std::string boundary;
  double p = 0, q = 0;
  double t = 0;          // q/p (0 when p = 0)
  std::string kind;      // "entering" (p < 0) | "leaving" (p > 0) | "parallel-inside" | "parallel-outside"
  double t_enter = 0, t_leave = 1;  // after this boundary
  std::string action;    // on the last step only: "accept" or "reject" (empty before)
};

LineClip liang_barsky(Segment2 s, const Rect2& w, std::vector<LiangBarskyStep>* trace = nullptr);

// The trace as data, one row per boundary tested: boundary, p, q, t (optional: none when p = 0),
// kind, t_enter, t_leave, action (optional: "accept" or "reject" on the last row); results
// t_enter and t_leave (the last row's; 0 and 1 without rows).
TraceTable liang_barsky_table(const std::vector<LiangBarskyStep>& steps);

// ---- Cyrus–Beck --------------------------------------------------------------------------

// Per edge E_i of the clip polygon (outward normal n_i, a point P_Ei on it):
//   t_i = n_i·(P0 − P_Ei) / (−n_i·D),  D = P1 − P0,
// PE ("potentially entering") when n_i·D < 0, PL ("potentially leaving") when n_i·D > 0.
struct CyrusBeckStep {
  int edge = 0;            // index i of edge V_i → V_{i+1} in the polygon as given
  Vec2 normal{};           // outward normal n_i (not normalised: (Δy, −Δx) of a CCW edge)
  double numerator = 0;    // n_i·(P0 − P_Ei)
  double denominator = 0;  // −n_i·D
  double t = 0;            // numerator / denominator (0 when parallel)
  std::string kind;        // "PE" | "PL" | "parallel-inside" | "parallel-outside"
};

struct CyrusBeckTrace {
  std::vector<CyrusBeckStep> steps;
  double t_enter = 0, t_leave = 1;  // t_e = max(0, PE values), t_l = min(1, PL values)
};

// `polygon` must be convex (either orientation; repeated vertices allowed); anything else is an
// Error naming `what`.
LineClip cyrus_beck(Segment2 s, std::span<const Vec2> polygon, CyrusBeckTrace* trace = nullptr,
                    const char* what = "polygon");

// The trace as data, one row per edge: edge, normal (a point), numerator, denominator, t
// (optional: none when the denominator is 0), kind; results t_enter and t_leave.
TraceTable cyrus_beck_table(const CyrusBeckTrace& trace);

}  // namespace softgfx
