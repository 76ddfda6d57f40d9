// Binning for the tiled rasterizer ("sort-middle" parallel rendering, Molnar et al. 1994): the
// image (or one band of it) is cut into square tiles and every triangle is listed in each tile its
// bounds touch.  Lists are kept per part of the polygon list (one writer each, no locks) and in
// triangle order, so a tile draws its triangles in scene order by walking the parts in order:
// tiles are independent of each other, and the result does not depend on which thread drew which.
// The lists hold the triangles' data itself (not an index), so a tile streams through its lists
// instead of chasing triangles all over memory.
#pragma once

#include <algorithm>
#include <cstdint>
#include <span>
#include <type_traits>
#include <vector>

#include <softgfx/raster/rasterizer.h>

namespace softgfx {

inline constexpr int kTileSize = 64;

// The tiles of a pixel area, row by row.
struct TileGrid {
  ScreenRect area;
  int cols = 0, rows = 0;

  TileGrid() = default;
  explicit TileGrid(const ScreenRect& a)
      : area(a), cols((a.width() + kTileSize - 1) / kTileSize), rows((a.height() + kTileSize - 1) / kTileSize) {}
  int count() const { return cols * rows; }
  ScreenRect tile(int t) const {
    const int x0 = area.x0 + (t % cols) * kTileSize, y0 = area.y0 + (t / cols) * kTileSize;
    return ScreenRect{x0, y0, std::min(x0 + kTileSize, area.x1), std::min(y0 + kTileSize, area.y1)};
  }
};

// A growable array of trivially copyable items that appends n of them with one capacity check
// (std::vector::push_back checks per item, insert() calls memmove): a tile bin.  Its storage is
// kept from frame to frame; clear() only forgets the items.
template <typename T>
class BinBuffer {
  static_assert(std::is_trivially_copyable_v<T>);

 public:
  void clear() { size_ = 0; }
  std::size_t size() const { return size_; }
  const T* data() const { return store_.data(); }
  // Room for n more items at the end, returned for the caller to fill (every one of them).
  T* append(std::size_t n) {
    if (size_ + n > store_.size()) store_.resize(std::max({size_ + n, 2 * store_.size(), std::size_t{16}}));
    T* p = store_.data() + size_;
    size_ += n;
    return p;
  }

 private:
  std::vector<T> store_;  // its size is the capacity; items [0, size_) are the bin's
  std::size_t size_ = 0;
};

// Per part and per tile, the items (triangle records, their planes) of the triangles that touch
// the tile, stored by value so that a tile reads its own lists front to back.
template <typename T>
class TileBins {
 public:
  // Empties every list (keeping their storage) for `parts` parts over `grid`.
  void reset(const TileGrid& grid, std::size_t parts) {
    grid_ = grid;
    parts_ = parts;
    const std::size_t n = parts * static_cast<std::size_t>(grid.count());
    if (bins_.size() < n) bins_.resize(n);
    for (std::size_t i = 0; i < n; ++i) bins_[i].clear();
  }
  const TileGrid& grid() const { return grid_; }
  std::size_t parts() const { return parts_; }

  // Appends items[0 .. n) to every tile that `bounds` (pixels) overlaps; only part `part`'s writer
  // may call it.
  void add(std::size_t part, const ScreenRect& bounds, const T* items, std::size_t n) {
    const ScreenRect r = bounds.intersect(grid_.area);
    if (r.empty()) return;
    // (Offsets within the area, never negative: unsigned, so that the divisions are shifts.)
    constexpr unsigned kSize = kTileSize;
    const int c0 = static_cast<int>(static_cast<unsigned>(r.x0 - grid_.area.x0) / kSize);
    const int c1 = static_cast<int>(static_cast<unsigned>(r.x1 - 1 - grid_.area.x0) / kSize);
    const int r0 = static_cast<int>(static_cast<unsigned>(r.y0 - grid_.area.y0) / kSize);
    const int r1 = static_cast<int>(static_cast<unsigned>(r.y1 - 1 - grid_.area.y0) / kSize);
    BinBuffer<T>* base = bins_.data() + part * static_cast<std::size_t>(grid_.count());
    for (int row = r0; row <= r1; ++row)
      for (int col = c0; col <= c1; ++col) {
        T* out = base[row * grid_.cols + col].append(n);
        for (std::size_t i = 0; i < n; ++i) out[i] = items[i];
      }
  }
  void add(std::size_t part, const ScreenRect& bounds, const T& item) { add(part, bounds, &item, 1); }

  std::span<const T> get(std::size_t part, int tile) const {
    const BinBuffer<T>& b = bins_[part * static_cast<std::size_t>(grid_.count()) + static_cast<std::size_t>(tile)];
    return {b.data(), b.size()};
  }

 private:
  TileGrid grid_;
  std::size_t parts_ = 0;
  std::vector<BinBuffer<T>> bins_;  // part-major
};

}  // namespace softgfx
