// Rendering one image with K ranks, by the two classical sorts (Molnar et al. 1994):
// sort-first, where ranks render image tiles (bands of rows) handed out dynamically by rank 0
// (work_farm.h) for every method, and sort-last, where each rank draws its share of the scene's
// triangles into colour and z-buffer and the frames are depth-composited (depth_composite.h).
// Animation frames are dealt the same way as tiles (frames.h).
// Invariants: rank 0's image and view depths are bit for bit those of render_scene with the same
// options in one process, for any K ≥ 1 (rows render alone exactly as in the whole image; a
// share's pixels composite by the z-buffer's own key with ties to the earlier share).
#pragma once

#include <cstdint>
#include <vector>

#include <softgfx/distribute/communicator.h>
#include <softgfx/pipeline/render_scene.h>
#include <softgfx/util/enum_names.h>

namespace softgfx::distribute {

enum class DistributeMode { Tiles, Depth, Frames };
inline constexpr EnumName<DistributeMode> kDistributeModeNames[] = {
    {DistributeMode::Tiles, "tiles"}, {DistributeMode::Depth, "depth"}, {DistributeMode::Frames, "frames"}};

// What one rank did (gathered at rank 0).
struct RankFigures {
  int rank = 0;
  int items = 0;                  // tiles or frames it rendered (depth: 1)
  double build_ms = 0;            // its preparation
  double render_ms = 0;           // its rendering
  double composite_ms = 0;        // depth: its part of the compositing
  double composite_wait_ms = 0;   // depth: of which in sends and receives (CompositeStats::wait_ms)
  std::uint64_t bytes_sent = 0;   // every message it sent
  std::uint64_t pixels_sent = 0;  // depth: in the swap rounds and the fold
  std::uint64_t triangles = 0;    // depth: of its share
  std::uint64_t geometry_bytes = 0;  // depth: the world-space geometry it keeps for drawing
  std::uint64_t peak_rss_bytes = 0;  // depth: its process's peak resident memory, compositing included
  std::uint64_t triangles_loaded = 0;  // depth: of the mesh files' faces it holds (mesh_triangles_held)
};

struct DistributedResult {
  RenderResult result;             // rank 0: the image (and depths); elsewhere empty
  double composite_ms = 0;         // rank 0: depth compositing, or waiting for the last tiles
  std::vector<RankFigures> ranks;  // rank 0: every rank's, in rank order
};

// Checks that `mode` can render with `options` (Tiles: any method, no repeat; Depth: raster with
// the z-buffer and the less test, without depth_in / color_in) — an Error naming the option.
void check_distribute_options(DistributeMode mode, const RenderOptions& options);

// Rows per tile for an image `height` high and K ranks: about four tiles per rank, at most 64
// rows (the raster tile), at least 1.
int tile_rows_for(int height, int ranks);

// Every rank calls it with the same scene and options (Tiles or Depth).
DistributedResult render_distributed(Communicator& comm, const Scene& scene, const RenderOptions& options,
                                     DistributeMode mode);

}  // namespace softgfx::distribute
