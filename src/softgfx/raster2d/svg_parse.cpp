// The SVG reader: the elements in document order, from the pull reader of SVG's XML subset
// (svg_xml_reader.h, one pass, no tree) or, for any other text, from pugixml's tree (parsed in
// place, once; the reference, which also words every XML error); an explicit stack of the open
// groups (nesting depth costs heap, not call stack) resolves inherited style and transforms and
// every shape becomes a path in user units.  Attribute values are string_views into the text and
// numbers are read by from_chars: nothing is allocated per attribute, only per shape (its
// display-list item and path).  Invariant: both element sources give the same document.
#include <softgfx/raster2d/svg.h>

#include <algorithm>
#include <array>
#include <charconv>
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <numbers>
#include <optional>
#include <span>
#include <sstream>

#include <pugixml.hpp>

#include <softgfx/math/portable_hypot.h>
#include <softgfx/math/portable_tan.h>
#include <softgfx/math/transform2d.h>
#include <softgfx/raster2d/svg_color.h>
#include <softgfx/raster2d/svg_parse_paths.h>
#include <softgfx/raster2d/svg_xml_reader.h>
#include <softgfx/util/double_chars.h>
#include <softgfx/util/error.h>
#include <softgfx/util/huge_pages.h>
#include <softgfx/util/input_file.h>
#include <softgfx/util/mapped_input_file.h>

namespace softgfx {
namespace {

bool is_ws(char c) { return c == ' ' || c == '\t' || c == '\n' || c == '\r' || c == '\f'; }

std::string_view trim(std::string_view t) {
  while (!t.empty() && is_ws(t.front())) t.remove_prefix(1);
  while (!t.empty() && is_ws(t.back())) t.remove_suffix(1);
  return t;
}

char lower_ascii(char c) { return c >= 'A' && c <= 'Z' ? static_cast<char>(c - 'A' + 'a') : c; }

// Whether t, lower-cased (ASCII), equals the lower-case `lc`.
bool iequals(std::string_view t, std::string_view lc) {
  if (t.size() != lc.size()) return false;
  for (std::size_t i = 0; i < t.size(); ++i)
    if (lower_ascii(t[i]) != lc[i]) return false;
  return true;
}

// The presentation properties the reader uses (presentation attributes and style declarations).
enum class Prop {
  Color, Fill, Stroke, FillRule, StrokeWidth, StrokeLinecap, StrokeLinejoin, StrokeMiterlimit,
  FillOpacity, StrokeOpacity, Opacity, Visibility, StrokeDasharray, Display, Transform
};
constexpr std::string_view kPropNames[] = {"color", "fill", "stroke", "fill-rule", "stroke-width", "stroke-linecap",
                                           "stroke-linejoin", "stroke-miterlimit", "fill-opacity", "stroke-opacity",
                                           "opacity", "visibility", "stroke-dasharray", "display", "transform"};
constexpr std::size_t kProps = std::size(kPropNames);

// The property named exactly `name` (attributes are case-sensitive), or -1.  Most attributes
// are geometry (x1, width, d, ...): names that start with none of the properties' letters are
// answered without comparing strings.
int prop_index(std::string_view name) {
  if (name.empty()) return -1;
  switch (name[0]) {
    case 'c': case 'f': case 's': case 'o': case 'v': case 'd': case 't': break;
    default: return -1;
  }
  for (std::size_t i = 0; i < kProps; ++i)
    if (kPropNames[i] == name) return static_cast<int>(i);
  return -1;
}
// The property whose name is `name` in any case (style declarations), or -1.
int prop_index_ci(std::string_view name) {
  for (std::size_t i = 0; i < kProps; ++i)
    if (iequals(name, kPropNames[i])) return static_cast<int>(i);
  return -1;
}

// A reader of the number lists of SVG attributes (points, viewBox, path data, transforms):
// numbers separated by whitespace and/or one comma, "1.5.5" read as 1.5 and .5, "10-20" as 10 and
// −20, exponents allowed.
class Scanner {
 public:
  explicit Scanner(std::string_view t) : t_(t) {}
  void skip_ws() {
    while (i_ < t_.size() && is_ws(t_[i_])) ++i_;
  }
  // Whitespace, then at most one comma with whitespace around it.
  void skip_sep() {
    skip_ws();
    if (i_ < t_.size() && t_[i_] == ',') {
      ++i_;
      skip_ws();
    }
  }
  bool done() {
    skip_ws();
    return i_ >= t_.size();
  }
  char peek() const { return i_ < t_.size() ? t_[i_] : '\0'; }
  void advance() { ++i_; }
  std::size_t pos() const { return i_; }

