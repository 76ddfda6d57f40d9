// Pattern fill (the notes' "umplere folosind un șablon repetitiv"): an area is painted with a
// repeating tile image instead of one colour.  The tile is anchored at the canvas origin, so
// neighbouring areas filled with the same pattern join seamlessly: lattice point (x, y) takes tile
// column x mod W and tile row H−1−(y mod H) (tile row 0 is the top of the tile image, so the
// tile appears upright in the written image, whose bottom row is lattice row 0).
#pragma once

#include <vector>

#include <softgfx/image/image.h>
#include <softgfx/raster2d/canvas.h>

namespace softgfx {

struct Pattern {
  int width = 0, height = 0;
  std::vector<Rgba8> texels;  // row-major, row 0 at the top of the tile

  // A tile of the given size and texels (size mismatch or an empty tile is an Error).
  Pattern(int w, int h, std::vector<Rgba8> t);
  static Pattern from_image(const Image& tile);
  // A two-colour checkerboard of `cell`×`cell` squares, 2·cell on a side.
  static Pattern checker(int cell, Rgba8 a, Rgba8 b);

  // The texel that lattice point (x, y) takes.
  Rgba8 at_lattice(int x, int y) const {
    const int u = ((x % width) + width) % width;
    const int v = height - 1 - ((y % height) + height) % height;
    return texels[static_cast<std::size_t>(v) * static_cast<std::size_t>(width) + static_cast<std::size_t>(u)];
  }
};

// Paints lattice points x0..x1 of row y with the pattern; the span must lie inside the canvas
// bounds (the filling algorithms clip before calling).
void pattern_span(Canvas& canvas, const Pattern& pattern, int y, int x0, int x1);

// Paints a closed lattice rectangle (cut to the canvas' scissor rectangle) with the pattern.
void fill_rect_pattern(Canvas& canvas, const LatticeRect& r, const Pattern& pattern);

}  // namespace softgfx
