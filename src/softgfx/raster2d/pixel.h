// Lattice pixels for the 2D raster algorithms (the contract's 2D convention): a pixel is named by
// its integer centre (x, y) in mathematical orientation, x to the right and y UP.  PixelList is
// an algorithm's result in drawing order (the teaching output); LatticeRect a closed rectangle of
// lattice points (scissor boxes, bounding boxes).
#pragma once

#include <algorithm>
#include <compare>
#include <cstdint>
#include <cstddef>
#include <vector>

namespace softgfx {

// The coordinates are 64-bit, as a binding's arrays of pixels are (numpy's int64 (N, 2), shared
// with the list without a copy); their values stay within ±2·10^6 (limits.h), so every int view of
// them (LatticeRect, canvas indices, trace rows) is exact.
struct Pixel {
  std::int64_t x = 0, y = 0;
  constexpr auto operator<=>(const Pixel&) const = default;
};

// The pixels an algorithm chose, in the order it chose them (duplicates possible where the
// algorithm itself plots a point twice, e.g. the 8 symmetric images on the diagonal).
using PixelList = std::vector<Pixel>;

// Closed lattice rectangle [xmin, xmax] × [ymin, ymax], y up; empty when xmin > xmax or
// ymin > ymax.  (Not to be confused with render/'s half-open, y-down ScreenRect: two types of one
// name would share their inline members' symbols, which the linker merges.)
struct LatticeRect {
  int xmin = 0, ymin = 0, xmax = -1, ymax = -1;
  constexpr bool empty() const { return xmin > xmax || ymin > ymax; }
  constexpr bool contains(int x, int y) const { return x >= xmin && x <= xmax && y >= ymin && y <= ymax; }
  constexpr bool contains(Pixel p) const { return contains(p.x, p.y); }
  constexpr LatticeRect intersect(const LatticeRect& o) const {
    return {std::max(xmin, o.xmin), std::max(ymin, o.ymin), std::min(xmax, o.xmax), std::min(ymax, o.ymax)};
  }
  constexpr bool operator==(const LatticeRect&) const = default;
};

// The rectangle with lower-left corner lo and upper-right corner hi.
constexpr LatticeRect lattice_rect(Pixel lo, Pixel hi) {
  return {static_cast<int>(lo.x), static_cast<int>(lo.y), static_cast<int>(hi.x), static_cast<int>(hi.y)};
}

// Smallest rectangle holding every pixel of `pixels` (empty rectangle for an empty list).
inline LatticeRect bounding_box(const PixelList& pixels) {
  if (pixels.empty()) return {};
  std::int64_t xmin = pixels[0].x, ymin = pixels[0].y, xmax = xmin, ymax = ymin;
  for (const Pixel& p : pixels) {
    xmin = std::min(xmin, p.x);
    xmax = std::max(xmax, p.x);
    ymin = std::min(ymin, p.y);
    ymax = std::max(ymax, p.y);
  }
  return lattice_rect({xmin, ymin}, {xmax, ymax});
}

// The set view of a list: sorted by (x, y), duplicates removed.
inline PixelList as_set(PixelList pixels) {
  std::sort(pixels.begin(), pixels.end());
  pixels.erase(std::unique(pixels.begin(), pixels.end()), pixels.end());
  return pixels;
}

// Drops repeated pixels, keeping each one's first occurrence (drawing order is preserved).
PixelList unique_in_order(const PixelList& pixels);

// Number of 8-connected components of the set of `pixels` (0 for an empty list): 1 means the
// curve has no gaps.  Used to show the explicit circle's gaps and to test the other curves.
int components_8(const PixelList& pixels);
// For every pixel of the set, how many of its 8 neighbours are in the set (in as_set order).
std::vector<int> neighbour_counts_8(const PixelList& pixels);

}  // namespace softgfx
