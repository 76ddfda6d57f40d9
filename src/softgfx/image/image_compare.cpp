#include <softgfx/image/image_compare.h>

#include <algorithm>
#include <cmath>
#include <string>

#include <softgfx/util/error.h>

namespace softgfx {

ImageComparison compare_images(const Image& a, const Image& b, const ImageComparisonOptions& options) {
  if (a.width() != b.width() || a.height() != b.height())
    fail("the images differ in size: " + std::to_string(a.width()) + "x" + std::to_string(a.height()) + " and " +
         std::to_string(b.width()) + "x" + std::to_string(b.height()) + " (only images of one size compare)");
  if (!(options.tolerance >= 0)) fail_field("tolerance", "must be a number at least 0");
  ImageComparison c;
  c.width = a.width();
  c.height = a.height();
  c.mask.assign(a.pixels().size(), 0);
  double sum = 0;
  for (std::size_t k = 0; k < a.pixels().size(); ++k) {
    const Rgba& p = a.pixels()[k];
    const Rgba& q = b.pixels()[k];
    double worst = 0;
    for (const double d : {std::fabs(double(p.r) - q.r), std::fabs(double(p.g) - q.g), std::fabs(double(p.b) - q.b)}) {
      // NaN against a number (or NaN) is a difference of unknown size: count it, as infinitely large.
      const double dd = std::isnan(d) ? HUGE_VAL : d;
      worst = std::max(worst, dd);
      sum += std::isnan(d) ? 0 : d;
    }
    c.max_difference = std::max(c.max_difference, worst);
    if (worst > options.tolerance) {
      c.mask[k] = 1;
      if (c.differing_pixels++ == 0) {
        c.first_x = static_cast<int>(k % static_cast<std::size_t>(c.width));
        c.first_y = static_cast<int>(k / static_cast<std::size_t>(c.width));
      }
    }
  }
  c.mean_difference = a.pixels().empty() ? 0 : sum / (3.0 * static_cast<double>(a.pixels().size()));
  return c;
}

Image comparison_picture(const Image& a, const Image& b, const ImageComparison& c) {
  constexpr int kGap = 4;
  const Rgba gap{0.5f, 0.5f, 0.5f, 1};
  if (a.width() != c.width || b.width() != c.width || a.height() != c.height || b.height() != c.height)
    fail("comparison_picture: the comparison is of images of another size");
  const long long w = 3LL * c.width + 2LL * kGap;
  if (w > Image::kMaxSide)
    fail("the comparison picture would be " + std::to_string(w) + " pixels wide, more than the " +
         std::to_string(Image::kMaxSide) + " allowed (compare images at most " +
         std::to_string((Image::kMaxSide - 2 * kGap) / 3) + " wide)");
  Image out(static_cast<int>(w), c.height, gap);
  for (int j = 0; j < c.height; ++j)
    for (int i = 0; i < c.width; ++i) {
      const Rgba& p = a.at(i, j);
      out.at(i, j) = {p.r, p.g, p.b, 1};
      const Rgba& q = b.at(i, j);
      out.at(c.width + kGap + i, j) = {q.r, q.g, q.b, 1};
      // Differences in red over A's luminance at a third, so the picture keeps its shapes.
      const std::size_t k = static_cast<std::size_t>(j) * static_cast<std::size_t>(c.width) + static_cast<std::size_t>(i);
      const float y = std::clamp(0.299f * p.r + 0.587f * p.g + 0.114f * p.b, 0.0f, 1.0f) / 3;
      out.at(2 * (c.width + kGap) + i, j) = c.mask[k] ? Rgba{1, 0, 0, 1} : Rgba{y, y, y, 1};
    }
  return out;
}

}  // namespace softgfx
