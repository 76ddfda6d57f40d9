// scene_triangle_share against the share bounds by hand and the partition property.
#include <gtest/gtest.h>

#include <vector>

#include <softgfx/scene/triangle_share.h>
#include <softgfx/util/error.h>

namespace softgfx {
namespace {

TEST(SceneTriangleShare, FourSharesOfTwentySixTriangles) {
  // T = 26, K = 4: ⌊26s/4⌋ = 0, 6, 13, 19, 26.
  const std::vector<std::size_t> counts{5, 0, 7, 1, 13};
  const SceneTriangleShare s1 = scene_triangle_share(counts, 1, 4);
  EXPECT_EQ(s1.total, 26u);
  EXPECT_EQ(s1.first, 6u);
  EXPECT_EQ(s1.end, 13u);
  // Triangles 6 … 12: none of the first object (0 … 4), the empty one, 1 … 7 of the third
  // (5 … 11, so all but its first), and the fourth's one (12).
  ASSERT_EQ(s1.windows.size(), 5u);
  EXPECT_EQ(s1.windows[0].begin, s1.windows[0].end);
  EXPECT_EQ(s1.windows[1].begin, s1.windows[1].end);
  EXPECT_EQ(s1.windows[2].begin, 1u);
  EXPECT_EQ(s1.windows[2].end, 7u);
  EXPECT_EQ(s1.windows[3].begin, 0u);
  EXPECT_EQ(s1.windows[3].end, 1u);
  EXPECT_EQ(s1.windows[4].begin, s1.windows[4].end);
}

TEST(SceneTriangleShare, EachObjectsWindowsCoverItInOrder) {
  const std::vector<std::size_t> counts{3, 0, 11, 1, 2, 0, 9};
  for (int k = 1; k <= 6; ++k) {
    std::vector<std::size_t> next(counts.size(), 0);  // per object: where the next window must start
    std::size_t dealt = 0;
    for (int s = 0; s < k; ++s) {
      const SceneTriangleShare share = scene_triangle_share(counts, s, k);
      std::size_t held = 0;
      for (std::size_t i = 0; i < counts.size(); ++i) {
        const TriangleWindow& w = share.windows[i];
        ASSERT_LE(w.begin, w.end);
        ASSERT_LE(w.end, counts[i]);
        if (w.end > w.begin) {
          EXPECT_EQ(w.begin, next[i]) << k << " " << s << " " << i;
          next[i] = w.end;
        }
        held += w.end - w.begin;
      }
      EXPECT_EQ(held, share.end - share.first) << k << " " << s;
      EXPECT_EQ(share.first, dealt) << k << " " << s;
      dealt = share.end;
    }
    EXPECT_EQ(dealt, 26u) << k;
    EXPECT_EQ(next, counts) << k;
  }
}

TEST(SceneTriangleShare, AShareOutsideTheSharesIsAnError) {
  const std::vector<std::size_t> counts{4};
  EXPECT_THROW(scene_triangle_share(counts, 2, 2), Error);
  EXPECT_THROW(scene_triangle_share(counts, -1, 2), Error);
  EXPECT_THROW(scene_triangle_share(counts, 0, 0), Error);
}

}  // namespace
}  // namespace softgfx
