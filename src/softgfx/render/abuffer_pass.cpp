// The A-buffer's first pass over a tile (abuffer.h): the per-pixel fragment lists of the
// triangles binned to it, sorted and weighted, and the background's share T · background.
// Invariants: a fragment is a pixel centre the rasterizer covers, with its own depth key; the
// second pass (fragment_programs.cpp, DrawMode::Layers) adds each layer's colour by its weight.
#include <softgfx/raster/detail/rasterize.h>
#include <softgfx/render/detail/raster_impl.h>

#include <algorithm>
#include <bit>

namespace softgfx {

// The A-buffer's first pass over a tile: every covered pixel centre of every triangle binned to
// the tile becomes a fragment of its pixel's list (the rasterizer's own depth key, the
// material's opacity), then the lists are sorted and the compositing weights computed, and the
// tile's colour (the background, already there) is scaled by what the layers leave of it.
void RasterRenderer::Impl::collect_fragments(const ScreenRect& rect, int tile, TileTarget& tt) {
  ABufferTile& ab = tt.abuffer;
  ab.reset(rect, options.abuffer_max_fragments);
  for (std::size_t p = 0; p < record_bins.parts(); ++p) {
    const std::span<const TileRecord> records = record_bins.get(p, tile);
    const std::span<const std::uint32_t> part_ids = id_bins.get(p, tile);
    for (std::size_t i = 0; i < records.size(); ++i) {
      const std::uint32_t id = part_ids[i];
      const float alpha = opacity[records[i].material];
      rasterize(records[i].edges, rect, [&](int x, int y, unsigned mask, simd::F8 z) {
        if (y < tt.out_y0 || y >= tt.out_y1) return;  // a row outside the frame's rows
        float key[8];
        simd::store(key, z);
        for (unsigned m = mask; m; m &= m - 1) {
          const int lane = std::countr_zero(m);
          ab.add(x + lane, y, key[lane], id, alpha);
        }
      });
    }
  }
  ab.resolve();
  // A stage picture's fragment counts (stage_images.h): the frame's rows of this tile.
  if (capture.abuffer_counts)
    for (int y = tt.out_y0; y < tt.out_y1; ++y)
      for (int x = rect.x0; x < rect.x1; ++x)
        capture.counts[static_cast<std::size_t>(y - row_begin) * static_cast<std::size_t>(width) + static_cast<std::size_t>(x)] =
            static_cast<std::uint32_t>(ab.list_length(x, y));
  VisibilityStats& v = tt.visibility;
  v.fragments += ab.fragments();
  v.max_fragments = std::max(v.max_fragments, ab.max_fragments());
  v.dropped += ab.dropped();
  v.translucent += ab.translucent();
  // The background shows through what the layers leave: T · background.
  const std::size_t stride = static_cast<std::size_t>(rect.width());
  for (int y = rect.y0; y < rect.y1; ++y)
    for (int x = rect.x0; x < rect.x1; ++x) {
      const std::size_t o = static_cast<std::size_t>(y - rect.y0) * stride + static_cast<std::size_t>(x - rect.x0);
      const float T = tt.abuffer.transmittance(x, y);
      tt.r()[o] *= T, tt.g()[o] *= T, tt.b()[o] *= T;
    }
}

}  // namespace softgfx
