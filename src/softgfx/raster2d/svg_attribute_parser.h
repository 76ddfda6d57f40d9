// The parsing of SVG attribute values for the element walk (svg_parse.cpp): numbers, lengths
// with units, number lists, transform lists, path data, paints and the presentation properties
// (attributes and style declarations), with the messages that name the file, line, element and
// attribute.  Internal to the SVG reader; every value is bounded by kMaxSvgNumber on the way in.
#pragma once

#include <array>
#include <cstddef>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include <softgfx/math/mat.h>
#include <softgfx/raster2d/svg.h>
#include <softgfx/raster2d/svg_number_scanner.h>
#include <softgfx/raster2d/svg_xml_reader.h>
#include <softgfx/util/error.h>

namespace softgfx {

// The presentation properties the reader uses (presentation attributes and style declarations).
enum class SvgProp {
  Color, Fill, Stroke, FillRule, StrokeWidth, StrokeLinecap, StrokeLinejoin, StrokeMiterlimit,
  FillOpacity, StrokeOpacity, Opacity, Visibility, StrokeDasharray, Display, Transform
};
inline constexpr std::string_view kSvgPropNames[] = {"color", "fill", "stroke", "fill-rule", "stroke-width", "stroke-linecap",
                                           "stroke-linejoin", "stroke-miterlimit", "fill-opacity", "stroke-opacity",
                                           "opacity", "visibility", "stroke-dasharray", "display", "transform"};
inline constexpr std::size_t kSvgProps = std::size(kSvgPropNames);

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


// The inherited state of an open group (the root's parent holds the initial values).
struct SvgFrame {
  SvgStyle style;
  Rgba8 color = kBlack8;     // the 'color' property, for currentColor
  Mat3 ctm = Mat3::identity();
  Vec2 viewport{300, 150};  // for percentage lengths
  bool visible = true;
  int depth = 0;
};

// The values of one document's attributes: the messages' context (the document's name and
// warnings, the element being read) and the drawing-wide count of path segments.  The element
// walk derives from it.
class SvgAttributeParser {
 public:
  SvgAttributeParser(const std::string& name, const SvgLimits& limits) : limits_(limits) { doc_.name = name; }

 protected:
  [[noreturn]] void error(int line, const std::string& msg) const {
    fail(doc_.name + ":" + std::to_string(line) + ": " + msg);
  }
  // The error for a number the scanner refused: out of range (naming the element, as the number
  // may come from anywhere in it), else `msg` after `what`.
  [[noreturn]] void bad_number(int line, const SvgNumberScanner& s, const std::string& what, const std::string& msg) const {
    if (!s.out_of_range().empty()) out_of_range(line, what, s.out_of_range());
    error(line, what + ": " + msg);
  }
  [[noreturn]] void out_of_range(int line, const std::string& what, const std::string& text) const {
    error(line, std::string("<").append(element_) + "> " + what + ": '" + text + "' is out of range (at most 1e15 in magnitude)");
  }
  void warn(int line, const std::string& msg) {
    ++warning_count_;
    if (doc_.warnings.size() < kMaxWarnings) doc_.warnings.push_back(doc_.name + ":" + std::to_string(line) + ": " + msg);
  }

  // Attribute values (views into the parsed buffer): the style attribute's declarations override
  // presentation attributes.
  struct Props {
    std::array<std::string_view, kSvgProps> v{};
    std::array<bool, kSvgProps> has{};
    const std::string_view* get(SvgProp k) const {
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
    SvgNumberScanner s(text);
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
  void apply_style(const Props& p, SvgFrame& f, int line);
  SvgPaint paint(std::string_view v, const SvgPaint& inherited, Rgba8 current, const char* prop, int line);
  void parse_aspect(std::string_view text, std::string& align, bool& slice, int line);
  void path_data(std::string_view d, Path2& path, int line);
  void count_commands(std::size_t n, int line) {
    commands_ += n;
    if (commands_ > limits_.max_path_commands)
      error(line, "the drawing has more than " + std::to_string(limits_.max_path_commands) + " path segments");
  }

  static constexpr std::size_t kMaxWarnings = 20;
  SvgLimits limits_;
  SvgDocument doc_;
  std::size_t commands_ = 0, warning_count_ = 0;
  std::string_view element_ = "svg";  // the element being read, for messages (a view into the buffer)
};

}  // namespace softgfx
