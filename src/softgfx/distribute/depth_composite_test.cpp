// Binary swap with the fold against a second method: the frames merged one after another, and a
// per-pixel brute force over all ranks of the lexicographic rule (nearer key, then lower share),
// for K = 1 … 7 frames with many exact ties; and the bytes each rank sends against the textbook
// A·(1 − 1/p) pixels (Ma et al. 1994), plus A for a folded rank.
#include <softgfx/distribute/depth_composite.h>

#include <cstring>
#include <random>

#include <gtest/gtest.h>

#include <softgfx/distribute/thread_world.h>
#include <softgfx/raster/zbuffer.h>

namespace softgfx::distribute {
namespace {

// Keys from a set of four values (and empty), so that ties between ranks are common.
DepthLayer random_layer(int rank, int w, int h, bool with_z, unsigned seed) {
  std::mt19937 rng(seed * 7919u + static_cast<unsigned>(rank));
  std::uniform_int_distribution<int> pick(0, 4);
  DepthLayer l;
  l.width = w;
  l.height = h;
  for (std::size_t i = 0; i < l.pixels(); ++i) {
    const int k = pick(rng);
    l.keys.push_back(k == 0 ? kEmptyDepth : 0.25f * static_cast<float>(k));
    l.shares.push_back(static_cast<std::uint32_t>(rank));
    l.color.push_back({static_cast<float>(rank), static_cast<float>(i), static_cast<float>(k), 1});
    if (with_z) l.view_z.push_back(k == 0 ? INFINITY : 10.0f - static_cast<float>(k));
  }
  return l;
}

bool same_bits(const DepthLayer& a, const DepthLayer& b) {
  auto eq = [](const auto& x, const auto& y) {
    return x.size() == y.size() && (x.empty() || std::memcmp(x.data(), y.data(), x.size() * sizeof(x[0])) == 0);
  };
  return a.width == b.width && a.height == b.height && eq(a.keys, b.keys) && eq(a.shares, b.shares) && eq(a.color, b.color) &&
         eq(a.view_z, b.view_z);
}

TEST(DepthComposite, BinarySwapWithTheFoldEqualsTheMergeInOrderForAnyRankCount) {
  for (int k = 1; k <= 7; ++k)
    for (const bool with_z : {false, true}) {
      const int w = 13, h = 7;  // 91 pixels: halves of odd sizes in every round
      std::vector<DepthLayer> layers;
      for (int r = 0; r < k; ++r) layers.push_back(random_layer(r, w, h, with_z, static_cast<unsigned>(k)));
      const DepthLayer expected = composite_in_order(layers);
      // The brute force: per pixel the rank with the largest key, the lowest rank among equals.
      for (std::size_t i = 0; i < expected.pixels(); ++i) {
        int best = 0;
        for (int r = 1; r < k; ++r)
          if (layers[static_cast<std::size_t>(r)].keys[i] > layers[static_cast<std::size_t>(best)].keys[i]) best = r;
        ASSERT_EQ(expected.shares[i], static_cast<std::uint32_t>(best)) << "pixel " << i << ", " << k << " ranks";
      }
      DepthLayer got;
      run_ranks(k, [&](Communicator& c) {
        DepthLayer out = binary_swap_composite(c, layers[static_cast<std::size_t>(c.rank())]);
        if (c.rank() == 0)
          got = std::move(out);
        else
          EXPECT_EQ(out.pixels(), 0u);
      });
      EXPECT_TRUE(same_bits(got, expected)) << k << " ranks, view_z " << with_z;
    }
}

TEST(DepthComposite, EachRankSendsTheTextbookPixelCount) {
  // A = 64 pixels divides evenly by p = 1, 2, 4: each of the p ranks sends A/2 + A/4 + … = A(1 − 1/p)
  // pixels in log₂ p rounds; a folded rank (K = 5, 6, 7 above p = 4) sends its whole frame, A.
  const int a = 64;
  for (int k = 1; k <= 7; ++k) {
    std::vector<CompositeStats> stats(static_cast<std::size_t>(k));
    run_ranks(k, [&](Communicator& c) {
      binary_swap_composite(c, random_layer(c.rank(), 8, 8, false, 1), &stats[static_cast<std::size_t>(c.rank())]);
    });
    const int p = k >= 4 ? 4 : k >= 2 ? 2 : 1;
    for (int r = 0; r < k; ++r) {
      const CompositeStats& s = stats[static_cast<std::size_t>(r)];
      if (r < p) {
        EXPECT_EQ(s.pixels_sent, static_cast<std::uint64_t>(a - a / p)) << "rank " << r << " of " << k;
        EXPECT_EQ(s.rounds, p == 4 ? 2 : p == 2 ? 1 : 0);
      } else {
        EXPECT_EQ(s.pixels_sent, static_cast<std::uint64_t>(a)) << "folded rank " << r << " of " << k;
      }
    }
  }
}

TEST(DepthComposite, ATieGoesToTheLowerShareWhateverTheOrderOfMerging) {
  DepthLayer a, b;
  for (DepthLayer* l : {&a, &b}) {
    l->width = 1;
    l->height = 1;
    l->keys = {0.5f};
    l->color = {{l == &a ? 1.0f : 2.0f, 0, 0, 1}};
  }
  a.shares = {3};
  b.shares = {1};
  DepthLayer ab = a, ba = b;
  merge_pixels(ab, 0, b, 1);
  merge_pixels(ba, 0, a, 1);
  EXPECT_EQ(ab.color[0].r, 2.0f);  // share 1 is earlier in scene order than share 3
  EXPECT_EQ(ba.color[0].r, 2.0f);
  EXPECT_TRUE(in_front(0.6f, 9, 0.5f, 0));  // nearer beats earlier
}

}  // namespace
}  // namespace softgfx::distribute
