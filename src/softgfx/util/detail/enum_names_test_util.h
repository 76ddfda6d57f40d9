// The check every enum name table passes: each value of the enum has a row, names are unique,
// and every name (canonical or alias) parses back to its value through the enum's own parser.
#pragma once

#include <cstddef>
#include <initializer_list>
#include <string>

#include <gtest/gtest.h>

#include <softgfx/util/enum_names.h>

namespace softgfx::testing {

// `all` lists every value of E; parse(name) is the enum's parser, to_text(value) its printer.
template <typename E, std::size_t N, typename Parse, typename ToText>
void expect_name_table_round_trips(const EnumName<E> (&table)[N], std::initializer_list<E> all, Parse parse,
                                   ToText to_text) {
  for (std::size_t i = 0; i < N; ++i)
    for (std::size_t j = i + 1; j < N; ++j) EXPECT_NE(table[i].name, table[j].name) << "rows " << i << " and " << j;
  for (const EnumName<E>& row : table) {
    EXPECT_FALSE(row.name.empty());
    EXPECT_EQ(parse(std::string(row.name)), row.value) << row.name;
  }
  std::size_t canonical = 0;
  for (const E v : all) {
    const std::string_view name = enum_name(table, v);
    EXPECT_FALSE(name.empty()) << "value " << static_cast<long long>(v) << " has no name";
    EXPECT_EQ(std::string(to_text(v)), std::string(name));
    EXPECT_EQ(parse(std::string(name)), v) << name;
    ++canonical;
  }
  // Every row names a listed value (no row for a value outside `all`).
  for (const EnumName<E>& row : table) {
    bool listed = false;
    for (const E v : all) listed = listed || v == row.value;
    EXPECT_TRUE(listed) << row.name;
  }
  EXPECT_LE(canonical, N);
}

}  // namespace softgfx::testing
