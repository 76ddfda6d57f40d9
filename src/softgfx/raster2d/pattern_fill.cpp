#include <softgfx/raster2d/pattern_fill.h>

#include <algorithm>
#include <string>

#include <softgfx/util/error.h>

namespace softgfx {

Pattern::Pattern(int w, int h, std::vector<Rgba8> t) : width(w), height(h), texels(std::move(t)) {
  if (w <= 0 || h <= 0 || texels.size() != static_cast<std::size_t>(w) * static_cast<std::size_t>(h))
    fail("pattern: a " + std::to_string(w) + "x" + std::to_string(h) + " tile needs that many texels, got " +
         std::to_string(texels.size()));
}

Pattern Pattern::from_image(const Image& tile) {
  std::vector<Rgba8> t;
  t.reserve(tile.pixels().size());
  for (const Rgba& c : tile.pixels()) t.push_back(to_rgba8(c));
  return Pattern(tile.width(), tile.height(), std::move(t));
}

Pattern Pattern::checker(int cell, Rgba8 a, Rgba8 b) {
  if (cell <= 0 || cell > 4096) fail("pattern: checker cell size must be 1..4096");
  const int n = 2 * cell;
  std::vector<Rgba8> t(static_cast<std::size_t>(n) * static_cast<std::size_t>(n));
  for (int v = 0; v < n; ++v)
    for (int u = 0; u < n; ++u)
      t[static_cast<std::size_t>(v) * static_cast<std::size_t>(n) + static_cast<std::size_t>(u)] =
          ((u / cell) + (v / cell)) % 2 == 0 ? a : b;
  return Pattern(n, n, std::move(t));
}

void pattern_span(Canvas& canvas, const Pattern& p, int y, int x0, int x1) {
  if (x0 > x1) return;
  const int v = p.height - 1 - ((y % p.height) + p.height) % p.height;
  const Rgba8* tile_row = p.texels.data() + static_cast<std::size_t>(v) * static_cast<std::size_t>(p.width);
  Rgba8* dst = canvas.row(y) + x0;
  // Copy whole runs of the tile row instead of one texel lookup (two modulos) per pixel.
  int u = ((x0 % p.width) + p.width) % p.width;
  int left = x1 - x0 + 1;
  while (left > 0) {
    const int n = std::min(p.width - u, left);
    dst = std::copy(tile_row + u, tile_row + u + n, dst);
    left -= n;
    u = 0;
  }
}

void fill_rect_pattern(Canvas& canvas, const LatticeRect& r, const Pattern& pattern) {
  const LatticeRect c = r.intersect(canvas.scissor());
  for (int y = c.ymin; y <= c.ymax; ++y) pattern_span(canvas, pattern, y, c.xmin, c.xmax);
}

}  // namespace softgfx
