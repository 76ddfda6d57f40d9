#include <softgfx/raster2d/canvas.h>

#include <gtest/gtest.h>

#include <softgfx/util/error.h>

namespace softgfx {
namespace {

TEST(Canvas, LatticeYUpMapsToImageRowHMinus1MinusY) {
  Canvas c(4, 3);
  const Rgba8 red = rgba8(255, 0, 0);
  c.plot(1, 0, red);  // bottom row of the lattice
  c.plot(3, 2, red);  // top row
  const Image img = c.to_image();
  EXPECT_EQ(img.at(1, 2), (Rgba{1, 0, 0, 1})) << "lattice (1,0) must be image row 2";
  EXPECT_EQ(img.at(3, 0), (Rgba{1, 0, 0, 1})) << "lattice (3,2) must be image row 0";
  EXPECT_EQ(img.at(0, 0), (Rgba{0, 0, 0, 1}));
  EXPECT_EQ(c.count_not(kBlack8), 2u);
}

TEST(Canvas, ImageRoundTripIsExact) {
  Canvas c(5, 4);
  for (int y = 0; y < 4; ++y)
    for (int x = 0; x < 5; ++x)
      c.plot(x, y, rgba8(static_cast<std::uint8_t>(x * 50), static_cast<std::uint8_t>(y * 60), 7, 200));
  const Canvas back = Canvas::from_image(c.to_image());
  EXPECT_TRUE(back == c);
}

TEST(Canvas, PackedChannelOrder) {
  const Rgba8 c = rgba8(1, 2, 3, 4);
  EXPECT_EQ(red8(c), 1);
  EXPECT_EQ(green8(c), 2);
  EXPECT_EQ(blue8(c), 3);
  EXPECT_EQ(alpha8(c), 4);
  EXPECT_EQ(to_rgba8(Rgba{1, 0.5f, 0, 1}), rgba8(255, 128, 0, 255));  // 127.5 rounds half up
}

TEST(Canvas, ScissorClipsPlotsAndSpans) {
  Canvas c(10, 10);
  c.set_scissor({2, 3, 6, 7});
  const Rgba8 w = kWhite8;
  c.plot(1, 5, w);   // left of the box
  c.plot(2, 3, w);   // on its corner: inside (closed rectangle)
  c.plot(6, 8, w);   // above
  c.fill_span(5, -100, 100, w);  // clipped to x = 2..6
  c.fill_span(2, 0, 9, w);       // row outside the box
  c.fill_span(4, 5, 4, w);       // empty span
  EXPECT_EQ(c.count_not(kBlack8), 1u + 5u);
  for (int x = 0; x < 10; ++x) EXPECT_EQ(c.at(x, 5) == w, x >= 2 && x <= 6) << "pixel " << x << ",5";
  EXPECT_EQ(c.at(2, 3), w);
}

TEST(Canvas, ScissorIsIntersectedWithBounds) {
  Canvas c(8, 6);
  c.set_scissor({-5, -5, 100, 2});
  EXPECT_EQ(c.scissor(), (LatticeRect{0, 0, 7, 2}));
  c.set_scissor({10, 10, 20, 20});
  EXPECT_TRUE(c.scissor().empty());
  c.fill_span(12, 10, 20, kWhite8);
  c.plot(3, 3, kWhite8);
  EXPECT_EQ(c.count_not(kBlack8), 0u);
  c.reset_scissor();
  EXPECT_EQ(c.scissor(), c.bounds());
}

TEST(Canvas, SizeLimitsAreErrors) {
  EXPECT_THROW(Canvas(0, 5), Error);
  EXPECT_THROW(Canvas(5, -1), Error);
  EXPECT_THROW(Canvas(16385, 1), Error);
  EXPECT_NO_THROW(Canvas(16384, 1));
}

TEST(PixelList, BoundingBoxSetAndUniqueInOrder) {
  const PixelList l{{3, -1}, {0, 2}, {3, -1}, {-4, 0}, {0, 2}};
  EXPECT_EQ(bounding_box(l), (LatticeRect{-4, -1, 3, 2}));
  EXPECT_TRUE(bounding_box({}).empty());
  EXPECT_EQ(as_set(l), (PixelList{{-4, 0}, {0, 2}, {3, -1}}));
  EXPECT_EQ(unique_in_order(l), (PixelList{{3, -1}, {0, 2}, {-4, 0}}));
}

}  // namespace
}  // namespace softgfx
