// LineBatch (see line_batch.h): the bands reuse draw_bresenham_line's analytic clipping with the
// band as the scissor rectangle, which restarts the walk inside it with the decision variable the
// whole line has there, so each band gets exactly the whole line's pixels that lie in it.
#include <softgfx/raster2d/line_batch.h>

#include <algorithm>

#include <softgfx/raster2d/lines.h>

namespace softgfx {

void LineBatch::add(Pixel p0, Pixel p1, Rgba8 color) {
  // The line routines' range check (and Error), made now: an empty rectangle clips nothing else.
  (void)clip_bresenham_steps(p0, p1, LatticeRect{});
  const auto [lo, hi] = std::minmax(p0.y, p1.y);
  items_.push_back({p0, p1, color, static_cast<int>(lo), static_cast<int>(hi)});
}

int LineBatch::band_rows(int width) {
  constexpr long long kBandBytes = 256 * 1024;
  return static_cast<int>(std::max(8LL, kBandBytes / (4LL * std::max(width, 1))));
}

void LineBatch::flush(Canvas& canvas, int rows_per_band) {
  const LatticeRect clip = canvas.scissor();
  if (items_.empty() || clip.empty()) {
    items_.clear();
    return;
  }
  int ymin = items_.front().ymin, ymax = items_.front().ymax;
  for (const Item& it : items_) {
    ymin = std::min(ymin, it.ymin);
    ymax = std::max(ymax, it.ymax);
  }
  ymin = std::max(ymin, clip.ymin);
  ymax = std::min(ymax, clip.ymax);
  const int rows = rows_per_band > 0 ? rows_per_band : band_rows(canvas.width());
  if (ymin > ymax) {  // every line misses the scissor's rows
    items_.clear();
    return;
  }
  if (items_.size() == 1 || ymax - ymin < rows) {  // one line or one band: nothing to reorder
    for (const Item& it : items_) draw_bresenham_line(canvas, it.p0, it.p1, it.color, ClipMode::Analytic);
  } else {
    for (int y0 = ymin; y0 <= ymax; y0 += rows) {
      const int y1 = std::min(ymax, y0 + (rows - 1));
      canvas.set_scissor({clip.xmin, y0, clip.xmax, y1});
      for (const Item& it : items_)
        if (it.ymax >= y0 && it.ymin <= y1) draw_bresenham_line(canvas, it.p0, it.p1, it.color, ClipMode::Analytic);
    }
    canvas.set_scissor(clip);
  }
  items_.clear();
}

}  // namespace softgfx
