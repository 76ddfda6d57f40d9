#include <softgfx/raster/zbuffer.h>

#include <cmath>
#include <limits>

#include <gtest/gtest.h>
#include <softgfx/util/detail/enum_names_test_util.h>

#include <softgfx/raster/detail/depth_lanes.h>
#include <softgfx/util/error.h>

namespace softgfx {
namespace {

TEST(ZBuffer, DepthKeysGrowTowardTheEyeAndRoundTrip) {
  const DepthKey persp{true, 0.5, 50}, par{false, -2, 8};
  EXPECT_FLOAT_EQ(persp.from_view_z(4), 0.25f);  // 1 / z_v
  EXPECT_FLOAT_EQ(par.from_view_z(8), 0.0f);     // (far − z_v)/(far − near)
  EXPECT_FLOAT_EQ(par.from_view_z(-2), 1.0f);
  for (double z : {0.5, 1.0, 3.7, 49.0}) {
    EXPECT_GT(persp.from_view_z(z), persp.from_view_z(z * 1.01)) << z;
    EXPECT_NEAR(persp.to_view_z(persp.from_view_z(z)), z, 1e-6 * z) << z;
    EXPECT_NEAR(par.to_view_z(par.from_view_z(z - 2)), z - 2, 1e-5) << z;
  }
  const double inf = std::numeric_limits<double>::infinity();
  EXPECT_EQ(persp.from_view_z(inf), kEmptyDepth);
  EXPECT_EQ(persp.to_view_z(kEmptyDepth), inf);
  EXPECT_EQ(par.to_view_z(kEmptyDepth), inf);
}

TEST(ZBuffer, DepthTestsInDistanceTerms) {
  // Lane 0: the fragment is nearer (larger key); lane 1: equal; lane 2: farther.
  float f[8] = {0.5f, 0.3f, 0.1f, 0, 0, 0, 0, 0}, s[8] = {0.3f, 0.3f, 0.3f, 0, 0, 0, 0, 0};
  const auto frag = simd::load(f), stored = simd::load(s);
  auto m = [&](DepthTest t) { return depth_pass_mask(t, frag, stored) & 7u; };
  EXPECT_EQ(m(DepthTest::Less), 1u);
  EXPECT_EQ(m(DepthTest::LessEqual), 3u);
  EXPECT_EQ(m(DepthTest::Greater), 4u);
  EXPECT_EQ(m(DepthTest::GreaterEqual), 6u);
  EXPECT_EQ(m(DepthTest::Equal), 2u);
  EXPECT_EQ(m(DepthTest::NotEqual), 5u);
  EXPECT_EQ(m(DepthTest::Always), 7u);
  EXPECT_EQ(m(DepthTest::Never), 0u);
}

TEST(ZBuffer, ParseDepthTest) {
  EXPECT_EQ(parse_depth_test("less"), DepthTest::Less);
  EXPECT_EQ(parse_depth_test("lequal"), DepthTest::LessEqual);
  EXPECT_EQ(parse_depth_test("greater-equal"), DepthTest::GreaterEqual);
  EXPECT_EQ(parse_depth_test("never"), DepthTest::Never);
  for (DepthTest t : {DepthTest::Less, DepthTest::LessEqual, DepthTest::Greater, DepthTest::GreaterEqual,
                      DepthTest::Equal, DepthTest::NotEqual, DepthTest::Always, DepthTest::Never})
    EXPECT_EQ(parse_depth_test(to_string(t)), t);
  try {
    parse_depth_test("closer");
    FAIL() << "no error";
  } catch (const Error& e) {
    EXPECT_EQ(e.field(), "depth_test") << e.what();
    EXPECT_EQ(e.exit_status(), 2);
  }
}

TEST(ZBuffer, TestAndWriteKeepsTheNearest) {
  ZBuffer zb(ScreenRect{10, 20, 30, 24});
  EXPECT_EQ(zb.key(10, 20), kEmptyDepth);
  float near[8] = {0.9f, 0.9f, 0.9f, 0.9f, 0.9f, 0.9f, 0.9f, 0.9f}, far[8] = {0.1f, 0.1f, 0.1f, 0.1f, 0.1f, 0.1f, 0.1f, 0.1f};
  EXPECT_EQ(zb.test_and_write(12, 21, 0x0fu, simd::load(far), DepthTest::Less), 0x0fu);
  EXPECT_EQ(zb.test_and_write(12, 21, 0xffu, simd::load(near), DepthTest::Less), 0xffu);
  EXPECT_EQ(zb.test_and_write(12, 21, 0xffu, simd::load(far), DepthTest::Less), 0u);
  EXPECT_FLOAT_EQ(zb.key(12, 21), 0.9f);
  EXPECT_EQ(zb.key(12, 22), kEmptyDepth);
  // Lanes outside the mask are not written.
  EXPECT_EQ(zb.test_and_write(20, 23, 0x01u, simd::load(far), DepthTest::Less), 0x01u);
  EXPECT_FLOAT_EQ(zb.key(20, 23), 0.1f);
  EXPECT_EQ(zb.key(21, 23), kEmptyDepth);
}

TEST(ZBuffer, ViewDepthsLoadAndStore) {
  const int w = 6, h = 4;
  std::vector<float> z(static_cast<std::size_t>(w * h), std::numeric_limits<float>::infinity());
  z[2 * w + 3] = 2.5f;
  const DepthKey key{true, 0.1, 10};
  ZBuffer zb(ScreenRect{2, 1, 5, 4});
  load_view_depths(zb, z, w, key);
  EXPECT_FLOAT_EQ(zb.key(3, 2), 0.4f);
  EXPECT_EQ(zb.key(2, 1), kEmptyDepth);
  std::vector<float> out(z.size(), -1.0f);
  store_view_depths(zb, out, w, key);
  EXPECT_FLOAT_EQ(out[2 * w + 3], 2.5f);
  EXPECT_TRUE(std::isinf(out[1 * w + 2]));
  EXPECT_EQ(out[0], -1.0f);  // outside the buffer's rectangle: untouched
}

TEST(ZBuffer, DepthTestNameTableRoundTrips) {
  testing::expect_name_table_round_trips(kDepthTestNames,
                                         {DepthTest::Less, DepthTest::LessEqual, DepthTest::Greater, DepthTest::GreaterEqual,
                                          DepthTest::Equal, DepthTest::NotEqual, DepthTest::Always, DepthTest::Never},
                                         [](const std::string& t) { return parse_depth_test(t); },
                                         [](DepthTest t) { return to_string(t); });
  // The spelled-out aliases parse but never print, and stay out of the list of choices.
  EXPECT_EQ(parse_depth_test("not-equal"), DepthTest::NotEqual);
  EXPECT_STREQ(to_string(DepthTest::NotEqual), "notequal");
  EXPECT_EQ(enum_choices(kDepthTestNames), "less, lequal, greater, gequal, equal, notequal, always or never");
  try {
    parse_depth_test("closer", "depth_test");
    FAIL() << "no error";
  } catch (const Error& e) {
    EXPECT_EQ(e.field(), "depth_test");
    EXPECT_STREQ(e.what(), "depth_test: unknown depth test 'closer' (expected less, lequal, greater, gequal, equal, "
                           "notequal, always or never)");
  }
}
}  // namespace
}  // namespace softgfx
