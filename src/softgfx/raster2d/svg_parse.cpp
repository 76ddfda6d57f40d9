// The SVG reader's element walk: the elements in document order, from the pull reader of SVG's
// XML subset (svg_xml_reader.h, one pass, no tree) or, for any other text, from pugixml's tree
// (parsed in place, once; the reference, which also words every XML error); an explicit stack of
// the open groups (nesting depth costs heap, not call stack) resolves inherited style and
// transforms and every shape becomes a path in user units.  Attribute values are string_views
// into the text, parsed by svg_attribute_parser.h: nothing is allocated per attribute, only per
// shape (its display-list item and path).  Invariant: both element sources give the same document.
#include <softgfx/raster2d/svg.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <numbers>
#include <optional>

#include <pugixml.hpp>

#include <softgfx/math/portable_hypot.h>
#include <softgfx/math/transform2d.h>
#include <softgfx/raster2d/svg_attribute_parser.h>
#include <softgfx/raster2d/svg_parse_paths.h>
#include <softgfx/raster2d/svg_xml_reader.h>
#include <softgfx/util/error.h>
#include <softgfx/util/huge_pages.h>
#include <softgfx/util/input_file.h>
#include <softgfx/util/mapped_input_file.h>

namespace softgfx {
namespace {

class Parser : private SvgAttributeParser {
 public:
  Parser(std::string_view text, const std::string& name, const SvgLimits& limits)
      : SvgAttributeParser(name, limits), text_(text) {}

  // The document from pugixml's tree (any text; every error).
  SvgDocument run_dom();
  // The document from the pull reader, or nothing where the text is outside its subset.
  std::optional<SvgDocument> run_stream();

 private:
  // The line of a byte offset in the original text.  Elements come in document order, so the
  // newlines are counted onward from the previous answer (one pass over the text in all); an
  // offset before it counts again from the start.
  int line_of(std::ptrdiff_t offset) const {
    if (offset < 0) return 0;
    const std::size_t o = std::min(static_cast<std::size_t>(offset), text_.size());
    if (o < line_pos_) {
      line_pos_ = 0;
      line_count_ = 0;
    }
    const char* p = text_.data() + line_pos_;
    const char* const end = text_.data() + o;
    while (p < end) {
      const void* nl = std::memchr(p, '\n', static_cast<std::size_t>(end - p));
      if (!nl) break;
      ++line_count_;
      p = static_cast<const char*>(nl) + 1;
    }
    line_pos_ = o;
    return static_cast<int>(line_count_) + 1;
  }
  int line_of(const SvgElement& n) const { return line_of(n.offset); }
  void shape(const SvgElement& n, std::string_view name, const SvgFrame& f, int line);
  void check_size() const;
  // The root element's viewport (width, height, viewBox, preserveAspectRatio).
  void root_viewport(const SvgElement& root);
  // Reads an element (style, transform, viewport; a shape into the display list) as the child of
  // the innermost open group; true if it is a group whose children are to be read next (it is
  // then open until leave()).
  bool enter(const SvgElement& n);
  void leave() { stack_.pop_back(); }
  SvgDocument finish();

