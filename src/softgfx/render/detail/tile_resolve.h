// The resolve of a finished tile into the frame: its planar colour buffer into RGBA image rows
// and, for --depth-out, its depth keys into view depths.
// Invariants: only rows [y0, y1) of the tile are written, image row y to frame row y − first_row;
// each pixel of the frame is written by exactly one tile.
#pragma once

#include <vector>

#include <softgfx/image/image.h>
#include <softgfx/render/detail/raster_impl.h>

namespace softgfx::raster_detail {

// Rows [y0, y1) (within rect, the tile) of tt's colour planes into `color`, alpha 1.
void resolve_tile_colors(const TileTarget& tt, const ScreenRect& rect, int y0, int y1, Image& color, int first_row);
// Rows [y0, y1) of `rect` in `color` set to `value` (alpha included): a tile that no triangle
// touches, resolved without its buffers.
void resolve_tile_background(const ScreenRect& rect, int y0, int y1, const Rgba& value, Image& color, int first_row);
// The same rows of the tile's depth keys into `view_z` (row-major, `width` per row) as view z_v.
void resolve_tile_depths(const ZBuffer& depth, int y0, int y1, std::vector<float>& view_z, int width, int first_row,
                         const DepthKey& key);

}  // namespace softgfx::raster_detail
