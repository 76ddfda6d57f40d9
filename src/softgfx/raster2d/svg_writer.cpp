// SVG text of a Picture (see svg_writer.h).
#include <softgfx/raster2d/svg_writer.h>

#include <cmath>
#include <cstdio>

#include <softgfx/raster2d/bitmap_font.h>
#include <softgfx/util/error.h>
#include <softgfx/util/format.h>

namespace softgfx {
namespace {

std::string colour(Rgba8 c) {
  char buf[8];
  std::snprintf(buf, sizeof buf, "#%02x%02x%02x", red8(c), green8(c), blue8(c));
  return buf;
}

// fill="…" or stroke="…" with its opacity where the colour is translucent.
std::string paint(const char* what, Rgba8 c) {
  std::string s = " ";
  s += what;
  s += "=\"";
  s += colour(c);
  s += '"';
  if (alpha8(c) < 255) {
    s += ' ';
    s += what;
    s += "-opacity=\"";
    s += format_number(alpha8(c) / 255.0);
    s += '"';
  }
  return s;
}

class Writer {
 public:
  explicit Writer(const Picture& p) : h_(p.height) {}
  std::string out;
  std::size_t elements = 0;

  // Canvas (y up, centres at integers) → SVG user units (y down, pixel corners at integers),
  // to a thousandth of a pixel.
  std::string x(double v) const { return n(v + 0.5); }
  std::string y(double v) const { return n(h_ - 0.5 - v); }
  std::string pt(Vec2 p) const { return x(p.x) + "," + y(p.y); }
  std::string n(double v) const {
    const double r = std::round(v * 1000) / 1000;
    return format_number(r == 0 ? 0.0 : r);
  }

  void open(const char* name, const PictureItem& it) {
    if (++elements > kMaxSvgElements)
      fail_field("svg", "the picture would have more than " + std::to_string(kMaxSvgElements) +
                            " SVG elements; write it as PNG");
    out += '<';
    out += name;
    if (!it.role.empty()) {
      out += " class=\"";
      out += xml_escape(it.role);
      out += '"';
    }
  }
  void rect(const LatticeRect& r, const PictureItem& it, bool own_paint) {
    open("rect", it);
    out += " x=\"" + n(r.xmin) + "\" y=\"" + n(h_ - 1 - r.ymax) + "\" width=\"" + n(r.xmax - r.xmin + 1) +
           "\" height=\"" + n(r.ymax - r.ymin + 1) + "\"";
    if (own_paint) out += paint("fill", it.color);
    out += "/>\n";
  }