  std::string_view text_;
  mutable std::size_t line_pos_ = 0, line_count_ = 0;  // newlines before text_[line_pos_]
  std::vector<double> numbers_;                          // reused by the shapes' point lists
  std::vector<SvgFrame> stack_;       // the open groups
  SvgFrame top_;                      // the root's parent: initial style, root viewport
  std::size_t visited_ = 0;           // elements read
  bool first_ = true;                 // the next element is the root
};

void Parser::shape(const SvgElement& n, std::string_view name, const SvgFrame& f, int line) {
  // Built in place at the end of the display list (taken back if nothing is drawn): the item is
  // written once, into its own memory.
  SvgItem& item = doc_.items.emplace_back();
  item.ctm = f.ctm;
  item.style = f.style;
  item.line = line;
  item.element = name;
  Path2& p = item.path;
  if (name == "line") p.reserve(2);
  const double vw = f.viewport.x, vh = f.viewport.y;
  if (name == "line") {
    item.fillable = false;
    p.move_to({length_attr(n, "x1", 0, line, vw), length_attr(n, "y1", 0, line, vh)});
    p.line_to({length_attr(n, "x2", 0, line, vw), length_attr(n, "y2", 0, line, vh)});
    count_commands(2, line);
  } else if (name == "polyline" || name == "polygon") {
    number_list(n.value_or_empty("points"), "attribute points", line, numbers_);
    const std::vector<double>& v = numbers_;
    if (v.size() % 2) error(line, "attribute points: an odd number of coordinates (" + std::to_string(v.size()) + ")");
    count_commands(v.size() / 2, line);
    for (std::size_t i = 0; i + 1 < v.size(); i += 2) {
      if (i == 0) p.move_to({v[0], v[1]});
      else p.line_to({v[i], v[i + 1]});
    }
    if (name == "polygon" && !p.empty()) p.close();
  } else if (name == "rect") {
    const double x = length_attr(n, "x", 0, line, vw), y = length_attr(n, "y", 0, line, vh);
    const double w = length_attr(n, "width", 0, line, vw), h = length_attr(n, "height", 0, line, vh);
    if (w < 0 || h < 0) error(line, "rect: negative width or height");
    const std::string_view *arx = n.attribute("rx"), *ary = n.attribute("ry");
    double rx = arx ? length(*arx, "attribute rx", line, vw) : -1;
    double ry = ary ? length(*ary, "attribute ry", line, vh) : -1;
    if ((arx && rx < 0) || (ary && ry < 0)) error(line, "rect: negative rx or ry");
    if (rx < 0) rx = ry < 0 ? 0 : ry;
    if (ry < 0) ry = rx;
    rx = std::min(rx, w / 2);
    ry = std::min(ry, h / 2);
    count_commands(9, line);
    if (w > 0 && h > 0) {
      if (rx == 0 || ry == 0) {
        p.move_to({x, y});
        p.line_to({x + w, y});
        p.line_to({x + w, y + h});
        p.line_to({x, y + h});
        p.close();
      } else {
        p.move_to({x + rx, y});
        p.line_to({x + w - rx, y});
        p.arc_to(rx, ry, 0, false, true, {x + w, y + ry});
        p.line_to({x + w, y + h - ry});
        p.arc_to(rx, ry, 0, false, true, {x + w - rx, y + h});
        p.line_to({x + rx, y + h});
        p.arc_to(rx, ry, 0, false, true, {x, y + h - ry});
        p.line_to({x, y + ry});
        p.arc_to(rx, ry, 0, false, true, {x + rx, y});
        p.close();
      }
    }
  } else if (name == "circle" || name == "ellipse") {
    const double cx = length_attr(n, "cx", 0, line, vw), cy = length_attr(n, "cy", 0, line, vh);
    double rx, ry;
    if (name == "circle") {
      // A percentage radius is of the normalised diagonal √((w² + h²)/2) (SVG 1.1, 7.10).
      rx = ry = length_attr(n, "r", 0, line, portable_hypot(vw, vh) / std::numbers::sqrt2);
    } else {
      const std::string_view *arx = n.attribute("rx"), *ary = n.attribute("ry");
      rx = arx && *arx != "auto" ? length(*arx, "attribute rx", line, vw) : -1;
      ry = ary && *ary != "auto" ? length(*ary, "attribute ry", line, vh) : -1;
      if (rx < 0 && ry < 0) rx = ry = 0;
      if (rx < 0) rx = ry;
      if (ry < 0) ry = rx;
    }
    if (rx < 0 || ry < 0) error(line, std::string(name) + ": negative radius");
    count_commands(5, line);
    if (rx > 0 && ry > 0) {
      item.ellipse = SvgEllipse{cx, cy, rx, ry};
      // Four quarter arcs as cubics with the arm length κ = 4(√2 − 1)/3 of the radius.
      constexpr double k = 0.5522847498307936;
      p.move_to({cx + rx, cy});
      p.cubic_to({cx + rx, cy + k * ry}, {cx + k * rx, cy + ry}, {cx, cy + ry});
      p.cubic_to({cx - k * rx, cy + ry}, {cx - rx, cy + k * ry}, {cx - rx, cy});
      p.cubic_to({cx - rx, cy - k * ry}, {cx - k * rx, cy - ry}, {cx, cy - ry});
      p.cubic_to({cx + k * rx, cy - ry}, {cx + rx, cy - k * ry}, {cx + rx, cy});
      p.close();
    }
  } else {  // path
    path_data(n.value_or_empty("d"), p, line);
  }
  ++doc_.elements;
  if (!f.visible || p.empty()) doc_.items.pop_back();
}

void Parser::check_size() const {
  if (text_.size() > limits_.max_bytes)
    fail(doc_.name + ": the file has " + std::to_string(text_.size()) + " bytes (at most " +
         std::to_string(limits_.max_bytes) + ")");
}

void Parser::root_viewport(const SvgElement& root) {
  std::string root_name(root.name);
  if (root_name.rfind("svg:", 0) == 0) root_name = root_name.substr(4);
  if (root_name != "svg") error(line_of(root), "the root element is <" + std::string(root.name) + ">, not <svg>");
  const int rl = line_of(root);

  // The root viewport: width/height (lengths; a percentage is of the viewBox size), viewBox and
  // preserveAspectRatio.
  if (const std::string_view* vb = root.attribute("viewBox")) {
    const std::vector<double> v = number_list(*vb, "attribute viewBox", rl);
    if (v.size() != 4) error(rl, "attribute viewBox: expected 4 numbers, got " + std::to_string(v.size()));
    if (v[2] < 0 || v[3] < 0) error(rl, "attribute viewBox: negative width or height");
    if (v[2] == 0 || v[3] == 0) error(rl, "attribute viewBox: zero width or height (nothing can be drawn)");
    doc_.has_viewbox = true;
    doc_.viewbox = {v[0], v[1], v[0] + v[2], v[1] + v[3]};
  }
  if (const std::string_view* par = root.attribute("preserveAspectRatio")) parse_aspect(*par, doc_.align, doc_.slice, rl);
  const double vbw = doc_.viewbox.xmax - doc_.viewbox.xmin, vbh = doc_.viewbox.ymax - doc_.viewbox.ymin;
  auto size_attr = [&](const char* a, double vb_len, double def) -> double {
    const std::string_view* at = root.attribute(a);
    if (!at || svg_trim(*at) == "auto") return -1;
    const double v = length(*at, What("attribute ", a), rl, doc_.has_viewbox ? vb_len : def);
    if (v <= 0) error(rl, std::string("attribute ") + a + ": the drawing must have a positive size");
    return v;
  };
  double w = size_attr("width", vbw, 300), h = size_attr("height", vbh, 150);
  if (doc_.has_viewbox) {
    if (w < 0 && h < 0) {
      w = vbw;
      h = vbh;
    } else if (w < 0) {
      w = h * vbw / vbh;
    } else if (h < 0) {
      h = w * vbh / vbw;
    }
  } else {
    if (w < 0) w = 300;
    if (h < 0) h = 150;
    doc_.viewbox = {0, 0, w, h};
  }
  doc_.width = w;
  doc_.height = h;

  // Room for the display list at once (an element has at least one '<'), so that it is not
  // copied as it grows; bounded by the element limit.  Its first kHugePageAdviceMax bytes in huge
  // pages where the system has them: 10^5 lines take about 27 MB, 6 600 first-touch page faults
  // of a few microseconds each in small pages, and a range over the cap would get no advice at all
  // (huge_pages.h: the cap bounds the fresh huge pages one process takes).
  std::size_t elements = 0;
  for (const char* p = text_.data(), *const end = p + text_.size();
       (p = static_cast<const char*>(std::memchr(p, '<', static_cast<std::size_t>(end - p)))) != nullptr; ++p)
    ++elements;
  doc_.items.reserve(std::min(elements, limits_.max_elements));
  advise_huge_pages(doc_.items.data(), std::min(doc_.items.capacity() * sizeof(SvgItem), kHugePageAdviceMax));
  top_.viewport = {vbw > 0 && doc_.has_viewbox ? vbw : w, vbh > 0 && doc_.has_viewbox ? vbh : h};
}

bool Parser::enter(const SvgElement& n) {
  // The element inherits style, transform and viewport from its group (the root from top_).
  SvgFrame f = stack_.empty() ? top_ : stack_.back();
  f.depth = stack_.empty() ? 0 : stack_.back().depth + 1;
  const int line = line_of(n);
  if (++visited_ > limits_.max_elements) error(line, "more than " + std::to_string(limits_.max_elements) + " elements");
  if (f.depth > limits_.max_depth) error(line, "elements nested deeper than " + std::to_string(limits_.max_depth) + " levels");
  std::string_view name = n.name;
  if (name.rfind("svg:", 0) == 0) name = name.substr(4);
  if (name.find(':') != std::string_view::npos) return false;  // another namespace (editor metadata)
  element_ = name;
  const bool is_root = first_;
  first_ = false;

  static constexpr std::string_view kSilent[] = {"defs", "symbol", "title", "desc", "metadata", "clipPath", "mask", "marker",
                                                 "pattern", "linearGradient", "radialGradient", "filter", "script"};
  if (std::find(std::begin(kSilent), std::end(kSilent), name) != std::end(kSilent)) return false;
  static constexpr std::string_view kShapes[] = {"line", "polyline", "polygon", "rect", "circle", "ellipse", "path"};
  const auto shape_name = std::find(std::begin(kShapes), std::end(kShapes), name);
  const bool is_shape = shape_name != std::end(kShapes);
  if (is_shape) name = *shape_name;  // the static name, which the display list keeps
  const bool is_group = name == "g" || name == "a" || name == "switch" || name == "svg";
  if (!is_shape && !is_group) {
    warn(line, std::string("<").append(name) + "> is not supported; skipped");
    return false;
  }
  const Props p = props_of(n, line);
  if (const auto* d = p.get(SvgProp::Display); d && svg_trim(*d) == "none") return false;
  apply_style(p, f, line);
  if (const auto* t = p.get(SvgProp::Transform)) f.ctm = f.ctm * transform_attr(*t, line);
  if (name == "svg" && !is_root) {
    // A nested viewport: x, y, width, height and its own viewBox (no clipping to it).
    const double x = length_attr(n, "x", 0, line, f.viewport.x), y = length_attr(n, "y", 0, line, f.viewport.y);
    const double nw = length_attr(n, "width", f.viewport.x, line, f.viewport.x);
    const double nh = length_attr(n, "height", f.viewport.y, line, f.viewport.y);
    f.ctm = f.ctm * translate2d(x, y);
    if (const std::string_view* vb = n.attribute("viewBox")) {
      const std::vector<double> v = number_list(*vb, "attribute viewBox", line);
      if (v.size() != 4 || v[2] <= 0 || v[3] <= 0) error(line, "attribute viewBox: expected 4 numbers with positive size");
      std::string align = "xMidYMid";
      bool slice = false;
      if (const std::string_view* par = n.attribute("preserveAspectRatio")) parse_aspect(*par, align, slice, line);
      if (nw > 0 && nh > 0) f.ctm = f.ctm * svg_viewbox_transform({v[0], v[1], v[0] + v[2], v[1] + v[3]}, nw, nh, align, slice);
      f.viewport = {v[2], v[3]};
    } else {
      f.viewport = {nw, nh};
    }
  }
  if (is_shape) {
    shape(n, name, f, line);
    return false;
  }
  stack_.push_back(std::move(f));
  return true;
}

SvgDocument Parser::finish() {
  if (warning_count_ > doc_.warnings.size())
    doc_.warnings.push_back(doc_.name + ": " + std::to_string(warning_count_ - doc_.warnings.size()) + " more warnings");
  return std::move(doc_);
}

SvgDocument Parser::run_dom() {
  check_size();
  // Parsed once, in place, in a copy of the text (the parser writes its terminators into the
  // buffer; text_ stays intact for line numbers).  parse_default less parse_cdata: the flags that
  // change attribute values (entities, whitespace and line-end normalisation) stay, so the values
  // are the same as before; character data is never read.
  std::string buffer(text_);
  pugi::xml_document xml;
  constexpr unsigned kFlags = pugi::parse_escapes | pugi::parse_wconv_attribute | pugi::parse_eol;
  const pugi::xml_parse_result res = xml.load_buffer_inplace(buffer.data(), buffer.size(), kFlags, pugi::encoding_utf8);
  if (!res) error(line_of(res.offset), std::string("malformed XML: ") + res.description());
  std::vector<SvgXmlAttribute> attrs;
  auto element_of = [&](const pugi::xml_node& node) {
    attrs.clear();
    for (const pugi::xml_attribute& a : node.attributes()) attrs.push_back({a.name(), a.value()});
    return SvgElement{node.name(), node.offset_debug(), attrs};
  };
  auto next_element = [](pugi::xml_node c) {
    while (c && c.type() != pugi::node_element) c = c.next_sibling();
    return c;
  };
  const pugi::xml_node root = xml.document_element();
  const SvgElement r = element_of(root);
  root_viewport(r);
  // Document order (painter's order): each open group with its next child element to read.
  std::vector<pugi::xml_node> next;
  if (enter(r)) next.push_back(next_element(root.first_child()));
  while (!next.empty()) {
    const pugi::xml_node c = next.back();
    if (!c) {
      next.pop_back();
      leave();
      continue;
    }
    next.back() = next_element(c.next_sibling());
    if (enter(element_of(c))) next.push_back(next_element(c.first_child()));
  }
  return finish();
}

std::optional<SvgDocument> Parser::run_stream() {
  check_size();
  SvgXmlReader reader(text_);
  std::size_t skipped = 0;  // depth inside an element whose children are not read
  for (;;) {
    switch (reader.next()) {
      case SvgXmlReader::Event::Unsupported:
        return std::nullopt;
      case SvgXmlReader::Event::Done:
        return finish();
      case SvgXmlReader::Event::Start: {
        if (skipped > 0) {
          if (!reader.self_closing()) ++skipped;
          break;
        }
        const SvgElement e{reader.name(), static_cast<std::ptrdiff_t>(reader.offset()), reader.attributes()};
        if (first_) root_viewport(e);
        const bool open = enter(e);
        if (reader.self_closing()) {
          if (open) leave();
        } else if (!open) {
          skipped = 1;
        }
        break;
      }
      case SvgXmlReader::Event::End:
        if (skipped > 0) --skipped;
        else leave();
        break;
    }
  }
}

}  // namespace

SvgDocument parse_svg(std::string_view text, const std::string& name, const SvgLimits& limits) {
  // The pull reader where it reads the text; for anything else, and for every error (so that
  // errors are worded and ordered as the tree reader finds them: malformed XML first), the tree.
  try {
    if (std::optional<SvgDocument> doc = parse_svg_streaming(text, name, limits)) return std::move(*doc);
  } catch (const Error&) {
  }
  return parse_svg_tree(text, name, limits);
}

std::optional<SvgDocument> parse_svg_streaming(std::string_view text, const std::string& name, const SvgLimits& limits) {
  return Parser(text, name, limits).run_stream();
}

SvgDocument parse_svg_tree(std::string_view text, const std::string& name, const SvgLimits& limits) {
  return Parser(text, name, limits).run_dom();
}

SvgDocument load_svg(const std::string& path, const SvgLimits& limits) {
  // Regular files only (a directory, FIFO or device is an Io Error naming the path and why).
  // Mapped where it can be (the parser reads the text once, in place), else read.
  const MappedInputFile mapped(path, limits.max_bytes, "an SVG file");
  if (mapped.mapped()) return parse_svg(mapped.text(), path, limits);
  const std::string text = read_input_file(path, limits.max_bytes, "an SVG file");
  return parse_svg(text, path, limits);
}

}  // namespace softgfx
