#include <softgfx/raster2d/lattice_image.h>

#include <gtest/gtest.h>

#include <softgfx/util/error.h>

namespace softgfx {
namespace {

bool is(const Rgba& px, Rgba8 c) { return to_rgba8(px) == c; }

TEST(LatticeImage, OnePixelPerLatticePointYUp) {
  // Bounding box x −2..1, y 3..5: 4×3 image; lattice (x, y) → column x + 2, row 5 − y.
  const PixelList l{{-2, 3}, {1, 5}, {0, 4}};
  const LatticeRect region = image_region(l);
  EXPECT_EQ(region, (LatticeRect{-2, 3, 1, 5}));
  const Image img = lattice_image(l, region).to_image();
  ASSERT_EQ(img.width(), 4);
  ASSERT_EQ(img.height(), 3);
  for (int j = 0; j < 3; ++j)
    for (int i = 0; i < 4; ++i) {
      const bool on = (i == 0 && j == 2) || (i == 3 && j == 0) || (i == 2 && j == 1);
      EXPECT_TRUE(is(img.at(i, j), on ? kWhite8 : kBlack8)) << "image pixel " << i << "," << j;
    }
}

TEST(LatticeImage, SizeIsOriginBasedAndClips) {
  const PixelList l{{0, 0}, {2, 1}, {5, 5}, {-1, 0}};
  const LatticeRect region = image_region(l, LatticeSize{3, 2});
  EXPECT_EQ(region, (LatticeRect{0, 0, 2, 1}));
  const Image img = lattice_image(l, region).to_image();
  EXPECT_TRUE(is(img.at(0, 1), kWhite8));  // (0,0): bottom-left
  EXPECT_TRUE(is(img.at(2, 0), kWhite8));  // (2,1): top-right
  int lit = 0;
  for (const Rgba& p : img.pixels()) lit += is(p, kWhite8) ? 1 : 0;
  EXPECT_EQ(lit, 2);
  EXPECT_EQ(parse_lattice_size("64x48", "--size").width, 64);
  EXPECT_EQ(parse_lattice_size("64x48", "--size").height, 48);
  for (const char* bad : {"64", "x48", "64x", "0x5", "5x-1", "16385x2", "axb", "6 4x2"})
    EXPECT_THROW(parse_lattice_size(bad, "--size"), Error) << bad;
  EXPECT_THROW(lattice_image({{0, 0}, {20000, 0}}, image_region({{0, 0}, {20000, 0}})), Error);
}

TEST(TeachingView, CellsGridAndIdealPrimitive) {
  // Region x 0..3, y 0..1 at K = 10: a 40×20 image; lattice (x, y) is the cell with columns
  // 10x..10x+9 and rows 10(1−y)..10(1−y)+9.
  const PixelList chosen{{0, 0}, {3, 1}};
  const auto ideal = std::vector{IdealShape::segment({0, 0}, {3, 1})};
  const Image img = teaching_view(chosen, {0, 0, 3, 1}, 10, ideal).to_image();
  ASSERT_EQ(img.width(), 40);
  ASSERT_EQ(img.height(), 20);
  const Rgba8 cell = rgba8(116, 166, 230), white = rgba8(255, 255, 255), grid = rgba8(200, 200, 200);
  const Rgba8 red = rgba8(220, 30, 30);
  EXPECT_TRUE(is(img.at(37, 2), cell)) << "inside the cell of (3,1), away from the ideal line";
  EXPECT_TRUE(is(img.at(12, 2), white)) << "the cell of (1,1) is not chosen";
  EXPECT_TRUE(is(img.at(20, 3), grid)) << "the border between cells (1,1) and (2,1)";
  // The ideal segment runs from the centre of (0,0), image (5, 15), to that of (3,1), (35, 5):
  // at image column 20.5 it is at row 15 − 10·15.5/30 = 9.83, inside image pixel (20, 9).
  EXPECT_TRUE(is(img.at(20, 9), red));
  EXPECT_TRUE(is(img.at(20, 17), white) || is(img.at(20, 17), grid));
}

TEST(TeachingView, CircleSeenThroughASmallWindow) {
  // A circle of radius 10^6 through the window x 0..9, y −5..4: only the arc near (10^6 − ...)
  // is near; centred at (−999995, 0), the circle crosses y = 0 at x = 5.
  const Image img = teaching_view({}, {0, -5, 9, 4}, 8, {IdealShape::circle({-999995, 0}, 1000000)}).to_image();
  // Lattice (5, 0) → cell centre image (5·8 + 4, (4 − 0)·8 + 4) = (44, 36).
  EXPECT_TRUE(is(img.at(44, 36), rgba8(220, 30, 30)));
  EXPECT_TRUE(is(img.at(4, 36), rgba8(70, 70, 70))) << "the lattice point (0, 0)";
  EXPECT_TRUE(is(img.at(2, 37), rgba8(255, 255, 255)));
}

TEST(TeachingView, LimitsAreErrors) {
  EXPECT_THROW(teaching_view({}, {0, 0, 3, 3}, 0, {}), Error);
  EXPECT_THROW(teaching_view({}, {0, 0, 3, 3}, kMaxZoom + 1, {}), Error);
  EXPECT_THROW(teaching_view({}, {0, 0, 2000, 3}, 16, {}), Error);
}

}  // namespace
}  // namespace softgfx
