// Equality of two SVG display lists, field by field, with doubles compared by their bits (so that
// −0 and 0 differ and the two readers of svg_parse_paths.h must agree exactly).
#include <softgfx/raster2d/svg_parse_paths.h>

#include <cstring>

namespace softgfx {
namespace {

bool svg_same_bits(double a, double b) { return std::memcmp(&a, &b, sizeof a) == 0; }
bool svg_same_vec2(Vec2 a, Vec2 b) { return svg_same_bits(a.x, b.x) && svg_same_bits(a.y, b.y); }

bool svg_same_mat3(const Mat3& a, const Mat3& b) {
  for (std::size_t r = 0; r < 3; ++r)
    for (std::size_t c = 0; c < 3; ++c)
      if (!svg_same_bits(a(r, c), b(r, c))) return false;
  return true;
}

bool svg_same_style(const SvgStyle& a, const SvgStyle& b) {
  return a.fill.none == b.fill.none && a.fill.color == b.fill.color && a.stroke.none == b.stroke.none &&
         a.stroke.color == b.stroke.color && a.fill_rule == b.fill_rule && svg_same_bits(a.stroke_style.width, b.stroke_style.width) &&
         a.stroke_style.cap == b.stroke_style.cap && a.stroke_style.join == b.stroke_style.join &&
         svg_same_bits(a.stroke_style.miter_limit, b.stroke_style.miter_limit) && svg_same_bits(a.fill_opacity, b.fill_opacity) &&
         svg_same_bits(a.stroke_opacity, b.stroke_opacity) && svg_same_bits(a.opacity, b.opacity);
}

bool svg_same_path(const Path2& a, const Path2& b) {
  if (a.size() != b.size() || a.has_current() != b.has_current() || !svg_same_vec2(a.current(), b.current())) return false;
  for (std::size_t i = 0; i < a.size(); ++i) {
    const PathCommand &p = a.commands()[i], &q = b.commands()[i];
    if (p.op != q.op) return false;
    for (int k = 0; k < 3; ++k)
      if (!svg_same_vec2(p.p[k], q.p[k])) return false;
  }
  return true;
}

bool svg_same_item(const SvgItem& a, const SvgItem& b) {
  if (a.ellipse.has_value() != b.ellipse.has_value()) return false;
  if (a.ellipse && !(svg_same_bits(a.ellipse->cx, b.ellipse->cx) && svg_same_bits(a.ellipse->cy, b.ellipse->cy) &&
                     svg_same_bits(a.ellipse->rx, b.ellipse->rx) && svg_same_bits(a.ellipse->ry, b.ellipse->ry)))
    return false;
  return svg_same_path(a.path, b.path) && svg_same_mat3(a.ctm, b.ctm) && svg_same_style(a.style, b.style) && a.fillable == b.fillable &&
         a.line == b.line && a.element == b.element;
}

}  // namespace

bool svg_documents_equal(const SvgDocument& a, const SvgDocument& b) {
  if (a.name != b.name || !svg_same_bits(a.width, b.width) || !svg_same_bits(a.height, b.height) || a.has_viewbox != b.has_viewbox ||
      !svg_same_bits(a.viewbox.xmin, b.viewbox.xmin) || !svg_same_bits(a.viewbox.ymin, b.viewbox.ymin) ||
      !svg_same_bits(a.viewbox.xmax, b.viewbox.xmax) || !svg_same_bits(a.viewbox.ymax, b.viewbox.ymax) || a.align != b.align ||
      a.slice != b.slice || a.warnings != b.warnings || a.elements != b.elements || a.items.size() != b.items.size())
    return false;
  for (std::size_t i = 0; i < a.items.size(); ++i)
    if (!svg_same_item(a.items[i], b.items[i])) return false;
  return true;
}

}  // namespace softgfx
