// RasterRenderer's state, shared by its translation units: the prepared scene (built once), the
// per-frame polygon list and tile bins, and each worker's tile buffers.
// Invariants: a tile is drawn by one worker into its own TileTarget; the bins of a part are
// written by one thread, in polygon order, so a tile sees its triangles in scene order.
#pragma once

#include <cstddef>
#include <cstdint>
#include <memory>
#include <vector>

#include <softgfx/visibility/abuffer.h>
#include <softgfx/visibility/bsp_tree.h>
#include <softgfx/visibility/painters.h>
#include <softgfx/visibility/warnock.h>
#include <softgfx/visibility/weiler_atherton_visibility.h>
#include <softgfx/render/detail/raster_layout.h>
#include <softgfx/raster/geometry_stage.h>
#include <softgfx/render/raster_renderer.h>
#include <softgfx/render/stage_images.h>
#include <softgfx/raster/rasterizer.h>
#include <softgfx/shading/shading.h>
#include <softgfx/raster/shadow_map.h>
#include <softgfx/shading/texture.h>
#include <softgfx/raster/detail/tile_binner.h>
#include <softgfx/util/parallel.h>

namespace softgfx {
namespace raster_detail {

// The fragment programs, chosen per triangle (never per pixel).
enum class Program : std::uint8_t {
  Constant,  // flat, untextured, unshadowed: one colour
  Gouraud,   // interpolated colour
  Terms,     // flat or Gouraud with textures or shadows: interpolated (D, S) per light group
  Phong,     // per-pixel model
};

// A triangle ready for its tiles, copied into each tile bin it touches: the rasterizer's edges,
// the program, and (in the plane bins, in the same order) its plane_count attribute planes.
struct TileRecord {
  RasterEdges edges;
  std::uint16_t material = 0;
  Program program = Program::Constant;
  // Planes in the plane bin after this record's: its attribute planes, then for Constant the face's
  // colour and for Terms and Phong the unit face normal on the shaded side, as one extra plane
  // (c, dx, dy) = (x, y, z).  (Before `model`, in the byte the padding left: 88 bytes a record,
  // not 96, in every bin it is copied to.)
  std::uint8_t plane_count = 0;
  // (A byte of its own, so that `narrow` fits in the padding too.)
  ReflectionModel model : 8 = ReflectionModel::Phong;
  // The edges fit 32-bit lanes in every part of the bounds (detail::narrow_walk): the tiles walk
  // them without rasterize()'s per-tile bound.
  bool narrow = false;
};
static_assert(sizeof(TileRecord) <= sizeof(RasterEdges) + 8, "a tile record: the edges and 8 bytes");

// One worker's tile-local buffers.
struct TileTarget {
  ZBuffer depth;
  std::vector<float> rgb;  // three planes of kTileSize² (+ 8 floats of padding each)
  static constexpr std::size_t kPlane = static_cast<std::size_t>(kTileSize) * kTileSize + 8;
  float* r() { return rgb.data(); }
  float* g() { return rgb.data() + kPlane; }
  float* b() { return rgb.data() + 2 * kPlane; }
  const float* r() const { return rgb.data(); }
  const float* g() const { return rgb.data() + kPlane; }
  const float* b() const { return rgb.data() + 2 * kPlane; }
  std::size_t fragments = 0;
  // The rows of the current tile that reach the frame (RasterOptions::rows): only their pixels
  // are shaded, counted and resolved; the walk itself covers the whole tile, so that every pixel
  // is computed exactly as in the whole frame (the rasterizer steps depth from the tile's top).
  int out_y0 = 0, out_y1 = 0;
  ABufferTile abuffer;     // DrawMode::Layers
  VisibilityStats visibility;
  // One pixel's shadow-map visibilities, one per shadowed light: sized from the scene (Phong
  // carries no per-light attributes, so every light may cast a shadow), never a fixed array.
  std::vector<float> light_visibility;
};

// How a tile decides which fragments it shades: by the depth test (the z-buffer, with the fast
// `less` path), by the id buffer an id-buffer method wrote (Ids), or by the A-buffer's resolved
// layers, adding each visible fragment's colour with its compositing weight (Layers).
enum class DrawMode { Less, Test, Ids, Layers };

// What the Ids and Layers modes read.
struct VisibleSurfaces {
  const std::uint32_t* ids = nullptr;  // the image's id buffer, row-major
  int width = 0;
  const ABufferTile* layers = nullptr;
};

}  // namespace raster_detail

struct RasterRenderer::Impl {
  using Layout = raster_detail::Layout;
  using MeshData = raster_detail::MeshData;
  using TileRecord = raster_detail::TileRecord;
  using TileTarget = raster_detail::TileTarget;
  using DrawMode = raster_detail::DrawMode;
  using VisibleSurfaces = raster_detail::VisibleSurfaces;

