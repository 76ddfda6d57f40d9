// One name table per enum: the single source of an enum's spellings, from which parsing,
// printing, help text ("flat, gouraud, phong or hybrid") and error messages are all made, so that
// they cannot drift apart.  A table lists every value once under its canonical name, first; extra
// rows with the same value are accepted aliases (parsed, never printed, not listed in help).
// Invariant: enum_name(table, v) is the first row whose value is v; parse_enum(table,
// enum_name(table, v)) == v for every value.
#pragma once

#include <cstddef>
#include <optional>
#include <span>
#include <string>
#include <string_view>

#include <softgfx/util/error.h>

namespace softgfx {

template <typename E>
struct EnumName {
  E value;
  std::string_view name;
};

// The row of `text`, if any.
template <typename E>
constexpr std::optional<E> find_enum(std::span<const EnumName<E>> table, std::string_view text) {
  for (const EnumName<E>& row : table)
    if (row.name == text) return row.value;
  return std::nullopt;
}

// The canonical name of `value` ("" for a value missing from the table, a programming error the
// table's own test catches).
template <typename E>
constexpr std::string_view enum_name(std::span<const EnumName<E>> table, E value) {
  for (const EnumName<E>& row : table)
    if (row.value == value) return row.name;
  return {};
}

// The canonical name as a C string, for interfaces that hand out const char*: the tables are
// made of string literals, so a name ends in '\0' ("" for a value missing from the table).
template <typename E>
constexpr const char* enum_c_name(std::span<const EnumName<E>> table, E value) {
  const std::string_view name = enum_name(table, value);
  return name.empty() ? "" : name.data();
}

// The canonical names, aliases left out, joined by `separator` with `last` before the final one:
// enum_choices(t) = "flat, gouraud, phong or hybrid", enum_choices(t, ", ") = "flat, gouraud,
// phong, hybrid", enum_choices(t, "|", "|") = "flat|gouraud|phong|hybrid".
template <typename E>
std::string enum_choices(std::span<const EnumName<E>> table, std::string_view last = " or ",
                         std::string_view separator = ", ") {
  std::string out;
  std::size_t listed = 0, canonical = 0;
  for (std::size_t i = 0; i < table.size(); ++i)
    if (enum_name(table, table[i].value) == table[i].name) ++canonical;
  for (std::size_t i = 0; i < table.size(); ++i) {
    if (enum_name(table, table[i].value) != table[i].name) continue;  // an alias
    if (listed > 0) out += listed + 1 == canonical ? last : separator;
    out += table[i].name;
    ++listed;
  }
  return out;
}

// `text` as a value of the table; anything else is an Error about the field `what`
//   "<what>: '<text>' is not one of <names, comma-separated>".
template <typename E>
E parse_enum(std::span<const EnumName<E>> table, std::string_view text, std::string_view what) {
  if (const std::optional<E> v = find_enum(table, text)) return *v;
  std::string detail = "'";  // (built by appending: GCC 12 misreads "'" + std::string(...) as overlapping copies)
  detail += text;
  detail += "' is not one of ";
  detail += enum_choices(table, ", ");
  fail_field(std::string(what), detail);
}

// The same for a table written as an array (`kXNames`), which a span parameter cannot deduce.
template <typename E, std::size_t N>
constexpr std::optional<E> find_enum(const EnumName<E> (&table)[N], std::string_view text) {
  return find_enum(std::span<const EnumName<E>>(table), text);
}
template <typename E, std::size_t N>
constexpr std::string_view enum_name(const EnumName<E> (&table)[N], E value) {
  return enum_name(std::span<const EnumName<E>>(table), value);
}
template <typename E, std::size_t N>
constexpr const char* enum_c_name(const EnumName<E> (&table)[N], E value) {
  return enum_c_name(std::span<const EnumName<E>>(table), value);
}
template <typename E, std::size_t N>
std::string enum_choices(const EnumName<E> (&table)[N], std::string_view last = " or ", std::string_view separator = ", ") {
  return enum_choices(std::span<const EnumName<E>>(table), last, separator);
}
template <typename E, std::size_t N>
E parse_enum(const EnumName<E> (&table)[N], std::string_view text, std::string_view what) {
  return parse_enum(std::span<const EnumName<E>>(table), text, what);
}

}  // namespace softgfx
