// The enum name tables: lookup, canonical names and aliases, the choices text of help and error
// messages, and parse_enum's error (an Error about the field it names).
#include <softgfx/util/enum_names.h>

#include <string>

#include <gtest/gtest.h>

#include <softgfx/util/detail/enum_names_test_util.h>
#include <softgfx/util/error.h>

namespace softgfx {
namespace {

enum class Fruit { Apple, Pear, Plum, Quince };
// "pome" is an alias of Pear, written after the canonical row.
inline constexpr EnumName<Fruit> kFruitNames[] = {
    {Fruit::Apple, "apple"}, {Fruit::Pear, "pear"}, {Fruit::Pear, "pome"}, {Fruit::Plum, "plum"}, {Fruit::Quince, "quince"}};

Fruit parse_fruit(const std::string& text) { return parse_enum(kFruitNames, text, "fruit"); }

TEST(EnumNames, FindsCanonicalNamesAndAliases) {
  EXPECT_EQ(find_enum(kFruitNames, "apple"), Fruit::Apple);
  EXPECT_EQ(find_enum(kFruitNames, "pome"), Fruit::Pear);
  EXPECT_EQ(find_enum(kFruitNames, "quince"), Fruit::Quince);
  EXPECT_EQ(find_enum(kFruitNames, "Apple"), std::nullopt);  // names are case-sensitive
  EXPECT_EQ(find_enum(kFruitNames, ""), std::nullopt);
  EXPECT_EQ(find_enum(kFruitNames, "appl"), std::nullopt);
}

TEST(EnumNames, PrintsTheCanonicalNameNeverTheAlias) {
  EXPECT_EQ(enum_name(kFruitNames, Fruit::Pear), "pear");
  EXPECT_EQ(enum_name(kFruitNames, Fruit::Plum), "plum");
  EXPECT_STREQ(enum_c_name(kFruitNames, Fruit::Quince), "quince");
  // A value missing from the table has the empty name ("" as a C string, not a null pointer).
  EXPECT_EQ(enum_name(kFruitNames, static_cast<Fruit>(17)), "");
  EXPECT_STREQ(enum_c_name(kFruitNames, static_cast<Fruit>(17)), "");
}

TEST(EnumNames, ChoicesListTheCanonicalNamesInTableOrder) {
  EXPECT_EQ(enum_choices(kFruitNames), "apple, pear, plum or quince");
  EXPECT_EQ(enum_choices(kFruitNames, ", "), "apple, pear, plum, quince");
  EXPECT_EQ(enum_choices(kFruitNames, "|", "|"), "apple|pear|plum|quince");
  EXPECT_EQ(enum_choices(kFruitNames, " and "), "apple, pear, plum and quince");
  constexpr EnumName<Fruit> two[] = {{Fruit::Plum, "plum"}, {Fruit::Apple, "apple"}};
  EXPECT_EQ(enum_choices(two), "plum or apple");
  constexpr EnumName<Fruit> one[] = {{Fruit::Plum, "plum"}, {Fruit::Plum, "prune"}};
  EXPECT_EQ(enum_choices(one), "plum");
}

TEST(EnumNames, ParseEnumRejectsOtherTextNamingTheField) {
  EXPECT_EQ(parse_fruit("pome"), Fruit::Pear);
  try {
    parse_fruit("banana");
    FAIL() << "no error";
  } catch (const Error& e) {
    EXPECT_STREQ(e.what(), "fruit: 'banana' is not one of apple, pear, plum, quince");
    EXPECT_EQ(e.field(), "fruit");
    EXPECT_EQ(e.detail(), "'banana' is not one of apple, pear, plum, quince");
    EXPECT_EQ(e.exit_status(), 2);
    EXPECT_STREQ(e.renamed("--fruit").what(), "--fruit: 'banana' is not one of apple, pear, plum, quince");
  }
}

TEST(EnumNames, TheTestTableRoundTrips) {
  testing::expect_name_table_round_trips(kFruitNames, {Fruit::Apple, Fruit::Pear, Fruit::Plum, Fruit::Quince}, parse_fruit,
                                         [](Fruit f) { return enum_c_name(kFruitNames, f); });
}

TEST(ErrorFields, AValueOfAFieldKeepsItsValueWhenRenamed) {
  const Error e("visibility", "painter", "depth_test needs the z-buffer", ErrorKind::BadInput);
  EXPECT_STREQ(e.what(), "visibility painter: depth_test needs the z-buffer");
  EXPECT_EQ(e.field(), "visibility");
  EXPECT_EQ(e.value(), "painter");
  EXPECT_STREQ(e.renamed("--visibility").what(), "--visibility painter: depth_test needs the z-buffer");
  EXPECT_STREQ(e.renamed("--visibility", "other words").what(), "--visibility painter: other words");
  const Error plain("no field here");
  EXPECT_STREQ(plain.renamed("--x").what(), "no field here");
}

}  // namespace
}  // namespace softgfx
