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

TEST(LatticeImage, ViewIsParsed) {
  EXPECT_EQ(parse_lattice_view("-1,-2,3,4", "--view"), (LatticeRect{-1, -2, 3, 4}));
  EXPECT_EQ(parse_lattice_view("5,5,5,5", "--view"), (LatticeRect{5, 5, 5, 5}));
  for (const char* bad : {"1,2,3", "1,2,3,4,5", "3,0,1,0", "0,3,1,0", "0,0,1.5,2", "0,0,2000000,1", "a,b,c,d", "nan,0,1,1"})
    EXPECT_THROW(parse_lattice_view(bad, "--view"), Error) << bad;
  // The plain picture of a view as a display list: the same pixels as the image.
  const PixelList l{{0, 0}, {1, 0}, {2, 0}, {5, 1}};
  const Picture pic = lattice_picture(l, {-1, -1, 6, 2});
  EXPECT_EQ(render_picture(pic), lattice_image(l, {-1, -1, 6, 2}));
  ASSERT_EQ(pic.items.size(), 1u);
  EXPECT_EQ(pic.items[0].rects.size(), 2u);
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

TEST(TeachingView, RegionHoldsTheWholeIdealShapeWithAMargin) {
  // The circle R = 7 reaches y = ±7 and x = ±7; its pixels too, so the frame is ±8.
  EXPECT_EQ(teaching_region({{0, 7}, {0, -7}, {7, 0}, {-7, 0}}, {IdealShape::circle({0, 0}, 7)}), (LatticeRect{-8, -8, 8, 8}));
  // The triangle 0,0 14,3 6,11 fills no pixel at its apex (6, 11) nor at x = 14; the frame
  // still holds the vertices: x −1..15, y −1..12.
  EXPECT_EQ(teaching_region({{1, 1}, {5, 9}}, {IdealShape::polygon({{0, 0}, {14, 3}, {6, 11}})}), (LatticeRect{-1, -1, 15, 12}));
  // Fractional vertices widen to the lattice points around them.
  EXPECT_EQ(teaching_region({}, {IdealShape::polygon({{0.5, -0.5}, {2.2, 3.7}})}, 0), (LatticeRect{0, -1, 3, 4}));
  // An ellipse by its semi-axes, a segment by its end points.
  EXPECT_EQ(teaching_region({}, {IdealShape::ellipse({2, 1}, 10, 4)}, 2), (LatticeRect{-10, -5, 14, 7}));
  EXPECT_EQ(teaching_region({}, {IdealShape::segment({-3, -2}, {9, 3})}), (LatticeRect{-4, -3, 10, 4}));
  EXPECT_EQ(teaching_region({}, {}, 0), (LatticeRect{0, 0, 0, 0}));
}

TEST(TeachingView, LabelsDrawTheCoordinatesUnderTheirColumns) {
  // Region x 0..3, y 0..1 at K = 10 with labels (text scale 1): the left margin is the widest
  // y label (5 pixels) + 3, the bottom margin the text height 7 + 3, one pixel of room on the
  // right and top: 8 + 40 + 1 by 10 + 20 + 1 pixels.
  TeachingOptions opt;
  opt.labels = true;
  const Picture pic = teaching_picture({}, {0, 0, 3, 1}, 10, {}, opt);
  EXPECT_EQ(pic.width, 49);
  EXPECT_EQ(pic.height, 31);
  const Image img = render_picture(pic).to_image();
  // The cells start at canvas x = 8, y = 10: cell (0,0)'s centre is canvas (12.5, 14.5).  The
  // label "0" is centred under it, its top 2 pixels below the cells (canvas y 8, image row 22):
  // the glyph's top row .###. covers columns 11 + 1 .. 11 + 3.
  const Rgba8 label = rgba8(60, 60, 60);
  for (int x = 10; x <= 16; ++x) EXPECT_EQ(is(img.at(x, 22), label), x >= 12 && x <= 14) << x;
  // Nothing of the label reaches into the cells (image rows 1..20).
  for (int y = 1; y <= 20; ++y)
    for (int x = 8; x < 48; ++x) EXPECT_FALSE(is(img.at(x, y), label)) << x << "," << y;
  // The y label "1" is right-aligned 2 pixels left of the cells (its box x 2..6), centred on
  // row 1's centre (canvas y 24.5, box y 22..28): its bottom row .###. at canvas y 22, image row 8.
  for (int x = 0; x <= 7; ++x) EXPECT_EQ(is(img.at(x, 8), label), x >= 3 && x <= 5) << x;
}

TEST(TeachingView, DefaultOptionsAreTheBareView) {
  const PixelList chosen{{0, 0}, {1, 1}, {2, 1}};
  const auto ideal = std::vector{IdealShape::segment({0, 0}, {2, 1})};
  const Picture pic = teaching_picture(chosen, {0, 0, 2, 1}, 12, ideal);
  EXPECT_EQ(pic.width, 36);
  EXPECT_EQ(pic.height, 24);
  EXPECT_EQ(render_picture(pic), teaching_view(chosen, {0, 0, 2, 1}, 12, ideal));
  // The chosen pixels (1,1) and (2,1) are one run: one rectangle of 24×12 pixels.
  ASSERT_EQ(pic.items[0].rects.size(), 2u);
  EXPECT_EQ(pic.items[0].rects[1], (LatticeRect{12, 12, 35, 23}));
}

TEST(TeachingView, LimitsAreErrors) {
  EXPECT_THROW(teaching_view({}, {0, 0, 3, 3}, 0, {}), Error);
  EXPECT_THROW(teaching_view({}, {0, 0, 3, 3}, kMaxZoom + 1, {}), Error);
  EXPECT_THROW(teaching_view({}, {0, 0, 2000, 3}, 16, {}), Error);
}

}  // namespace
}  // namespace softgfx