 private:
  int h_;
};

const char* anchor(HAlign a) { return a == HAlign::Left ? "start" : a == HAlign::Centre ? "middle" : "end"; }

}  // namespace

std::string xml_escape(std::string_view text) {
  std::string s;
  s.reserve(text.size());
  for (char c : text) {
    switch (c) {
      case '<': s += "&lt;"; break;
      case '>': s += "&gt;"; break;
      case '&': s += "&amp;"; break;
      case '"': s += "&quot;"; break;
      case '\'': s += "&apos;"; break;
      default: s += static_cast<unsigned char>(c) < 0x20 ? '?' : c;
    }
  }
  return s;
}

std::string picture_svg(const Picture& p) {
  Writer w(p);
  std::string& o = w.out;
  o += "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n";
  o += "<svg xmlns=\"http://www.w3.org/2000/svg\" version=\"1.1\" width=\"" + w.n(p.width) + "\" height=\"" +
       w.n(p.height) + "\" viewBox=\"0 0 " + w.n(p.width) + " " + w.n(p.height) + "\">\n";
  o += "<rect class=\"background\" x=\"0\" y=\"0\" width=\"" + w.n(p.width) + "\" height=\"" + w.n(p.height) + "\"" +
       paint("fill", p.background) + "/>\n";
  using K = PictureItem::Kind;
  int patterns = 0;
  for (const PictureItem& it : p.items) {
    switch (it.kind) {
      case K::Rects:
        if (it.rects.size() == 1) {
          w.rect(it.rects[0], it, true);
          break;
        }
        w.open("g", it);
        o += paint("fill", it.color) + ">\n";
        for (const LatticeRect& r : it.rects) w.rect(r, PictureItem{}, false);
        o += "</g>\n";
        break;
      case K::Dots: {
        if (it.nx <= 0 || it.ny <= 0) break;
        // One dot per cell of a pattern whose tile is the lattice spacing, over the array's extent.
        const std::string id = "dots" + std::to_string(++patterns);
        const double sx = it.size.x, sy = it.size.y;
        const double left = it.at.x + 0.5 - sx / 2, top = p.height - 0.5 - (it.at.y + (it.ny - 1) * sy) - sy / 2;
        w.open("defs", it);
        o += "><pattern id=\"" + id + "\" patternUnits=\"userSpaceOnUse\" x=\"" + w.n(left) + "\" y=\"" + w.n(top) +
             "\" width=\"" + w.n(sx) + "\" height=\"" + w.n(sy) + "\"><circle cx=\"" + w.n(sx / 2) + "\" cy=\"" +
             w.n(sy / 2) + "\" r=\"" + w.n(it.width) + "\"" + paint("fill", it.color) + "/></pattern></defs>\n";
        w.open("rect", it);
        o += " x=\"" + w.n(left) + "\" y=\"" + w.n(top) + "\" width=\"" + w.n(sx * it.nx) + "\" height=\"" +
             w.n(sy * it.ny) + "\" fill=\"url(#" + id + ")\"/>\n";
        break;
      }
      case K::Segment:
        if (it.points.size() != 2) break;
        w.open("line", it);
        o += " x1=\"" + w.x(it.points[0].x) + "\" y1=\"" + w.y(it.points[0].y) + "\" x2=\"" + w.x(it.points[1].x) +
             "\" y2=\"" + w.y(it.points[1].y) + "\"" + paint("stroke", it.color) + " stroke-width=\"" +
             w.n(it.width) + "\" stroke-linecap=\"round\"/>\n";
        break;
      case K::Fill:
      case K::Curve: {
        const bool fill = it.kind == K::Fill;
        w.open(fill || it.closed ? "polygon" : "polyline", it);
        o += " points=\"";
        for (std::size_t i = 0; i < it.points.size(); ++i) {
          if (i) o += ' ';
          o += w.pt(it.points[i]);
        }
        o += "\"";
        if (fill)
          o += paint("fill", it.color) + " fill-rule=\"nonzero\"/>\n";
        else
          o += " fill=\"none\"" + paint("stroke", it.color) + " stroke-width=\"" + w.n(it.width) +
               "\" stroke-linecap=\"round\" stroke-linejoin=\"round\"/>\n";
        break;
      }
      case K::Disc:
      case K::Spot:
        w.open("circle", it);
        o += " cx=\"" + w.x(it.at.x) + "\" cy=\"" + w.y(it.at.y) + "\" r=\"" + w.n(it.width) + "\"" +
             paint("fill", it.color) + "/>\n";
        break;
      case K::Ellipse:
        w.open("ellipse", it);
        o += " cx=\"" + w.x(it.at.x) + "\" cy=\"" + w.y(it.at.y) + "\" rx=\"" + w.n(it.size.x) + "\" ry=\"" +
             w.n(it.size.y) + "\" fill=\"none\"" + paint("stroke", it.color) + " stroke-width=\"" + w.n(it.width) +
             "\"/>\n";
        break;
      case K::Text: {
        // The raster text's box: its left (start), centre or right edge and its bottom as the
        // baseline; a monospace font of size 10·scale has the bitmap font's advance (0.6 em)
        // and about its cap height (0.7 em).
        const LatticeRect box = text_box(it);
        if (it.backdrop != 0) {
          PictureItem back;
          back.color = it.backdrop;
          back.role = it.role;
          w.rect({box.xmin - it.scale, box.ymin - it.scale, box.xmax + it.scale, box.ymax + it.scale}, back, true);
        }
        const double ax = it.halign == HAlign::Left ? box.xmin : it.halign == HAlign::Right ? box.xmax + 1.0
                                                                                           : (box.xmin + box.xmax + 1) / 2.0;
        w.open("text", it);
        o += " x=\"" + w.n(ax) + "\" y=\"" + w.n(p.height - box.ymin) + "\" font-family=\"monospace\" font-size=\"" +
             w.n(10.0 * it.scale) + "\" text-anchor=\"" + anchor(it.halign) + "\"" + paint("fill", it.color) + ">" +
             xml_escape(it.text) + "</text>\n";
        break;
      }
    }
  }
  o += "</svg>\n";
  return o;
}

}  // namespace softgfx
