#include <softgfx/shading/texture.h>

#include <cmath>

#include <gtest/gtest.h>

namespace softgfx {
namespace {

// 2 × 2: top row red, green; bottom row blue, white (row 0 is the image's top).
Image four() {
  Image img(2, 2);
  img.at(0, 0) = {1, 0, 0, 1};
  img.at(1, 0) = {0, 1, 0, 1};
  img.at(0, 1) = {0, 0, 1, 1};
  img.at(1, 1) = {1, 1, 1, 1};
  return img;
}

void expect_color(Vec3f got, Vec3f want, const char* what) {
  EXPECT_NEAR(got.x, want.x, 1e-6) << what;
  EXPECT_NEAR(got.y, want.y, 1e-6) << what;
  EXPECT_NEAR(got.z, want.z, 1e-6) << what;
}

TEST(Texture, TexelCentresAndOrientation) {
  const TextureSampler t(four(), TextureWrap::Clamp);
  // Texel (i, j) has its centre at u = (i + ½)/2, v = 1 − (j + ½)/2: v grows upward.
  expect_color(t.sample(0.25f, 0.75f), {1, 0, 0}, "top-left texel");
  expect_color(t.sample(0.75f, 0.75f), {0, 1, 0}, "top-right texel");
  expect_color(t.sample(0.25f, 0.25f), {0, 0, 1}, "bottom-left texel");
  expect_color(t.sample(0.75f, 0.25f), {1, 1, 1}, "bottom-right texel");
}

TEST(Texture, BilinearWeights) {
  const TextureSampler t(four(), TextureWrap::Clamp);
  // The image centre: the mean of the four.
  expect_color(t.sample(0.5f, 0.5f), {0.5f, 0.5f, 0.5f}, "centre");
  // A quarter of the way from the top-left centre to the top-right one: 3/4 red + 1/4 green.
  expect_color(t.sample(0.375f, 0.75f), {0.75f, 0.25f, 0}, "along the top row");
}

TEST(Texture, RepeatAndClamp) {
  const TextureSampler r(four(), TextureWrap::Repeat), c(four(), TextureWrap::Clamp);
  for (float u : {0.1f, 0.3f, 0.62f, 0.9f})
    for (float v : {0.05f, 0.4f, 0.77f}) {
      const Vec3f a = r.sample(u, v), b = r.sample(u + 3, v - 2);
      EXPECT_NEAR(a.x, b.x, 1e-5) << u << "," << v;
      EXPECT_NEAR(a.y, b.y, 1e-5) << u << "," << v;
    }
  // Repeat blends across the seam: at u = 0 the left and right columns meet half and half.
  expect_color(r.sample(0.0f, 0.75f), {0.5f, 0.5f, 0}, "repeat seam");
  // Clamp extends the border texels.
  expect_color(c.sample(0.0f, 0.75f), {1, 0, 0}, "clamp left");
  expect_color(c.sample(5.0f, 0.75f), {0, 1, 0}, "clamp right");
  expect_color(c.sample(0.25f, -3.0f), {0, 0, 1}, "clamp bottom");
  expect_color(r.texel(-1, 2), {0, 1, 0}, "repeat index");  // (−1, 2) wraps to (1, 0)
  expect_color(c.texel(-1, 2), {0, 0, 1}, "clamp index");
}

TEST(Texture, NonFiniteCoordinates) {
  const TextureSampler t(four(), TextureWrap::Repeat);
  expect_color(t.sample(std::nanf(""), 0.5f), {1, 0, 0}, "NaN");
  const Vec3f huge = t.sample(1e30f, 0.5f);
  EXPECT_TRUE(std::isfinite(huge.x));
}

}  // namespace
}  // namespace softgfx
