#include <softgfx/raster2d/line_batch.h>

#include <gtest/gtest.h>

#include <cstdint>
#include <random>
#include <vector>

#include <softgfx/raster2d/lines.h>
#include <softgfx/util/error.h>

namespace softgfx {
namespace {

struct BatchLine {
  Pixel p0, p1;
  Rgba8 color;
};

// The second method: each line in turn walked pixel by pixel over its whole length, every pixel
// tested against the scissor (ClipMode::Scissor, no analytic clipping, no bands).
Canvas batch_reference(const std::vector<BatchLine>& lines, int w, int h, const LatticeRect& scissor) {
  Canvas c(w, h, kBlack8);
  c.set_scissor(scissor);
  for (const BatchLine& l : lines) draw_bresenham_line(c, l.p0, l.p1, l.color, ClipMode::Scissor);
  return c;
}

Canvas batch_drawn(const std::vector<BatchLine>& lines, int w, int h, const LatticeRect& scissor, int rows) {
  Canvas c(w, h, kBlack8);
  c.set_scissor(scissor);
  LineBatch batch;
  for (const BatchLine& l : lines) batch.add(l.p0, l.p1, l.color);
  EXPECT_EQ(batch.size(), lines.size());
  batch.flush(c, rows);
  EXPECT_TRUE(batch.empty());
  EXPECT_EQ(c.scissor(), scissor.intersect(c.bounds())) << "the scissor is restored";
  return c;
}

TEST(LineBatch, BandsGiveThePixelsOfTheLinesDrawnInTurn) {
  // Overlapping lines of distinct colours (so the order shows), ends partly off the canvas, in
  // every direction, zero length among them; bands of 1..9 rows and the automatic height.
  std::mt19937 rng(20261225);
  std::uniform_int_distribution<int> coord(-25, 65), band(0, 9), count(1, 40), side(0, 40);
  for (int k = 0; k < 400; ++k) {
    std::vector<BatchLine> lines;
    const int n = count(rng);
    for (int i = 0; i < n; ++i) {
      const Pixel p0{coord(rng), coord(rng)};
      const Pixel p1 = i % 9 == 0 ? p0 : Pixel{coord(rng), coord(rng)};
      lines.push_back({p0, p1, rgba8(static_cast<std::uint8_t>(i + 1), static_cast<std::uint8_t>(k), 7)});
    }
    const int x0 = side(rng), y0 = side(rng);
    const LatticeRect scissor = k % 3 == 0 ? LatticeRect{0, 0, 40, 36}
                                           : LatticeRect{x0, y0, x0 + side(rng) / 2, y0 + side(rng) / 2};
    const int rows = band(rng);
    ASSERT_TRUE(batch_drawn(lines, 41, 37, scissor, rows) == batch_reference(lines, 41, 37, scissor))
        << "case " << k << ", " << n << " lines, bands of " << rows << " rows";
  }
}

TEST(LineBatch, EveryOctantAcrossBandBoundaries) {
  // One line per octant (and the axes and diagonals) through the centre, long enough to cross
  // several 3-row bands, drawn over each other.
  std::vector<BatchLine> lines;
  const Pixel c{20, 18};
  const Pixel ends[] = {{37, 25}, {27, 35}, {13, 35}, {3, 25}, {3, 11}, {13, 1}, {27, 1}, {37, 11},
                        {38, 18}, {20, 36}, {2, 18}, {20, 0}, {38, 36}, {2, 0}, {2, 36}, {38, 0}};
  std::uint8_t i = 1;
  for (const Pixel& e : ends) lines.push_back({c, e, rgba8(i++, 200, 100)});
  for (const Pixel& e : ends) lines.push_back({e, c, rgba8(i++, 100, 200)});  // walked from the far end
  const LatticeRect all{0, 0, 40, 36};
  for (int rows : {1, 2, 3, 5, 8, 37})
    EXPECT_TRUE(batch_drawn(lines, 41, 37, all, rows) == batch_reference(lines, 41, 37, all)) << rows << " rows";
  // The centre pixel is the last line's.
  EXPECT_EQ(batch_drawn(lines, 41, 37, all, 3).at(20, 18), lines.back().color);
}

TEST(LineBatch, LinesOffTheCanvasAndLongLines) {
  // Lines wholly above, below or beside the canvas draw nothing; long lines give the canvas the
  // pixels of their whole walk (the reference walks all 400 001 steps).
  const std::vector<BatchLine> lines = {
      {{-5, 50}, {60, 45}, kWhite8},                          // above
      {{-5, -3}, {60, -9}, kWhite8},                          // below
      {{-9, -20}, {-3, 80}, kWhite8},                         // left
      {{-200000, -199950}, {200000, 200070}, rgba8(1, 2, 3)},  // x ≈ y − 60: off the canvas
      {{30, -200000}, {31, 200000}, rgba8(4, 5, 6)},         // steep, x = 30 up to y = 0 (a tie), then 31
  };
  const LatticeRect all{0, 0, 40, 36};
  const Canvas c = batch_drawn(lines, 41, 37, all, 4);
  EXPECT_TRUE(c == batch_reference(lines, 41, 37, all));
  EXPECT_EQ(c.count_not(kBlack8), 37u);  // only the steep line crosses the canvas
  EXPECT_EQ(c.at(30, 0), rgba8(4, 5, 6));
  EXPECT_EQ(c.at(31, 1), rgba8(4, 5, 6));
  EXPECT_EQ(c.at(31, 36), rgba8(4, 5, 6));
}

TEST(LineBatch, RangeIsCheckedWhenAdded) {
  LineBatch batch;
  EXPECT_THROW(batch.add({0, 0}, {kMaxLineCoordinate + 1, 0}, kWhite8), Error);
  EXPECT_THROW(batch.add({0, -kMaxLineCoordinate - 1}, {0, 0}, kWhite8), Error);
  EXPECT_TRUE(batch.empty());
  batch.add({0, 0}, {kMaxLineCoordinate, -kMaxLineCoordinate}, kWhite8);
  EXPECT_EQ(batch.size(), 1u);
}

TEST(LineBatch, BandHeightKeepsABandNearAQuarterMebibyte) {
  EXPECT_EQ(LineBatch::band_rows(1024), 64);   // 64 rows · 1024 px · 4 B = 256 KiB
  EXPECT_EQ(LineBatch::band_rows(16384), 8);   // at least 8 rows
  EXPECT_EQ(LineBatch::band_rows(100), 655);   // floor(262144 / 400)
}

}  // namespace
}  // namespace softgfx
