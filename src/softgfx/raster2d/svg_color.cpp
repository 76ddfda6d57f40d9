#include <softgfx/raster2d/svg_color.h>

#include <algorithm>
#include <array>
#include <charconv>
#include <cmath>
#include <cctype>
#include <string_view>

#include <softgfx/util/double_chars.h>

namespace softgfx {
namespace {

struct Named {
  const char* name;
  std::uint32_t rgb;  // 0xRRGGBB
};

// Sorted by name for binary search.
constexpr std::array<Named, 147> kNamed{{
    {"aliceblue", 0xF0F8FF}, {"antiquewhite", 0xFAEBD7}, {"aqua", 0x00FFFF}, {"aquamarine", 0x7FFFD4},
    {"azure", 0xF0FFFF}, {"beige", 0xF5F5DC}, {"bisque", 0xFFE4C4}, {"black", 0x000000},
    {"blanchedalmond", 0xFFEBCD}, {"blue", 0x0000FF}, {"blueviolet", 0x8A2BE2}, {"brown", 0xA52A2A},
    {"burlywood", 0xDEB887}, {"cadetblue", 0x5F9EA0}, {"chartreuse", 0x7FFF00}, {"chocolate", 0xD2691E},
    {"coral", 0xFF7F50}, {"cornflowerblue", 0x6495ED}, {"cornsilk", 0xFFF8DC}, {"crimson", 0xDC143C},
    {"cyan", 0x00FFFF}, {"darkblue", 0x00008B}, {"darkcyan", 0x008B8B}, {"darkgoldenrod", 0xB8860B},
    {"darkgray", 0xA9A9A9}, {"darkgreen", 0x006400}, {"darkgrey", 0xA9A9A9}, {"darkkhaki", 0xBDB76B},
    {"darkmagenta", 0x8B008B}, {"darkolivegreen", 0x556B2F}, {"darkorange", 0xFF8C00}, {"darkorchid", 0x9932CC},
    {"darkred", 0x8B0000}, {"darksalmon", 0xE9967A}, {"darkseagreen", 0x8FBC8F}, {"darkslateblue", 0x483D8B},
    {"darkslategray", 0x2F4F4F}, {"darkslategrey", 0x2F4F4F}, {"darkturquoise", 0x00CED1}, {"darkviolet", 0x9400D3},
    {"deeppink", 0xFF1493}, {"deepskyblue", 0x00BFFF}, {"dimgray", 0x696969}, {"dimgrey", 0x696969},
    {"dodgerblue", 0x1E90FF}, {"firebrick", 0xB22222}, {"floralwhite", 0xFFFAF0}, {"forestgreen", 0x228B22},
    {"fuchsia", 0xFF00FF}, {"gainsboro", 0xDCDCDC}, {"ghostwhite", 0xF8F8FF}, {"gold", 0xFFD700},
    {"goldenrod", 0xDAA520}, {"gray", 0x808080}, {"green", 0x008000}, {"greenyellow", 0xADFF2F},
    {"grey", 0x808080}, {"honeydew", 0xF0FFF0}, {"hotpink", 0xFF69B4}, {"indianred", 0xCD5C5C},
    {"indigo", 0x4B0082}, {"ivory", 0xFFFFF0}, {"khaki", 0xF0E68C}, {"lavender", 0xE6E6FA},
    {"lavenderblush", 0xFFF0F5}, {"lawngreen", 0x7CFC00}, {"lemonchiffon", 0xFFFACD}, {"lightblue", 0xADD8E6},
    {"lightcoral", 0xF08080}, {"lightcyan", 0xE0FFFF}, {"lightgoldenrodyellow", 0xFAFAD2}, {"lightgray", 0xD3D3D3},
    {"lightgreen", 0x90EE90}, {"lightgrey", 0xD3D3D3}, {"lightpink", 0xFFB6C1}, {"lightsalmon", 0xFFA07A},
    {"lightseagreen", 0x20B2AA}, {"lightskyblue", 0x87CEFA}, {"lightslategray", 0x778899}, {"lightslategrey", 0x778899},
    {"lightsteelblue", 0xB0C4DE}, {"lightyellow", 0xFFFFE0}, {"lime", 0x00FF00}, {"limegreen", 0x32CD32},
    {"linen", 0xFAF0E6}, {"magenta", 0xFF00FF}, {"maroon", 0x800000}, {"mediumaquamarine", 0x66CDAA},
    {"mediumblue", 0x0000CD}, {"mediumorchid", 0xBA55D3}, {"mediumpurple", 0x9370DB}, {"mediumseagreen", 0x3CB371},
    {"mediumslateblue", 0x7B68EE}, {"mediumspringgreen", 0x00FA9A}, {"mediumturquoise", 0x48D1CC},
    {"mediumvioletred", 0xC71585}, {"midnightblue", 0x191970}, {"mintcream", 0xF5FFFA}, {"mistyrose", 0xFFE4E1},
    {"moccasin", 0xFFE4B5}, {"navajowhite", 0xFFDEAD}, {"navy", 0x000080}, {"oldlace", 0xFDF5E6},
    {"olive", 0x808000}, {"olivedrab", 0x6B8E23}, {"orange", 0xFFA500}, {"orangered", 0xFF4500},
    {"orchid", 0xDA70D6}, {"palegoldenrod", 0xEEE8AA}, {"palegreen", 0x98FB98}, {"paleturquoise", 0xAFEEEE},
    {"palevioletred", 0xDB7093}, {"papayawhip", 0xFFEFD5}, {"peachpuff", 0xFFDAB9}, {"peru", 0xCD853F},
    {"pink", 0xFFC0CB}, {"plum", 0xDDA0DD}, {"powderblue", 0xB0E0E6}, {"purple", 0x800080},
    {"red", 0xFF0000}, {"rosybrown", 0xBC8F8F}, {"royalblue", 0x4169E1}, {"saddlebrown", 0x8B4513},
    {"salmon", 0xFA8072}, {"sandybrown", 0xF4A460}, {"seagreen", 0x2E8B57}, {"seashell", 0xFFF5EE},
    {"sienna", 0xA0522D}, {"silver", 0xC0C0C0}, {"skyblue", 0x87CEEB}, {"slateblue", 0x6A5ACD},
    {"slategray", 0x708090}, {"slategrey", 0x708090}, {"snow", 0xFFFAFA}, {"springgreen", 0x00FF7F},
    {"steelblue", 0x4682B4}, {"tan", 0xD2B48C}, {"teal", 0x008080}, {"thistle", 0xD8BFD8},
    {"tomato", 0xFF6347}, {"turquoise", 0x40E0D0}, {"violet", 0xEE82EE}, {"wheat", 0xF5DEB3},
    {"white", 0xFFFFFF}, {"whitesmoke", 0xF5F5F5}, {"yellow", 0xFFFF00}, {"yellowgreen", 0x9ACD32},
}};

// A hex digit's value, or -1, by table: colours are random digits, which the branches of a
// range test mispredict about once a digit.
constexpr std::array<signed char, 256> kHexDigit = [] {
  std::array<signed char, 256> t{};
  t.fill(-1);
  for (int c = '0'; c <= '9'; ++c) t[static_cast<std::size_t>(c)] = static_cast<signed char>(c - '0');
  for (int c = 'a'; c <= 'f'; ++c) t[static_cast<std::size_t>(c)] = static_cast<signed char>(c - 'a' + 10);
  for (int c = 'A'; c <= 'F'; ++c) t[static_cast<std::size_t>(c)] = static_cast<signed char>(c - 'A' + 10);
  return t;
}();

int hex_digit(char c) { return kHexDigit[static_cast<unsigned char>(c)]; }

std::string_view trim_color(std::string_view t) {
  while (!t.empty() && (t.front() == ' ' || t.front() == '\t' || t.front() == '\n' || t.front() == '\r')) t.remove_prefix(1);
  while (!t.empty() && (t.back() == ' ' || t.back() == '\t' || t.back() == '\n' || t.back() == '\r')) t.remove_suffix(1);
  return t;
}

// One rgb() component: an integer (or number) 0..255, or a percentage; out-of-range values clamp.
std::optional<std::uint8_t> component(std::string_view t) {
  t = trim_color(t);
  bool percent = false;
  if (!t.empty() && t.back() == '%') {
    percent = true;
    t = trim_color(t.substr(0, t.size() - 1));
  }
  if (!t.empty() && t.front() == '+') t.remove_prefix(1);
  if (t.empty()) return std::nullopt;
  double v = 0;
  auto [end, ec] = double_from_chars(t.data(), t.data() + t.size(), v);
  if (ec != std::errc{} || end != t.data() + t.size() || !std::isfinite(v)) return std::nullopt;
  if (percent) v = v * 255.0 / 100.0;
  v = std::clamp(v, 0.0, 255.0);
  return static_cast<std::uint8_t>(std::lround(v));
}

}  // namespace

std::optional<Rgba8> parse_svg_color(std::string_view text) {
  const std::string_view t = trim_color(text);
  if (t.empty()) return std::nullopt;
  if (t.front() == '#') {
    const std::string_view h = t.substr(1);
    int d[6];
    if (h.size() != 3 && h.size() != 6) return std::nullopt;
    for (std::size_t i = 0; i < h.size(); ++i)
      if ((d[i] = hex_digit(h[i])) < 0) return std::nullopt;
    if (h.size() == 3)
      return rgba8(static_cast<std::uint8_t>(d[0] * 17), static_cast<std::uint8_t>(d[1] * 17), static_cast<std::uint8_t>(d[2] * 17));
    return rgba8(static_cast<std::uint8_t>(d[0] * 16 + d[1]), static_cast<std::uint8_t>(d[2] * 16 + d[3]),
                 static_cast<std::uint8_t>(d[4] * 16 + d[5]));
  }
  // rgb(...) in any case; its inside is read as written (from_chars takes e and E alike).
  auto ci_prefix = [&](std::string_view lc) {
    if (t.size() < lc.size()) return false;
    for (std::size_t i = 0; i < lc.size(); ++i)
      if (static_cast<char>(std::tolower(static_cast<unsigned char>(t[i]))) != lc[i]) return false;
    return true;
  };
  if (ci_prefix("rgb(") && t.back() == ')') {
    const std::string_view inner = t.substr(4, t.size() - 5);
    std::uint8_t c[3];
    std::size_t start = 0;
    for (int k = 0; k < 3; ++k) {
      const std::size_t comma = inner.find(',', start);
      if ((k < 2) != (comma != std::string_view::npos)) return std::nullopt;
      const auto v = component(inner.substr(start, k < 2 ? comma - start : std::string_view::npos));
      if (!v) return std::nullopt;
      c[k] = *v;
      start = comma + 1;
    }
    return rgba8(c[0], c[1], c[2]);
  }
  // Keywords: lower-cased into a stack buffer (no keyword is longer than 20 characters).
  char buf[24];
  if (t.size() >= sizeof buf) return std::nullopt;
  for (std::size_t i = 0; i < t.size(); ++i) buf[i] = static_cast<char>(std::tolower(static_cast<unsigned char>(t[i])));
  const std::string_view lower(buf, t.size());
  if (lower == "transparent") return rgba8(0, 0, 0, 0);
  const auto it = std::lower_bound(kNamed.begin(), kNamed.end(), lower,
                                   [](const Named& n, std::string_view s) { return std::string_view(n.name) < s; });
  if (it == kNamed.end() || lower != it->name) return std::nullopt;
  return rgba8(static_cast<std::uint8_t>(it->rgb >> 16), static_cast<std::uint8_t>(it->rgb >> 8),
               static_cast<std::uint8_t>(it->rgb));
}

}  // namespace softgfx