  bool at_number() {
    skip_ws();
    const char c = peek();
    return (c >= '0' && c <= '9') || c == '.' || c == '-' || c == '+';
  }

  // The number at the current position (after whitespace), or false.
  bool number(double& v) {
    skip_ws();
    const std::size_t start = i_;
    std::size_t j = i_;
    if (j < t_.size() && (t_[j] == '+' || t_[j] == '-')) ++j;
    const std::size_t digits_start = j;
    while (j < t_.size() && t_[j] >= '0' && t_[j] <= '9') ++j;
    bool any = j > digits_start;
    if (j < t_.size() && t_[j] == '.') {
      ++j;
      const std::size_t f = j;
      while (j < t_.size() && t_[j] >= '0' && t_[j] <= '9') ++j;
      any = any || j > f;
    }
    if (!any) return false;
    if (j < t_.size() && (t_[j] == 'e' || t_[j] == 'E')) {
      std::size_t k = j + 1;
      if (k < t_.size() && (t_[k] == '+' || t_[k] == '-')) ++k;
      const std::size_t e = k;
      while (k < t_.size() && t_[k] >= '0' && t_[k] <= '9') ++k;
      if (k > e) j = k;  // "2em" is 2 followed by a unit, not an exponent
    }
    std::string_view num = t_.substr(start, j - start);
    if (!num.empty() && num.front() == '+') num.remove_prefix(1);
    if (fast_decimal(num, v)) {  // within ±10^15 (kMaxSvgNumber)
      i_ = j;
      return true;
    }
    double r = 0;
    auto [end, ec] = double_from_chars(num.data(), num.data() + num.size(), r);
    if (end != num.data() + num.size()) return false;
    if (ec == std::errc::result_out_of_range) {
      // Overflow or underflow: strtod tells them apart (±HUGE_VAL or a value below 1); an
      // underflow is the nearest double, zero.
      const double s = std::strtod(std::string(num).c_str(), nullptr);
      if (std::fabs(s) < 1) r = 0 * s;
      else r = s;
    } else if (ec != std::errc{}) {
      return false;
    }
    // Huge values are refused here, before any arithmetic: every product of geometry and
    // transforms then stays finite (see kMaxSvgNumber).
    if (!(std::fabs(r) <= kMaxSvgNumber)) {
      out_of_range_ = std::string(t_.substr(start, j - start));
      return false;
    }
    v = r;
    i_ = j;
    return true;
  }
  // Clinger's fast path: a decimal "[-]d…d[.d…d]" of at most 15 digits is m / 10^k with the
  // integer m < 2^53 and 10^k (k ≤ 15) exact doubles, so the one IEEE division is the correctly
  // rounded value, the same double as from_chars' (−0 included).  False for anything else.
  static bool fast_decimal(std::string_view num, double& v) {
    static constexpr double kPow10[] = {1e0, 1e1, 1e2, 1e3, 1e4, 1e5, 1e6, 1e7, 1e8, 1e9, 1e10, 1e11, 1e12, 1e13, 1e14, 1e15};
    std::size_t i = 0;
    const bool neg = !num.empty() && num[0] == '-';
    if (neg) ++i;
    std::uint64_t m = 0;
    int digits = 0, frac = -1;
    for (; i < num.size(); ++i) {
      const char c = num[i];
      if (c >= '0' && c <= '9') {
        if (++digits > 15) return false;
        m = m * 10 + static_cast<std::uint64_t>(c - '0');
        if (frac >= 0) ++frac;
      } else if (c == '.' && frac < 0) {
        frac = 0;
      } else {
        return false;  // an exponent
      }
    }
    if (digits == 0) return false;
    const double r = static_cast<double>(m) / kPow10[frac < 0 ? 0 : frac];
    v = neg ? -r : r;
    return true;
  }

