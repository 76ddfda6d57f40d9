// The JSON scene reader's field reader: each field read with its default and checked, every
// message naming the field's JSON path; unknown keys warned about once per (section, key), with
// the nearest known key (edit distance at most 2) as a suggestion.
#pragma once

#include <algorithm>
#include <cctype>
#include <cmath>
#include <filesystem>
#include <set>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include <nlohmann/json.hpp>

#include <softgfx/color/color.h>
#include <softgfx/math/vec.h>
#include <softgfx/util/error.h>

namespace softgfx::scene_json_reader {

using json = nlohmann::json;
using KeyList = std::vector<std::string_view>;

inline constexpr double kMaxCoordinate = 1e6;  // the contract's limit on coordinates and radii

enum class Range { Coordinate, Positive, NonNegative, Unit };

inline std::size_t edit_distance(std::string_view a, std::string_view b) {
  std::vector<std::size_t> row(b.size() + 1);
  for (std::size_t j = 0; j <= b.size(); ++j) row[j] = j;
  for (std::size_t i = 1; i <= a.size(); ++i) {
    std::size_t diag = row[0];
    row[0] = i;
    for (std::size_t j = 1; j <= b.size(); ++j) {
      const std::size_t up = row[j];
      row[j] = std::min({row[j] + 1, row[j - 1] + 1, diag + (a[i - 1] == b[j - 1] ? 0 : 1)});
      diag = up;
    }
  }
  return row[b.size()];
}

inline std::string join(std::string_view path, std::string_view key) {
  return path.empty() ? std::string(key) : std::string(path) + "." + std::string(key);
}
inline std::string at_index(std::string_view path, std::size_t i) { return std::string(path) + "[" + std::to_string(i) + "]"; }

// A key as it appears in a path: bare when it is a plain identifier, else quoted.
inline std::string path_key(const std::string& key) {
  const bool plain = !key.empty() && std::all_of(key.begin(), key.end(), [](char c) {
    return std::isalnum(static_cast<unsigned char>(c)) || c == '_' || c == '-';
  });
  return plain ? key : json(key).dump();
}

class Reader {
 public:
  Reader(std::string name, std::string base_dir, std::vector<std::string>& warnings)
      : name_(std::move(name)), base_dir_(std::move(base_dir)), warnings_(warnings) {}

  [[noreturn]] void error(std::string_view path, const std::string& msg) const {
    fail(name_ + ": " + std::string(path) + ": " + msg);
  }
  [[noreturn]] void error_io(std::string_view path, const std::string& msg) const {
    fail_io(name_ + ": " + std::string(path) + ": " + msg);
  }

  // Warns about keys of `obj` outside `known`; `section` groups the warnings ("objects", ...),
  // so a typo repeated in every object is reported once.  `elsewhere` are keys valid for other
  // kinds of the same section (a spot light's cutoff on a point light).
  void check_keys(const json& obj, std::string_view path, std::string_view section, const KeyList& known,
                  const KeyList& elsewhere = {}, std::string_view kind = {}) {
    for (const auto& [key, value] : obj.items()) {
      if (std::find(known.begin(), known.end(), key) != known.end()) continue;
      if (!warned_.insert(std::string(section) + "\x1f" + std::string(kind) + "\x1f" + key).second) continue;
      const std::string where = name_ + ": " + join(path, path_key(key)) + ": ";
      if (std::find(elsewhere.begin(), elsewhere.end(), key) != elsewhere.end()) {
        warnings_.push_back(where + "does not apply to a " + std::string(kind) + ", ignored");
        continue;
      }
      std::string msg = where + "unknown key, ignored";
      std::string_view best;
      std::size_t best_d = 3;
      for (std::string_view k : known) {
        const std::size_t d = edit_distance(key, k);
        if (d < best_d && d <= 2 && d < k.size() / 2 + 1) best_d = d, best = k;
      }
      if (!best.empty()) msg += " (did you mean '" + std::string(best) + "'?)";
      warnings_.push_back(msg);
    }
  }

  const json* find(const json& obj, const char* key) const {
    auto it = obj.find(key);
    return it == obj.end() ? nullptr : &*it;
  }

  const json& object(const json& j, std::string_view path) const {
    if (!j.is_object()) error(path, "must be an object");
    return j;
  }

