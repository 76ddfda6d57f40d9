#include <softgfx/image/image_compare.h>

#include <gtest/gtest.h>

namespace softgfx {
namespace {

TEST(ImageCompare, CountsDifferingPixelsAndTheLargestDifference) {
  Image a(4, 3, {0.5f, 0.5f, 0.5f, 1}), b = a;
  b.at(1, 0).g = 0.75f;  // |Δ| = 0.25
  b.at(3, 2).r = 0.0f;   // |Δ| = 0.5, the largest
  const ImageComparison c = compare_images(a, b);
  EXPECT_EQ(c.width, 4);
  EXPECT_EQ(c.height, 3);
  EXPECT_EQ(c.differing_pixels, 2u);
  EXPECT_DOUBLE_EQ(c.max_difference, 0.5);
  // Mean over 4·3 pixels × 3 channels: (0.25 + 0.5) / 36.
  EXPECT_DOUBLE_EQ(c.mean_difference, 0.75 / 36);
  EXPECT_EQ(c.first_x, 1);
  EXPECT_EQ(c.first_y, 0);
  EXPECT_TRUE(c.mask[0 * 4 + 1]);
  EXPECT_TRUE(c.mask[2 * 4 + 3]);
  EXPECT_FALSE(c.mask[0]);
}

TEST(ImageCompare, ToleranceAndAlpha) {
  Image a(2, 1, {0.5f, 0.5f, 0.5f, 1}), b = a;
  b.at(0, 0).b = 0.6f;
  b.at(1, 0).a = 0.0f;  // alpha is not compared
  EXPECT_EQ(compare_images(a, b, {0.2}).differing_pixels, 0u);
  EXPECT_EQ(compare_images(a, b, {0.05}).differing_pixels, 1u);
  EXPECT_EQ(compare_images(a, a).differing_pixels, 0u);
  EXPECT_EQ(compare_images(a, a).first_x, -1);
}

TEST(ImageCompare, SizeMismatchIsAnError) {
  try {
    compare_images(Image(2, 2), Image(3, 2));
    FAIL() << "no error";
  } catch (const Error& e) {
    EXPECT_EQ(std::string(e.what()), "the images differ in size: 2x2 and 3x2 (only images of one size compare)");
    EXPECT_EQ(e.exit_status(), 2);
  }
}

TEST(ImageCompare, PictureHasThreePanelsWithTheDifferencesInRed) {
  Image a(3, 2, {0, 0, 1, 1}), b = a;
  b.at(2, 1) = {1, 1, 1, 1};
  const ImageComparison c = compare_images(a, b);
  const Image p = comparison_picture(a, b, c);
  ASSERT_EQ(p.width(), 3 * 3 + 8);
  ASSERT_EQ(p.height(), 2);
  EXPECT_EQ(p.at(0, 0), (Rgba{0, 0, 1, 1}));                  // A
  EXPECT_EQ(p.at(3, 0), (Rgba{0.5f, 0.5f, 0.5f, 1}));         // the gap
  EXPECT_EQ(p.at(7 + 2, 1), (Rgba{1, 1, 1, 1}));              // B's changed pixel
  EXPECT_EQ(p.at(14 + 2, 1), (Rgba{1, 0, 0, 1}));             // marked
  const float y = 0.114f / 3;                                 // A's luminance, dimmed
  EXPECT_FLOAT_EQ(p.at(14, 0).r, y);
  EXPECT_FLOAT_EQ(p.at(14, 0).g, y);
}

}  // namespace
}  // namespace softgfx