  // After number() failed: the number it refused for its magnitude, else empty.
  const std::string& out_of_range() const { return out_of_range_; }

  // An arc flag: a single '0' or '1' (they may be written without separators: "a1 1 0 00 10 10").
  bool flag(bool& f) {
    skip_ws();
    if (peek() == '0' || peek() == '1') {
      f = peek() == '1';
      ++i_;
      return true;
    }
    return false;
  }

 private:
  std::string_view t_;
  std::size_t i_ = 0;
  std::string out_of_range_;
};

// One element as either reader gives it: its name, the offset of the name in the text (for line
// numbers) and its attributes in document order.
struct SvgElement {
  std::string_view name;
  std::ptrdiff_t offset = 0;
  std::span<const SvgXmlAttribute> attributes;
  // The first attribute of that name (as pugixml's attribute(name) finds it), or null.
  const std::string_view* attribute(std::string_view n) const {
    for (const SvgXmlAttribute& a : attributes)  // (the first character before any memcmp)
      if (a.name.size() == n.size() && (n.empty() || a.name[0] == n[0]) && a.name == n) return &a.value;
    return nullptr;
  }
  std::string_view value_or_empty(std::string_view n) const {
    const std::string_view* v = attribute(n);
    return v ? *v : std::string_view{};
  }
};

struct Frame {
  SvgStyle style;
  Rgba8 color = kBlack8;     // the 'color' property, for currentColor
  Mat3 ctm = Mat3::identity();
  Vec2 viewport{300, 150};  // for percentage lengths
  bool visible = true;
  int depth = 0;
};

class Parser {
 public:
  Parser(std::string_view text, const std::string& name, const SvgLimits& limits)
      : text_(text), limits_(limits) {
    doc_.name = name;
  }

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
  [[noreturn]] void error(int line, const std::string& msg) const {
    fail(doc_.name + ":" + std::to_string(line) + ": " + msg);
  }
  // The error for a number the scanner refused: out of range (naming the element, as the number
  // may come from anywhere in it), else `msg` after `what`.
  [[noreturn]] void bad_number(int line, const Scanner& s, const std::string& what, const std::string& msg) const {
    if (!s.out_of_range().empty()) out_of_range(line, what, s.out_of_range());
    error(line, what + ": " + msg);
  }
  [[noreturn]] void out_of_range(int line, const std::string& what, const std::string& text) const {
    error(line, "<" + std::string(element_) + "> " + what + ": '" + text + "' is out of range (at most 1e15 in magnitude)");
  }
  void warn(int line, const std::string& msg) {
    ++warning_count_;
    if (doc_.warnings.size() < kMaxWarnings) doc_.warnings.push_back(doc_.name + ":" + std::to_string(line) + ": " + msg);
  }

  // Attribute values (views into the parsed buffer): the style attribute's declarations override
  // presentation attributes.
  struct Props {
    std::array<std::string_view, kProps> v{};
    std::array<bool, kProps> has{};
    const std::string_view* get(Prop k) const {
      const auto i = static_cast<std::size_t>(k);
      return has[i] ? &v[i] : nullptr;
    }
    void set(int i, std::string_view value) {
      if (i < 0) return;
      v[static_cast<std::size_t>(i)] = value;
      has[static_cast<std::size_t>(i)] = true;
    }
  };
  Props props_of(const SvgElement& n, int line);

  // What a message names: `prefix` then `name` ("attribute " "x1", or "stroke-width" alone); the
  // string is built only for an error.
  struct What {
    std::string_view prefix, name;
    What(const char* n) : name(n) {}  // NOLINT(google-explicit-constructor): labels are literals
    What(std::string_view p, std::string_view n) : prefix(p), name(n) {}
    std::string str() const { return std::string(prefix) + std::string(name); }
  };

