// Comparing two images pixel by pixel: how many pixels differ and by how much, and a picture
// that shows where.  Two renders of one scene by two methods (or an image before and after a
// change) are compared on the values a file stores: 8-bit files are compared in 8-bit levels,
// float files (PFM) in their own units.  Invariants: the images have the same size (else an
// Error); a pixel differs when some channel of R, G, B differs by more than `tolerance`; alpha is
// not compared (every softgfx output is opaque).
#pragma once

#include <cstddef>
#include <cstdint>
#include <vector>

#include <softgfx/image/image.h>

namespace softgfx {

struct ImageComparisonOptions {
  double tolerance = 0;  // a channel difference at most this large counts as equal
};

struct ImageComparison {
  int width = 0, height = 0;
  std::size_t differing_pixels = 0;  // pixels with some |a − b| > tolerance in R, G or B
  double max_difference = 0;         // the largest |a − b| over every pixel and channel
  double mean_difference = 0;        // the mean of |a − b| over every pixel and channel
  // The first differing pixel in row order (image coordinates, row 0 at the top); -1 when none.
  int first_x = -1, first_y = -1;
  // Per pixel: 1 where it differs, else 0 (row-major, width × height).
  std::vector<std::uint8_t> mask;
};

// Compares `a` and `b` channel by channel.  Error (naming both sizes) when their sizes differ.
ImageComparison compare_images(const Image& a, const Image& b, const ImageComparisonOptions& options = {});

// The three panels side by side, a 4-pixel grey gap between them: A, B, and the difference
// (each differing pixel pure red over a dimmed grey copy of A, so the shape stays readable).
// The picture is (3·width + 8) × height; an Error when that exceeds the image limit.
Image comparison_picture(const Image& a, const Image& b, const ImageComparison& comparison);

}  // namespace softgfx