  RasterOptions options;
  int width = 0, height = 0;
  int row_begin = 0, row_end = 0;  // options.rows, resolved
  void set_rows(RowRange rows);    // checks and sets them
  Color background;
  ThreadPool pool;
  ViewTransform view;
  std::vector<MeshData> meshes;
  std::vector<GeometryMesh> geometry;
  std::vector<TextureSampler> samplers;  // per material (empty: untextured)
  std::vector<ShadowMap> shadow_maps;
  int shadow_resolution = 0;  // texels per side of every map, after the budget (0: no maps)
  std::vector<int> light_shadow_map;     // per light
  std::unique_ptr<ShadingContext> shading;
  Layout layout;
  std::size_t triangle_total = 0;

  // Per-frame storage, reused.
  ScreenPolygonList list;
  TileBins<TileRecord> record_bins;
  TileBins<ScreenPlane> plane_bins;
  std::vector<std::size_t> part_rasterized;
  std::vector<TileTarget> targets;
  RasterStats stats;

  // Visibility methods other than the z-buffer.
  std::vector<float> opacity;                  // per material: 1 − transmit (A-buffer)
  TileBins<std::uint32_t> id_bins;             // beside record_bins: each record's polygon id
  std::vector<std::uint32_t> poly_base;        // per part: the id of its first polygon
  std::vector<std::uint32_t> ids;              // the id buffer (painter's, BSP, scan-line, Warnock)
  VisibilityInput vis_input;
  std::vector<VisiblePiece> pieces;            // Weiler–Atherton: the visible pieces, back to front
  // BSP: the tree of the world-space triangles (built once) and the map from a source triangle
  // to its polygon in this frame's list.
  BspTree bsp;
  std::vector<std::uint32_t> source_base;      // per mesh: its first triangle's source index
  std::vector<std::uint32_t> source_polygon;   // per source triangle: its polygon id this frame
  std::vector<std::uint32_t> bsp_order;

  // What a stage picture (stage_images.h) asks the next frame to keep beside its image: off in
  // every ordinary frame, so that they cost nothing there.  Per-pixel buffers cover the frame.
  struct StageCapture {
    bool abuffer_counts = false;             // per pixel: the A-buffer list's length
    bool bsp_fragments = false;              // per pixel: the BSP fragment painted there last
    bool painter = false, warnock = false;   // the painter's order, Warnock's windows
    std::vector<std::uint32_t> counts, fragments;
    PainterTrace painter_trace;
    std::vector<WarnockWindow> windows;
  } capture;

  Impl(const Scene& scene, const RasterOptions& opt);
  bool plain(std::uint32_t material) const { return samplers[material].empty() && shading->groups() == 1; }
  // raster_setup.cpp: fan triangulation, set-up, program choice and binning of one part.
  void setup_part(std::size_t part, const ScreenRect& band);
  void draw_tile(int tile, int worker, RasterFrame& frame);
  // fragment_programs.cpp: the four programs over the tile's bins, under draw mode D.
  template <DrawMode D>
  void draw_triangles(const ScreenRect& rect, int tile, TileTarget& tt, const VisibleSurfaces& vs);
  // abuffer_pass.cpp: the A-buffer's fragment lists of a tile, resolved into layers, and the
  // background scaled by what they leave of it.
  void collect_fragments(const ScreenRect& rect, int tile, TileTarget& tt);
  void prepare_bsp();
  void run_visibility();
  void render(RasterFrame& frame);
  // stage_images.cpp: the picture of one stage after a frame.
  StageImage render_stage(RasterStage stage, StageFormat format);
  template <typename Fn>
  void replay_zbuffer(Fn&& fn) const;
};

}  // namespace softgfx