  double number_attr(std::string_view text, What what, int line) {
    Scanner s(text);
    double v = 0;
    if (!s.number(v)) bad_number(line, s, what.str(), "'" + std::string(text) + "' is not a number");
    if (!s.done()) error(line, what.str() + ": '" + std::string(text) + "' is not a number");
    return v;
  }
  // A length in user units: a number with an optional unit (px, pt, pc, mm, cm, in, em, ex) or a
  // percentage of `ref`.
  double length(std::string_view text, What what, int line, double ref);
  double length_attr(const SvgElement& n, const char* attr, double def, int line, double ref) {
    const std::string_view* a = n.attribute(attr);
    if (!a) return def;
    return length(*a, What("attribute ", attr), line, ref);
  }
  std::vector<double> number_list(std::string_view text, std::string_view what, int line);
  // The same into `out` (cleared first; its capacity is reused from shape to shape).
  void number_list(std::string_view text, std::string_view what, int line, std::vector<double>& out);
  Mat3 transform_attr(std::string_view text, int line);
  void apply_style(const Props& p, Frame& f, int line);
  SvgPaint paint(std::string_view v, const SvgPaint& inherited, Rgba8 current, const char* prop, int line);
  void parse_aspect(std::string_view text, std::string& align, bool& slice, int line);
  void path_data(std::string_view d, Path2& path, int line);
  void shape(const SvgElement& n, std::string_view name, const Frame& f, int line);
  void check_size() const;
  // The root element's viewport (width, height, viewBox, preserveAspectRatio).
  void root_viewport(const SvgElement& root);
  // Reads an element (style, transform, viewport; a shape into the display list) as the child of
  // the innermost open group; true if it is a group whose children are to be read next (it is
  // then open until leave()).
  bool enter(const SvgElement& n);
  void leave() { stack_.pop_back(); }
  SvgDocument finish();
  void count_commands(std::size_t n, int line) {
    commands_ += n;
    if (commands_ > limits_.max_path_commands)
      error(line, "the drawing has more than " + std::to_string(limits_.max_path_commands) + " path segments");
  }

