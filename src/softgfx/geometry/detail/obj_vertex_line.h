// A Wavefront OBJ vertex statement's operands after its "v": x y z, optionally a weight w or the
// common colour extension r g b (Meshlab, ZBrush); what obj_io's parser and the streaming share
// reader both read.  Invariant: either the line gives 3, 4 or 6 numbers, or it is an error.
#pragma once

#include <softgfx/geometry/detail/line_scanner.h>
#include <softgfx/math/vec.h>

namespace softgfx {

struct ObjVertexLine {
  Vec3 position;
  int extras = 0;   // numbers after x y z: 0, 1 (w) or 3 (r g b)
  double extra[4];  // (the first `extras` are set)
  bool has_color() const { return extras == 3; }
  Vec3 color() const { return has_color() ? Vec3{extra[0], extra[1], extra[2]} : Vec3{1, 1, 1}; }
};

// Reads the operands at s (the scanner past "v"), leaving it at the end of the line.
inline ObjVertexLine scan_obj_vertex_line(LineScanner& s) {
  ObjVertexLine v;
  v.position.x = s.number("x");
  v.position.y = s.number("y");
  v.position.z = s.number("z");
  while (v.extras < 4 && s.optional_number(v.extra[v.extras], "a vertex colour or weight")) ++v.extras;
  if (v.extras == 4 || v.extras == 2) s.error("v takes x y z, x y z w, or x y z r g b");
  return v;
}

}  // namespace softgfx