  double number(const json& j, std::string_view path, Range range = Range::Coordinate) const {
    if (!j.is_number()) error(path, std::string("must be ") + range_text(range));
    const double v = j.get<double>();
    bool ok = std::isfinite(v);
    switch (range) {
      case Range::Coordinate: break;
      case Range::Positive: ok = ok && v > 0; break;
      case Range::NonNegative: ok = ok && v >= 0; break;
      case Range::Unit: ok = ok && v >= 0 && v <= 1; break;
    }
    if (!ok) error(path, std::string("must be ") + range_text(range));
    if (std::abs(v) > kMaxCoordinate) error(path, "must be at most 1e6 in magnitude");
    return v;
  }
  double number(const json& obj, std::string_view path, const char* key, double fallback,
                Range range = Range::Coordinate) const {
    const json* j = find(obj, key);
    return j ? number(*j, join(path, key), range) : fallback;
  }

  int integer(const json& j, std::string_view path, int lo, int hi) const {
    const std::string msg = "must be a whole number from " + std::to_string(lo) + " to " + std::to_string(hi);
    if (!j.is_number()) error(path, msg);
    const double v = j.get<double>();
    if (!(v >= lo && v <= hi) || v != std::floor(v)) error(path, msg);
    return static_cast<int>(v);
  }
  int integer(const json& obj, std::string_view path, const char* key, int fallback, int lo, int hi) const {
    const json* j = find(obj, key);
    return j ? integer(*j, join(path, key), lo, hi) : fallback;
  }

  Vec3 vec3(const json& j, std::string_view path, Range range = Range::Coordinate) const {
    if (!j.is_array() || j.size() != 3) error(path, "must be an array of 3 numbers");
    return {number(j[0], at_index(path, 0), range), number(j[1], at_index(path, 1), range),
            number(j[2], at_index(path, 2), range)};
  }
  Vec3 vec3(const json& obj, std::string_view path, const char* key, Vec3 fallback) const {
    const json* j = find(obj, key);
    return j ? vec3(*j, join(path, key)) : fallback;
  }
  Vec3 direction(const json& obj, std::string_view path, const char* key, Vec3 fallback) const {
    const Vec3 d = vec3(obj, path, key, fallback);
    if (length_squared(d) == 0) error(join(path, key), "must not be the zero vector");
    return d;
  }

  // A colour: [r, g, b] of non-negative numbers, or one number for a grey.
  Color color(const json& obj, std::string_view path, const char* key, Color fallback) const {
    const json* j = find(obj, key);
    if (!j) return fallback;
    const std::string p = join(path, key);
    if (j->is_number()) {
      const double g = number(*j, p, Range::NonNegative);
      return {g, g, g};
    }
    if (!j->is_array() || j->size() != 3) error(p, "must be a colour: an array of 3 non-negative numbers");
    const Vec3 c = vec3(*j, p, Range::NonNegative);
    return {c.x, c.y, c.z};
  }

  std::string string(const json& j, std::string_view path) const {
    if (!j.is_string()) error(path, "must be a string");
    return j.get<std::string>();
  }

  // One of `choices`, reported in the message as "must be one of a, b, c".
  template <typename E>
  E choice(const json& obj, std::string_view path, const char* key, E fallback,
           std::initializer_list<std::pair<std::string_view, E>> choices) const {
    const json* j = find(obj, key);
    if (!j) return fallback;
    const std::string p = join(path, key);
    if (j->is_string()) {
      const std::string s = j->get<std::string>();
      for (const auto& [text, value] : choices)
        if (text == s) return value;
    }
    std::string names;
    for (const auto& [text, value] : choices) names += (names.empty() ? "" : ", ") + std::string(text);
    error(p, "must be one of " + names);
  }

  // A path from the scene, relative to the scene's directory.
  std::string resolve(const std::string& file) const {
    const std::filesystem::path p(file);
    if (p.is_absolute() || base_dir_.empty()) return file;
    return (std::filesystem::path(base_dir_) / p).string();
  }

  void warn(std::string text) { warnings_.push_back(name_ + ": " + std::move(text)); }

 private:
  static const char* range_text(Range r) {
    switch (r) {
      case Range::Positive: return "a positive number";
      case Range::NonNegative: return "a non-negative number";
      case Range::Unit: return "a number from 0 to 1";
      case Range::Coordinate:
      default: return "a number";
    }
  }

  std::string name_, base_dir_;
  std::vector<std::string>& warnings_;
  std::set<std::string> warned_;
};

}  // namespace softgfx::scene_json_reader