  static constexpr std::size_t kMaxWarnings = 20;
  std::string_view text_;
  SvgLimits limits_;
  SvgDocument doc_;
  mutable std::size_t line_pos_ = 0, line_count_ = 0;  // newlines before text_[line_pos_]
  std::vector<double> numbers_;                          // reused by the shapes' point lists
  std::size_t commands_ = 0, warning_count_ = 0;
  std::string_view element_ = "svg";  // the element being read, for messages (a view into the buffer)
  std::vector<Frame> stack_;          // the open groups
  Frame top_;                         // the root's parent: initial style, root viewport
  std::size_t visited_ = 0;           // elements read
  bool first_ = true;                 // the next element is the root
};

Parser::Props Parser::props_of(const SvgElement& n, int line) {
  Props p;
  const std::string_view* style = nullptr;
  for (const SvgXmlAttribute& a : n.attributes) {
    if (a.name == "style") {
      if (!style) style = &a.value;  // the first, as pugixml's attribute("style") finds it
    } else {
      p.set(prop_index(a.name), a.value);
    }
  }
  if (style) {
    std::string_view s = *style;
    while (!s.empty()) {
      const std::size_t semi = s.find(';');
      const std::string_view decl = s.substr(0, semi);
      s = semi == std::string_view::npos ? std::string_view{} : s.substr(semi + 1);
      if (trim(decl).empty()) continue;
      const std::size_t colon = decl.find(':');
      if (colon == std::string_view::npos) error(line, "style: '" + std::string(trim(decl)) + "' is not 'property: value'");
      std::string_view value = trim(decl.substr(colon + 1));
      // "!important" makes no difference without style sheets.
      if (const std::size_t imp = value.find("!important"); imp != std::string_view::npos) value = trim(value.substr(0, imp));
      p.set(prop_index_ci(trim(decl.substr(0, colon))), value);
    }
  }
  return p;
}

double Parser::length(std::string_view text, What what, int line, double ref) {
  Scanner s(text);
  double v = 0;
  if (!s.number(v)) bad_number(line, s, what.str(), "'" + std::string(text) + "' is not a length");
  const std::string_view unit = trim(text.substr(s.pos()));
  double k = 1;
  if (unit.empty() || iequals(unit, "px")) k = 1;
  else if (iequals(unit, "pt")) k = 96.0 / 72.0;
  else if (iequals(unit, "pc")) k = 16;
  else if (iequals(unit, "mm")) k = 96.0 / 25.4;
  else if (iequals(unit, "cm")) k = 96.0 / 2.54;
  else if (iequals(unit, "in")) k = 96;
  else if (iequals(unit, "em")) k = 16;  // the initial font size of CSS
  else if (iequals(unit, "ex")) k = 8;
  else if (unit == "%") k = ref / 100;
  else error(line, what.str() + ": unknown unit in '" + std::string(text) + "'");
  const double r = v * k;
  if (!(std::fabs(r) <= kMaxSvgNumber)) out_of_range(line, what.str(), std::string(text));
  return r;
}

std::vector<double> Parser::number_list(std::string_view text, std::string_view what, int line) {
  std::vector<double> out;
  number_list(text, what, line, out);
  return out;
}

void Parser::number_list(std::string_view text, std::string_view what, int line, std::vector<double>& out) {
  Scanner s(text);
  out.clear();
  while (!s.done()) {
    double v = 0;
    if (!s.number(v))
      bad_number(line, s, std::string(what), "unexpected '" + std::string(1, s.peek()) + "' at character " + std::to_string(s.pos() + 1));
    out.push_back(v);
    s.skip_sep();
  }
}

Mat3 Parser::transform_attr(std::string_view text, int line) {
  Mat3 m = Mat3::identity();
  Scanner s(text);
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

SvgPaint Parser::paint(std::string_view v0, const SvgPaint& inherited, Rgba8 current, const char* prop, int line) {
  const std::string_view v = trim(v0);
  if (v == "inherit") return inherited;
  if (v == "none") return {true, kBlack8};
  if (v == "currentColor") return {false, current};
  if (v.rfind("url(", 0) == 0) {
    // Paint servers (gradients, patterns) are not part of the subset: use the fallback colour
    // written after the reference, else nothing.
    const std::size_t close = v.find(')');
    const std::string fallback = close == std::string::npos ? "" : std::string(trim(std::string_view(v).substr(close + 1)));
    warn(line, std::string(prop) + ": paint server '" + std::string(v.substr(0, close == std::string::npos ? v.size() : close + 1)) +
                   "' is not supported; " + (fallback.empty() ? "not painted" : "using " + fallback));
    if (fallback.empty()) return {true, kBlack8};
    return paint(fallback, inherited, current, prop, line);
  }
  const auto c = parse_svg_color(v);
  if (!c) error(line, std::string(prop) + ": '" + std::string(v) + "' is not a colour");
  return {false, *c};
}

void Parser::apply_style(const Props& p, Frame& f, int line) {
  auto opacity = [&](std::string_view v, const char* what) {
    double o = 0;
    const std::string_view t = trim(v);
    if (!t.empty() && t.back() == '%') o = number_attr(t.substr(0, t.size() - 1), what, line) / 100;
    else o = number_attr(t, what, line);
    return std::clamp(o, 0.0, 1.0);
  };
  const auto S = [](std::string_view v) { return std::string(v); };  // for messages
  if (const auto* v = p.get(Prop::Color); v && trim(*v) != "inherit") {
    const auto c = parse_svg_color(*v);
    if (!c) error(line, "color: '" + S(*v) + "' is not a colour");
    f.color = *c;
  }
  if (const auto* v = p.get(Prop::Fill)) f.style.fill = paint(*v, f.style.fill, f.color, "fill", line);
  if (const auto* v = p.get(Prop::Stroke)) f.style.stroke = paint(*v, f.style.stroke, f.color, "stroke", line);
  if (const auto* v = p.get(Prop::FillRule); v && trim(*v) != "inherit") {
    const std::string_view r = trim(*v);
    if (const std::optional<FillRule> rule = find_enum(kFillRuleNames, r)) f.style.fill_rule = *rule;
    else
      error(line, "fill-rule: '" + S(r) + "' is not " + std::string(enum_name(kFillRuleNames, FillRule::NonZero)) + " or " +
                      std::string(enum_name(kFillRuleNames, FillRule::EvenOdd)));
  }
  if (const auto* v = p.get(Prop::StrokeWidth); v && trim(*v) != "inherit") {
    const double diag = portable_hypot(f.viewport.x, f.viewport.y) / std::numbers::sqrt2;
    const double w = length(*v, "stroke-width", line, diag);
    if (w < 0) error(line, "stroke-width: '" + S(*v) + "' is negative");
    f.style.stroke_style.width = w;
  }
  if (const auto* v = p.get(Prop::StrokeLinecap); v && trim(*v) != "inherit") {
    const std::string_view c = trim(*v);
    if (const std::optional<LineCap> cap = find_enum(kLineCapNames, c)) f.style.stroke_style.cap = *cap;
    else error(line, "stroke-linecap: '" + S(c) + "' is not " + enum_choices(kLineCapNames));
  }
  if (const auto* v = p.get(Prop::StrokeLinejoin); v && trim(*v) != "inherit") {
    const std::string_view j = trim(*v);
    if (const std::optional<LineJoin> join = find_enum(kLineJoinNames, j)) f.style.stroke_style.join = *join;
    else error(line, "stroke-linejoin: '" + S(j) + "' is not " + enum_choices(kLineJoinNames));
  }
  if (const auto* v = p.get(Prop::StrokeMiterlimit); v && trim(*v) != "inherit") {
    const double m = number_attr(*v, "stroke-miterlimit", line);
    if (m < 1) error(line, "stroke-miterlimit: '" + S(*v) + "' is less than 1");
    f.style.stroke_style.miter_limit = m;
  }
  if (const auto* v = p.get(Prop::FillOpacity); v && trim(*v) != "inherit") f.style.fill_opacity = opacity(*v, "fill-opacity");
  if (const auto* v = p.get(Prop::StrokeOpacity); v && trim(*v) != "inherit")
    f.style.stroke_opacity = opacity(*v, "stroke-opacity");
  // Group opacity is applied to each shape of the group (exact where the shapes do not overlap).
  if (const auto* v = p.get(Prop::Opacity); v && trim(*v) != "inherit") f.style.opacity *= opacity(*v, "opacity");
  if (const auto* v = p.get(Prop::Visibility)) {
    const std::string_view s = trim(*v);
    if (s == "hidden" || s == "collapse") f.visible = false;
    else if (s == "visible") f.visible = true;
  }
  if (const auto* v = p.get(Prop::StrokeDasharray); v && trim(*v) != "none" && trim(*v) != "inherit")
    warn(line, "stroke-dasharray is not supported; the stroke is drawn solid");
}

void Parser::parse_aspect(std::string_view text, std::string& align, bool& slice, int line) {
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

void Parser::path_data(std::string_view d, Path2& path, int line) {
  Scanner s(d);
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
        error(line, "<" + std::string(element_) + "> attribute d: '" + s.out_of_range() + "' at character " +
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

void Parser::shape(const SvgElement& n, std::string_view name, const Frame& f, int line) {
  SvgItem item;
  item.ctm = f.ctm;
  item.style = f.style;
  item.line = line;
  item.element = name;
  Path2& p = item.path;
  if (name == "line") p.reserve(2);
  const double vw = f.viewport.x, vh = f.viewport.y, diag = portable_hypot(vw, vh) / std::numbers::sqrt2;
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
      rx = ry = length_attr(n, "r", 0, line, diag);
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
  if (f.visible && !p.empty()) doc_.items.push_back(std::move(item));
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
    if (!at || trim(*at) == "auto") return -1;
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
  // copied as it grows; bounded by the element limit.  In huge pages where the system has them
  // (about 27 MB for 10^5 lines: thousands of first-touch page faults otherwise).
  reserve_huge_pages(doc_.items, std::min<std::size_t>(static_cast<std::size_t>(std::count(text_.begin(), text_.end(), '<')),
                                                   limits_.max_elements));
  top_.viewport = {vbw > 0 && doc_.has_viewbox ? vbw : w, vbh > 0 && doc_.has_viewbox ? vbh : h};
}

bool Parser::enter(const SvgElement& n) {
  // The element inherits style, transform and viewport from its group (the root from top_).
  Frame f = stack_.empty() ? top_ : stack_.back();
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
    warn(line, "<" + std::string(name) + "> is not supported; skipped");
    return false;
  }
  const Props p = props_of(n, line);
  if (const auto* d = p.get(Prop::Display); d && trim(*d) == "none") return false;
  apply_style(p, f, line);
  if (const auto* t = p.get(Prop::Transform)) f.ctm = f.ctm * transform_attr(*t, line);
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
