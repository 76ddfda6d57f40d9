// The shading and culling modes' name tables: every value round-trips, and the errors name the
// field (or the caller's name for it) and list the choices from the table.
#include <softgfx/render/raster_renderer.h>

#include <string>

#include <gtest/gtest.h>
#include <softgfx/util/detail/enum_names_test_util.h>

#include <softgfx/util/error.h>

namespace softgfx {
namespace {

TEST(ShadingMode, NameTableRoundTrips) {
  testing::expect_name_table_round_trips(
      kShadingModeNames, {ShadingMode::Flat, ShadingMode::Gouraud, ShadingMode::Phong, ShadingMode::Hybrid},
      [](const std::string& t) { return parse_shading_mode(t); }, [](ShadingMode m) { return to_string(m); });
}

TEST(ShadingMode, UnknownNameIsAnErrorAboutTheField) {
  try {
    parse_shading_mode("x");
    FAIL() << "no error";
  } catch (const Error& e) {
    EXPECT_EQ(e.field(), "shading");
    EXPECT_EQ(e.detail(), "unknown shading 'x' (expected flat, gouraud, phong or hybrid)");
    EXPECT_STREQ(e.renamed("--shading").what(), "--shading: unknown shading 'x' (expected flat, gouraud, phong or hybrid)");
  }
  try {
    parse_shading_mode("toon", "--shading");
    FAIL() << "no error";
  } catch (const Error& e) {
    EXPECT_STREQ(e.what(), "--shading: unknown shading 'toon' (expected flat, gouraud, phong or hybrid)");
  }
}

TEST(CullMode, NameTableRoundTripsAndErrorsNameTheField) {
  testing::expect_name_table_round_trips(
      kCullModeNames, {CullMode::Auto, CullMode::On, CullMode::Off},
      [](const std::string& t) { return parse_cull_mode(t); }, [](CullMode m) { return to_string(m); });
  try {
    parse_cull_mode("maybe");
    FAIL() << "no error";
  } catch (const Error& e) {
    EXPECT_EQ(e.field(), "cull");
    EXPECT_STREQ(e.what(), "cull: unknown culling mode 'maybe' (expected auto, on or off)");
  }
}

}  // namespace
}  // namespace softgfx
