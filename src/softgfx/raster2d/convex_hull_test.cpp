#include <softgfx/raster2d/convex_hull.h>

#include <gtest/gtest.h>

namespace softgfx {
namespace {

TEST(ConvexHull, DropsInteriorRepeatedAndCollinearPoints) {
  // The unit square's corners, its centre, a repeated corner and the midpoints of two edges: the
  // hull is the four corners, counterclockwise from the lowest-leftmost one.
  const std::vector<Vec2> h = convex_hull({{1, 1}, {0.5, 0.5}, {0, 0}, {0.5, 0}, {1, 0}, {0, 1}, {0, 0.5}, {1, 1}});
  const std::vector<Vec2> want = {{0, 0}, {1, 0}, {1, 1}, {0, 1}};
  ASSERT_EQ(h.size(), want.size());
  for (std::size_t i = 0; i < h.size(); ++i) {
    EXPECT_EQ(h[i].x, want[i].x) << i;
    EXPECT_EQ(h[i].y, want[i].y) << i;
  }
}

TEST(ConvexHull, FewerThanThreeNonCollinearPointsGiveNothing) {
  EXPECT_TRUE(convex_hull({}).empty());
  EXPECT_TRUE(convex_hull({{0, 0}, {1, 1}}).empty());
  EXPECT_TRUE(convex_hull({{0, 0}, {1, 1}, {2, 2}, {3, 3}}).empty());
  EXPECT_EQ(convex_hull({{0, 0}, {1, 1}, {2, 2}, {0, 2}}).size(), 3u);
}

}  // namespace
}  // namespace softgfx
