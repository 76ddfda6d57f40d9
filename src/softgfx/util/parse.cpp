#include <softgfx/util/parse.h>

#include <charconv>
#include <cmath>
#include <limits>

#include <softgfx/util/double_chars.h>
#include <softgfx/util/error.h>

namespace softgfx {

std::optional<double> parse_double(std::string_view t) {
  if (!t.empty() && t.front() == '+') t.remove_prefix(1);
  if (t.empty()) return std::nullopt;
  // from_chars also accepts "inf"/"nan" spellings; reject them (and anything that is not a
  // plain decimal number) by looking at the first character.
  const char c0 = t.front() == '-' && t.size() > 1 ? t[1] : t.front();
  if (!((c0 >= '0' && c0 <= '9') || c0 == '.')) return std::nullopt;
  double v = 0;
  auto [end, ec] = double_from_chars(t.data(), t.data() + t.size(), v);
  if (ec != std::errc{} || end != t.data() + t.size() || !std::isfinite(v)) return std::nullopt;
  return v;
}

std::optional<long long> parse_integer(std::string_view t) {
  if (!t.empty() && t.front() == '+') t.remove_prefix(1);
  if (t.empty()) return std::nullopt;
  long long v = 0;
  auto [end, ec] = std::from_chars(t.data(), t.data() + t.size(), v);
  if (ec != std::errc{} || end != t.data() + t.size()) return std::nullopt;
  if (v < std::numeric_limits<int>::min() || v > std::numeric_limits<int>::max()) return std::nullopt;
  return v;
}

double parse_double_or_fail(std::string_view t, std::string_view what) {
  auto v = parse_double(t);
  if (!v) fail(std::string(what) + ": '" + std::string(t) + "' is not a finite number");
  return *v;
}

long long parse_integer_or_fail(std::string_view t, std::string_view what) {
  auto v = parse_integer(t);
  if (!v) fail(std::string(what) + ": '" + std::string(t) + "' is not an integer");
  return *v;
}

namespace {
bool is_space(char c) { return c == ' ' || c == '\t' || c == '\n' || c == '\r'; }

std::vector<std::string_view> split(std::string_view t, char sep) {
  std::vector<std::string_view> out;
  std::size_t start = 0;
  for (std::size_t i = 0; i <= t.size(); ++i)
    if (i == t.size() || t[i] == sep) {
      out.push_back(t.substr(start, i - start));
      start = i + 1;
    }
  return out;
}
}  // namespace

std::vector<double> parse_number_tuple(std::string_view t, int count, std::string_view what) {
  std::vector<double> out;
  for (std::string_view part : split(t, ',')) {
    while (!part.empty() && is_space(part.front())) part.remove_prefix(1);
    while (!part.empty() && is_space(part.back())) part.remove_suffix(1);
    auto v = parse_double(part);
    if (!v) fail(std::string(what) + ": '" + std::string(part) + "' in '" + std::string(t) + "' is not a finite number");
    out.push_back(*v);
  }
  if (count >= 0 && static_cast<int>(out.size()) != count)
    fail(std::string(what) + ": expected " + std::to_string(count) + " comma-separated numbers in '" +
         std::string(t) + "', got " + std::to_string(out.size()));
  return out;
}

std::vector<std::vector<double>> parse_point_list(std::string_view t, int dim, std::string_view what) {
  std::vector<std::vector<double>> pts;
  std::size_t i = 0;
  while (i < t.size()) {
    while (i < t.size() && is_space(t[i])) ++i;
    std::size_t j = i;
    while (j < t.size() && !is_space(t[j])) ++j;
    if (j > i) {
      const std::string label = std::string(what) + ": point " + std::to_string(pts.size() + 1);
      pts.push_back(parse_number_tuple(t.substr(i, j - i), dim, label));
    }
    i = j;
  }
  if (pts.empty()) fail(std::string(what) + ": no points given");
  return pts;
}

}  // namespace softgfx
