#include <softgfx/util/suggest.h>

#include <string>
#include <vector>

#include <gtest/gtest.h>

namespace softgfx {
namespace {

TEST(Suggest, EditDistanceCountsSingleCharacterEdits) {
  EXPECT_EQ(edit_distance("", ""), 0u);
  EXPECT_EQ(edit_distance("abc", ""), 3u);
  EXPECT_EQ(edit_distance("kitten", "sitting"), 3u);  // k→s, e→i, +g
  EXPECT_EQ(edit_distance("lien", "line"), 1u);  // a swap of neighbours is one edit
  EXPECT_EQ(edit_distance("--tarce", "--trace"), 1u);
  EXPECT_EQ(edit_distance("ab", "ba"), 1u);
  EXPECT_EQ(edit_distance("ca", "abc"), 3u);  // the restricted form: no edit inside a swapped pair
}

TEST(Suggest, NearestNameWithinTheAllowedEditsOrAPrefix) {
  const std::vector<std::string> names = {"line", "circle", "ellipse"};
  EXPECT_EQ(nearest_name("lien", names), std::optional<std::string>("line"));
  EXPECT_EQ(nearest_name("circel", names), std::optional<std::string>("circle"));
  EXPECT_EQ(nearest_name("xyzzy", names), std::nullopt);
  const std::vector<std::string> flags = {"--samples", "--shadows"};
  EXPECT_EQ(nearest_name("--sam", flags), std::optional<std::string>("--samples"));
}

TEST(Suggest, ListNamesReadsAsProse) {
  EXPECT_EQ(list_names(std::vector<std::string>{"a"}), "a");
  EXPECT_EQ(list_names(std::vector<std::string>{"a", "b"}), "a or b");
  EXPECT_EQ(list_names(std::vector<std::string>{"a", "b", "c"}, "and"), "a, b and c");
}

}  // namespace
}  // namespace softgfx
