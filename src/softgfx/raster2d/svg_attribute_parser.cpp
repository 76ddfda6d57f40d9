// SVG attribute values (svg_attribute_parser.h): the number lists, lengths, transform lists and
// path data read by the one number scanner, the paints and presentation properties resolved
// against the inherited frame.  Every message is "FILE:LINE: what: why", as the element walk's.
#include <softgfx/raster2d/svg_attribute_parser.h>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <numbers>
#include <optional>
#include <sstream>

#include <softgfx/math/portable_hypot.h>
#include <softgfx/math/portable_tan.h>
#include <softgfx/math/transform2d.h>
#include <softgfx/raster2d/svg_color.h>
#include <softgfx/util/error.h>

namespace softgfx {
namespace {

// The property named exactly `name` (attributes are case-sensitive), or -1.  Most attributes
// are geometry (x1, width, d, ...): names that start with none of the properties' letters are
// answered without comparing strings.
int svg_prop_index(std::string_view name) {
  if (name.empty()) return -1;
  switch (name[0]) {
    case 'c': case 'f': case 's': case 'o': case 'v': case 'd': case 't': break;
    default: return -1;
  }
  for (std::size_t i = 0; i < kSvgProps; ++i)
    if (kSvgPropNames[i] == name) return static_cast<int>(i);
  return -1;
}
// The property whose name is `name` in any case (style declarations), or -1.
int svg_prop_index_ci(std::string_view name) {
  for (std::size_t i = 0; i < kSvgProps; ++i)
    if (svg_iequals(name, kSvgPropNames[i])) return static_cast<int>(i);
  return -1;
}

}  // namespace

SvgAttributeParser::Props SvgAttributeParser::props_of(const SvgElement& n, int line) {
  Props p;
  const std::string_view* style = nullptr;
  for (const SvgXmlAttribute& a : n.attributes) {
    if (a.name == "style") {
      if (!style) style = &a.value;  // the first, as pugixml's attribute("style") finds it
    } else {
      p.set(svg_prop_index(a.name), a.value);
    }
  }
  if (style) {
    std::string_view s = *style;
    while (!s.empty()) {
      const std::size_t semi = s.find(';');
      const std::string_view decl = s.substr(0, semi);
      s = semi == std::string_view::npos ? std::string_view{} : s.substr(semi + 1);
      if (svg_trim(decl).empty()) continue;
      const std::size_t colon = decl.find(':');
      if (colon == std::string_view::npos) error(line, "style: '" + std::string(svg_trim(decl)) + "' is not 'property: value'");
      std::string_view value = svg_trim(decl.substr(colon + 1));
      // "!important" makes no difference without style sheets.
      if (const std::size_t imp = value.find("!important"); imp != std::string_view::npos) value = svg_trim(value.substr(0, imp));
      p.set(svg_prop_index_ci(svg_trim(decl.substr(0, colon))), value);
    }
  }
  return p;
}

double SvgAttributeParser::length(std::string_view text, What what, int line, double ref) {
  SvgNumberScanner s(text);
  double v = 0;
  if (!s.number(v)) bad_number(line, s, what.str(), "'" + std::string(text) + "' is not a length");
  if (s.pos() == text.size()) return v;  // no unit: user units (the scanner bounded v)
  const std::string_view unit = svg_trim(text.substr(s.pos()));
  double k = 1;
  if (unit.empty() || svg_iequals(unit, "px")) k = 1;
  else if (svg_iequals(unit, "pt")) k = 96.0 / 72.0;
  else if (svg_iequals(unit, "pc")) k = 16;
  else if (svg_iequals(unit, "mm")) k = 96.0 / 25.4;
  else if (svg_iequals(unit, "cm")) k = 96.0 / 2.54;
  else if (svg_iequals(unit, "in")) k = 96;
  else if (svg_iequals(unit, "em")) k = 16;  // the initial font size of CSS
  else if (svg_iequals(unit, "ex")) k = 8;
  else if (unit == "%") k = ref / 100;
  else error(line, what.str() + ": unknown unit in '" + std::string(text) + "'");
  const double r = v * k;
  if (!(std::fabs(r) <= kMaxSvgNumber)) out_of_range(line, what.str(), std::string(text));
  return r;
}

std::vector<double> SvgAttributeParser::number_list(std::string_view text, std::string_view what, int line) {
  std::vector<double> out;
  number_list(text, what, line, out);
  return out;
}

void SvgAttributeParser::number_list(std::string_view text, std::string_view what, int line, std::vector<double>& out) {
  SvgNumberScanner s(text);
  out.clear();
  while (!s.done()) {
    double v = 0;
    if (!s.number(v))
      bad_number(line, s, std::string(what), "unexpected '" + std::string(1, s.peek()) + "' at character " + std::to_string(s.pos() + 1));
    out.push_back(v);
    s.skip_sep();
  }
}

Mat3 SvgAttributeParser::transform_attr(std::string_view text, int line) {
  Mat3 m = Mat3::identity();
  SvgNumberScanner s(text);
  while (!s.done()) {
    std::string name;
    while (std::isalpha(static_cast<unsigned char>(s.peek()))) {
      name += s.peek();
      s.advance();
    }
    s.skip_ws();
    if (name.empty() || s.peek() != '(')
      error(line, "transform: expected a function such as translate(...) at character " + std::to_string(s.pos() + 1));
    s.advance();
    std::vector<double> a;
    s.skip_ws();
    while (s.peek() != ')') {
      double v = 0;
      if (!s.number(v)) bad_number(line, s, "transform", name + ": malformed arguments");
      a.push_back(v);
      s.skip_sep();
    }
    s.advance();
    auto need = [&](std::initializer_list<std::size_t> counts) {
      for (std::size_t c : counts)
        if (a.size() == c) return;
      error(line, "transform: " + name + " takes " + std::to_string(*counts.begin()) +
                      (counts.size() > 1 ? " or " + std::to_string(*(counts.end() - 1)) : "") + " arguments, got " +
                      std::to_string(a.size()));
    };
    Mat3 t;
    if (name == "matrix") {
      need({6});
      t = Mat3::identity();
      t.m[0] = {a[0], a[2], a[4]};
      t.m[1] = {a[1], a[3], a[5]};
    } else if (name == "translate") {
      need({1, 2});
      t = translate2d(a[0], a.size() > 1 ? a[1] : 0);
    } else if (name == "scale") {
      need({1, 2});
      t = scale2d(a[0], a.size() > 1 ? a[1] : a[0]);
    } else if (name == "rotate") {
      need({1, 3});
      t = a.size() == 1 ? rotate2d(a[0]) : rotate2d_about(a[0], a[1], a[2]);
    } else if (name == "skewX") {
      need({1});
      t = shear_x(portable_tan(a[0] * std::numbers::pi / 180));
    } else if (name == "skewY") {
      need({1});
      t = shear_y(portable_tan(a[0] * std::numbers::pi / 180));
    } else {
      error(line, "transform: unknown function '" + name + "'");
    }
    m = m * t;  // "A B" applies B first, as in the transform module
    s.skip_sep();
  }
  return m;
}

SvgPaint SvgAttributeParser::paint(std::string_view v0, const SvgPaint& inherited, Rgba8 current, const char* prop, int line) {
  const std::string_view v = svg_trim(v0);
  if (v == "inherit") return inherited;
  if (v == "none") return {true, kBlack8};
  if (v == "currentColor") return {false, current};
  if (v.rfind("url(", 0) == 0) {
    // Paint servers (gradients, patterns) are not part of the subset: use the fallback colour
    // written after the reference, else nothing.
    const std::size_t close = v.find(')');
    const std::string fallback = close == std::string::npos ? "" : std::string(svg_trim(std::string_view(v).substr(close + 1)));
    warn(line, std::string(prop) + ": paint server '" + std::string(v.substr(0, close == std::string::npos ? v.size() : close + 1)) +
                   "' is not supported; " + (fallback.empty() ? "not painted" : "using " + fallback));
    if (fallback.empty()) return {true, kBlack8};
    return paint(fallback, inherited, current, prop, line);
  }
  const auto c = parse_svg_color(v);
  if (!c) error(line, std::string(prop) + ": '" + std::string(v) + "' is not a colour");
  return {false, *c};
}

void SvgAttributeParser::apply_style(const Props& p, SvgFrame& f, int line) {
  auto opacity = [&](std::string_view v, const char* what) {
    double o = 0;
    const std::string_view t = svg_trim(v);
    if (!t.empty() && t.back() == '%') o = number_attr(t.substr(0, t.size() - 1), what, line) / 100;
    else o = number_attr(t, what, line);
    return std::clamp(o, 0.0, 1.0);
  };
  const auto S = [](std::string_view v) { return std::string(v); };  // for messages
  if (const auto* v = p.get(SvgProp::Color); v && svg_trim(*v) != "inherit") {
    const auto c = parse_svg_color(*v);
    if (!c) error(line, "color: '" + S(*v) + "' is not a colour");
    f.color = *c;
  }
  if (const auto* v = p.get(SvgProp::Fill)) f.style.fill = paint(*v, f.style.fill, f.color, "fill", line);
  if (const auto* v = p.get(SvgProp::Stroke)) f.style.stroke = paint(*v, f.style.stroke, f.color, "stroke", line);
  if (const auto* v = p.get(SvgProp::FillRule); v && svg_trim(*v) != "inherit") {
    const std::string_view r = svg_trim(*v);
    if (const std::optional<FillRule> rule = find_enum(kFillRuleNames, r)) f.style.fill_rule = *rule;
    else
      error(line, "fill-rule: '" + S(r) + "' is not " + std::string(enum_name(kFillRuleNames, FillRule::NonZero)) + " or " +
                      std::string(enum_name(kFillRuleNames, FillRule::EvenOdd)));
  }
  if (const auto* v = p.get(SvgProp::StrokeWidth); v && svg_trim(*v) != "inherit") {
    // The normalised diagonal for a percentage, formed only for one (most widths are numbers).
    const bool percent = v->find('%') != std::string_view::npos;
    const double diag = percent ? portable_hypot(f.viewport.x, f.viewport.y) / std::numbers::sqrt2 : 0;
    const double w = length(*v, "stroke-width", line, diag);
    if (w < 0) error(line, "stroke-width: '" + S(*v) + "' is negative");
    f.style.stroke_style.width = w;
  }
  if (const auto* v = p.get(SvgProp::StrokeLinecap); v && svg_trim(*v) != "inherit") {
    const std::string_view c = svg_trim(*v);
    if (const std::optional<LineCap> cap = find_enum(kLineCapNames, c)) f.style.stroke_style.cap = *cap;
    else error(line, "stroke-linecap: '" + S(c) + "' is not " + enum_choices(kLineCapNames));
  }
  if (const auto* v = p.get(SvgProp::StrokeLinejoin); v && svg_trim(*v) != "inherit") {
    const std::string_view j = svg_trim(*v);
    if (const std::optional<LineJoin> join = find_enum(kLineJoinNames, j)) f.style.stroke_style.join = *join;
    else error(line, "stroke-linejoin: '" + S(j) + "' is not " + enum_choices(kLineJoinNames));
  }
  if (const auto* v = p.get(SvgProp::StrokeMiterlimit); v && svg_trim(*v) != "inherit") {
    const double m = number_attr(*v, "stroke-miterlimit", line);
    if (m < 1) error(line, "stroke-miterlimit: '" + S(*v) + "' is less than 1");
    f.style.stroke_style.miter_limit = m;
  }
  if (const auto* v = p.get(SvgProp::FillOpacity); v && svg_trim(*v) != "inherit") f.style.fill_opacity = opacity(*v, "fill-opacity");
  if (const auto* v = p.get(SvgProp::StrokeOpacity); v && svg_trim(*v) != "inherit")
    f.style.stroke_opacity = opacity(*v, "stroke-opacity");
  // Group opacity is applied to each shape of the group (exact where the shapes do not overlap).
  if (const auto* v = p.get(SvgProp::Opacity); v && svg_trim(*v) != "inherit") f.style.opacity *= opacity(*v, "opacity");
  if (const auto* v = p.get(SvgProp::Visibility)) {
    const std::string_view s = svg_trim(*v);
    if (s == "hidden" || s == "collapse") f.visible = false;
    else if (s == "visible") f.visible = true;
  }
  if (const auto* v = p.get(SvgProp::StrokeDasharray); v && svg_trim(*v) != "none" && svg_trim(*v) != "inherit")
    warn(line, "stroke-dasharray is not supported; the stroke is drawn solid");
}

void SvgAttributeParser::parse_aspect(std::string_view text, std::string& align, bool& slice, int line) {
  std::istringstream in{std::string(text)};
  std::string tok;
  std::vector<std::string> toks;
  while (in >> tok) toks.push_back(tok);
  std::size_t i = 0;
  if (i < toks.size() && toks[i] == "defer") ++i;
  if (i >= toks.size()) error(line, "preserveAspectRatio: missing alignment");
  const std::string& a = toks[i++];
  static const char* const kAligns[] = {"none",     "xMinYMin", "xMidYMin", "xMaxYMin", "xMinYMid",
                                        "xMidYMid", "xMaxYMid", "xMinYMax", "xMidYMax", "xMaxYMax"};
  if (std::find(std::begin(kAligns), std::end(kAligns), a) == std::end(kAligns))
    error(line, "preserveAspectRatio: unknown alignment '" + a + "'");
  align = a;
  slice = false;
  if (i < toks.size()) {
    if (toks[i] == "slice") slice = true;
    else if (toks[i] != "meet") error(line, "preserveAspectRatio: '" + toks[i] + "' is not meet or slice");
    ++i;
  }
  if (i < toks.size()) error(line, "preserveAspectRatio: unexpected '" + toks[i] + "'");
}

void SvgAttributeParser::path_data(std::string_view d, Path2& path, int line) {
  SvgNumberScanner s(d);
  char cmd = 0;
  Vec2 cur{}, start{};
  Vec2 last_ctrl{};
  char prev = 0;  // previous command (upper case) for the smooth forms
  std::size_t count = 0;
  auto bad = [&](const std::string& what) -> void {
    error(line, "path data: " + what + " at character " + std::to_string(s.pos() + 1));
  };
  auto num = [&]() {
    double v = 0;
    s.skip_sep();
    if (!s.number(v)) {
      if (!s.out_of_range().empty())
        error(line, std::string("<").append(element_) + "> attribute d: '" + s.out_of_range() + "' at character " +
                        std::to_string(s.pos() + 1) + " is out of range (at most 1e15 in magnitude)");
      bad(std::string("expected a number for '") + cmd + "'");
    }
    return v;
  };
  auto pt = [&](bool rel) {
    const double x = num();
    const double y = num();
    return rel ? Vec2{cur.x + x, cur.y + y} : Vec2{x, y};
  };
  while (!s.done()) {
    const char c = s.peek();
    if (std::isalpha(static_cast<unsigned char>(c))) {
      cmd = c;
      s.advance();
      if (std::string_view("MmLlHhVvCcSsQqTtAaZz").find(cmd) == std::string_view::npos)
        bad(std::string("unknown command '") + cmd + "'");
    } else if (cmd == 0) {
      bad("path data must start with M or m");
    } else if (cmd == 'Z' || cmd == 'z') {
      bad("numbers after Z");
    }
    if (prev == 0 && cmd != 'M' && cmd != 'm') bad("path data must start with M or m");
    const bool rel = std::islower(static_cast<unsigned char>(cmd)) != 0;
    const char up = static_cast<char>(std::toupper(static_cast<unsigned char>(cmd)));
    switch (up) {
      case 'M':
        cur = start = pt(rel);
        path.move_to(cur);
        // Further coordinate pairs are implicit line-tos.
        cmd = rel ? 'l' : 'L';
        break;
      case 'L':
        cur = pt(rel);
        path.line_to(cur);
        break;
      case 'H': {
        const double x = num();
        cur = {rel ? cur.x + x : x, cur.y};
        path.line_to(cur);
        break;
      }
      case 'V': {
        const double y = num();
        cur = {cur.x, rel ? cur.y + y : y};
        path.line_to(cur);
        break;
      }
      case 'C': {
        const Vec2 c1 = pt(rel), c2 = pt(rel), p = pt(rel);
        path.cubic_to(c1, c2, p);
        last_ctrl = c2;
        cur = p;
        break;
      }
      case 'S': {
        // The first control point reflects the previous cubic's second one.
        const Vec2 c1 = (prev == 'C' || prev == 'S') ? cur * 2.0 - last_ctrl : cur;
        const Vec2 c2 = pt(rel), p = pt(rel);
        path.cubic_to(c1, c2, p);
        last_ctrl = c2;
        cur = p;
        break;
      }
      case 'Q': {
        const Vec2 c1 = pt(rel), p = pt(rel);
        path.quad_to(c1, p);
        last_ctrl = c1;
        cur = p;
        break;
      }
      case 'T': {
        const Vec2 c1 = (prev == 'Q' || prev == 'T') ? cur * 2.0 - last_ctrl : cur;
        const Vec2 p = pt(rel);
        path.quad_to(c1, p);
        last_ctrl = c1;
        cur = p;
        break;
      }
      case 'A': {
        const double rx = num(), ry = num(), phi = num();
        bool large = false, sweep = false;
        s.skip_sep();
        if (!s.flag(large)) bad("expected the large-arc flag 0 or 1");
        s.skip_sep();
        if (!s.flag(sweep)) bad("expected the sweep flag 0 or 1");
        const Vec2 p = pt(rel);
        path.arc_to(rx, ry, phi, large, sweep, p);
        cur = p;
        break;
      }
      case 'Z':
        path.close();
        cur = start;
        break;
    }
    prev = up == 'M' ? 'M' : up;
    if (++count % 4096 == 0) count_commands(4096, line);
    s.skip_sep();
  }
  count_commands(count % 4096, line);
}

}  // namespace softgfx
