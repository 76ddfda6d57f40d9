// Many opaque Bresenham lines drawn band by band: the canvas is cut into bands of rows small
// enough to stay in cache, and each band draws, in the order they were added, the part of every
// queued line that falls in it (the line's analytic clip to the band, lines.h).  Invariant: the
// canvas ends exactly as after draw_bresenham_line on each line in turn (bands are disjoint, so
// every pixel still sees the lines in their order and keeps the last one's colour); only the
// memory order of the writes changes, so a steep line no longer walks the whole canvas height,
// one row (and cache line) per pixel, between two lines' worth of other work.
#pragma once

#include <cstddef>
#include <vector>

#include <softgfx/raster2d/canvas.h>
#include <softgfx/raster2d/pixel.h>

namespace softgfx {

class LineBatch {
 public:
  // Queues the line p0–p1 (both ends drawn) in `color`, written as is (no blending).  The ends
  // must lie within ±kMaxLineCoordinate (lines.h): an Error here otherwise, never in flush().
  void add(Pixel p0, Pixel p1, Rgba8 color);
  bool empty() const { return items_.empty(); }
  std::size_t size() const { return items_.size(); }

  // Draws the queued lines onto `canvas`, limited to its scissor rectangle (which it leaves as it
  // was), as draw_bresenham_line would one after the other, and empties the batch.  Bands of
  // `rows_per_band` rows (0: band_rows(canvas.width())).
  void flush(Canvas& canvas, int rows_per_band = 0);
  // The rows per band for a canvas `width` pixels wide: about 256 KiB of pixels, at least 8 rows.
  static int band_rows(int width);

 private:
  struct Item {
    Pixel p0, p1;
    Rgba8 color;
    int ymin, ymax;  // the line's rows, for the band test (within ±kMaxLineCoordinate: int)
  };
  std::vector<Item> items_;
};

}  // namespace softgfx
