// The polygon clippers' traces as tables (see clip_polygon_trace.h).
#include <softgfx/raster2d/clip_polygon_trace.h>

#include <softgfx/raster2d/trace_point.h>

namespace softgfx {
namespace {

TraceValue none() { return TraceNone{}; }

const char* case_name(bool s_in, bool p_in) {
  if (s_in) return p_in ? "in->in" : "in->out";
  return p_in ? "out->in" : "out->out";
}

// What the case appends to the pass's output (I = the crossing).
const char* emitted(bool s_in, bool p_in) {
  if (s_in) return p_in ? "p" : "I";
  return p_in ? "I, p" : "-";
}

const char* label_name(WeilerAthertonLabel l) {
  return l == WeilerAthertonLabel::Entry ? "entry" : l == WeilerAthertonLabel::Exit ? "exit" : "touch";
}

const char* list_name(int list) { return list == 0 ? "subject" : "clip"; }

}  // namespace

TraceTable sutherland_hodgman_table(const SutherlandHodgmanTrace& trace) {
  TraceTable t;
  t.algorithm = "sutherland-hodgman";
  t.columns = {{"pass", "1, 2, ...: one boundary of the window (or edge of the convex clip polygon)"},
               {"boundary", "the boundary and its inside half-plane"},
               {"s", "the edge's start vertex (the previous vertex of the pass's input)"},
               {"p", "the edge's end vertex"},
               {"case", "in->in, in->out, out->in or out->out: s and p inside the closed half-plane or not"},
               {"crossing", "I, where s -> p crosses the boundary line (in->out, out->in)", true},
               {"emitted", "what the case appends to the output: p, I, I then p, or nothing (-)"}};
  for (const SutherlandHodgmanStep& s : trace.steps) {
    const bool crosses = s.s_in != s.p_in;
    t.rows.push_back({static_cast<long long>(s.pass + 1), trace.passes.at(s.pass).boundary, trace_point(s.s),
                      trace_point(s.p), std::string(case_name(s.s_in, s.p_in)),
                      crosses ? TraceValue(trace_point(s.crossing)) : none(), std::string(emitted(s.s_in, s.p_in))});
  }
  return t;
}

TraceTable sutherland_hodgman_passes_table(const SutherlandHodgmanTrace& trace) {
  TraceTable t;
  t.algorithm = "sutherland-hodgman passes";
  t.columns = {{"pass", "1, 2, ...: one boundary"},
               {"boundary", "the boundary and its inside half-plane"},
               {"vertices", "the size of the polygon the pass leaves (the next pass's input)"},
               {"index", "0, 1, ...: the vertex's place in that polygon", true},
               {"point", "the vertex", true}};
  for (std::size_t k = 0; k < trace.passes.size(); ++k) {
    const SutherlandHodgmanPass& p = trace.passes[k];
    const auto pass = static_cast<long long>(k + 1);
    const auto size = static_cast<long long>(p.output.size());
    if (p.output.empty()) t.rows.push_back({pass, p.boundary, size, none(), none()});
    for (std::size_t i = 0; i < p.output.size(); ++i)
      t.rows.push_back({pass, p.boundary, size, static_cast<long long>(i), trace_point(p.output[i])});
  }
  return t;
}

TraceTable weiler_atherton_intersections_table(const WeilerAthertonTrace& trace) {
  TraceTable t;
  t.algorithm = "weiler-atherton intersections";
  t.columns = {{"intersection", "1, 2, ...: in the subject list's order"},
               {"point", "where the boundaries meet"},
               {"label", "entry (the subject boundary enters the clip region), exit (leaves it) or touch"},
               {"subject", "its index in the subject list"},
               {"clip", "its index in the clip list"}};
  long long n = 0;
  for (std::size_t i = 0; i < trace.subject.size(); ++i) {
    const WeilerAthertonVertex& v = trace.subject[i];
    if (!v.intersection) continue;
    t.rows.push_back({++n, trace_point(v.point), std::string(label_name(v.label)), static_cast<long long>(i),
                      static_cast<long long>(v.other)});
  }
  return t;
}

TraceTable weiler_atherton_list_table(const WeilerAthertonTrace& trace, int list) {
  TraceTable t;
  t.algorithm = std::string("weiler-atherton ") + list_name(list) + " list";
  t.columns = {{"index", std::string("0, 1, ...: the ") + list_name(list) +
                             " polygon counterclockwise with the intersections inserted"},
               {"point", "the vertex"},
               {"kind", "vertex (of this polygon) or intersection (a vertex of both lists)"},
               {"label", "an intersection's entry, exit or touch", true},
               {"other", std::string("an intersection's index in the ") + list_name(1 - list) + " list", true}};
  const std::vector<WeilerAthertonVertex>& l = list == 0 ? trace.subject : trace.clip;
  for (std::size_t i = 0; i < l.size(); ++i) {
    const WeilerAthertonVertex& v = l[i];
    t.rows.push_back({static_cast<long long>(i), trace_point(v.point), std::string(v.intersection ? "intersection" : "vertex"),
                      v.intersection ? TraceValue(std::string(label_name(v.label))) : none(),
                      v.intersection ? TraceValue(static_cast<long long>(v.other)) : none()});
  }
  return t;
}

TraceTable weiler_atherton_traversal_table(const WeilerAthertonTrace& trace) {
  TraceTable t;
  t.algorithm = "weiler-atherton traversal";
  t.columns = {{"polygon", "1, 2, ...: the loop being traced"},
               {"list", "subject or clip: the list the walk follows from this vertex"},
               {"index", "the vertex's index in that list", true},
               {"point", "the vertex, appended to the output polygon"},
               {"action", "start, follow, switch to clip at exit, switch to subject at entry; close or discard"},
               {"result", "close: the output polygon's number", true}};
  std::size_t m = 0;
  for (std::size_t loop = 0; loop < trace.loops.size(); ++loop) {
    const long long polygon = static_cast<long long>(loop + 1);
    const std::size_t begin = m;
    for (; m < trace.moves.size() && trace.moves[m].polygon == polygon; ++m) {
      const WeilerAthertonMove& v = trace.moves[m];
      std::string action = "follow";
      if (m == begin) {
        action = "start";
      } else if (v.switched) {
        const std::vector<WeilerAthertonVertex>& l = v.list == 0 ? trace.subject : trace.clip;
        const WeilerAthertonLabel label = l.at(static_cast<std::size_t>(v.index)).label;
        action = std::string("switch to ") + list_name(v.list);
        if (label != WeilerAthertonLabel::None) action += std::string(" at ") + label_name(label);
      }
      t.rows.push_back({polygon, std::string(list_name(v.list)), static_cast<long long>(v.index),
                        trace_point(v.point), action, none()});
    }
    const int out = trace.loops[loop].output;
    const Vec2 first = begin < trace.moves.size() ? trace.moves[begin].point : Vec2{};
    const std::string list = begin < m ? list_name(trace.moves[m - 1].list) : "subject";
    t.rows.push_back({polygon, list, none(), trace_point(first), std::string(out > 0 ? "close" : "discard"),
                      out > 0 ? TraceValue(static_cast<long long>(out)) : none()});
  }
  return t;
}

}  // namespace softgfx
