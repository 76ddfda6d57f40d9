// RasterRenderer: the scene prepared once (materials, attribute layout, shadow maps, BSP tree) and
// the frame loop (geometry stage, visibility pass, bands of tiles drawn in parallel).  Invariant:
// the image does not depend on the thread count, the band height or the row range.
#include <softgfx/render/raster_renderer.h>

#include <algorithm>
#include <bit>
#include <chrono>
#include <cmath>
#include <cstdint>

#include <softgfx/math/angle.h>
#include <softgfx/math/camera.h>
#include <softgfx/raster/detail/tile_binner.h>
#include <softgfx/raster/geometry_stage.h>
#include <softgfx/raster/rasterizer.h>
#include <softgfx/raster/shadow_map.h>
#include <softgfx/raster/detail/rasterize.h>
#include <softgfx/render/detail/draw_share.h>
#include <softgfx/render/detail/raster_impl.h>
#include <softgfx/render/detail/tile_resolve.h>
#include <softgfx/scene/scene.h>
#include <softgfx/scene/tessellate.h>
#include <softgfx/shading/materials.h>
#include <softgfx/shading/shading.h>
#include <softgfx/shading/texture.h>
#include <softgfx/util/error.h>
#include <softgfx/util/parallel.h>
#include <softgfx/util/stopwatch.h>
#include <softgfx/visibility/abuffer.h>
#include <softgfx/visibility/bsp_tree.h>
#include <softgfx/visibility/painters.h>
#include <softgfx/visibility/scanline_visibility.h>
#include <softgfx/visibility/warnock.h>
#include <softgfx/visibility/weiler_atherton_visibility.h>

namespace softgfx {

RasterRenderer::Impl::Impl(const Scene& scene_in, const RasterOptions& opt) : options(opt), pool(opt.threads) {
  width = opt.width > 0 ? opt.width : scene_in.image.width;
  height = opt.height > 0 ? opt.height : scene_in.image.height;
  Image::check_size(width, height);
  if (opt.shadow_resolution < 1 || opt.shadow_resolution > Image::kMaxSide)
    fail("shadow resolution " + std::to_string(opt.shadow_resolution) + " is out of range (1..16384)");
  if (!(opt.shadow_bias >= 0) || !std::isfinite(opt.shadow_bias)) fail("shadow bias must be a finite number ≥ 0");
  if (opt.band_height < 0) fail("band height must be ≥ 0");
  set_rows(opt.rows);
  if (!(opt.hybrid_crease_deg >= 0 && opt.hybrid_crease_deg <= 180)) fail("hybrid crease angle must lie in [0, 180] degrees");
  background = scene_in.image.background;

  // (camera_for fits near, far and an orthographic window where the scene left them out.)
  const Scene* scene = &scene_in;
  view = opt.camera ? view_transform(*opt.camera, width, height) : view_transform(camera_for(scene_in, width, height), width, height);

  if (opt.shares < 1 || opt.share < 0 || opt.share >= opt.shares)
    fail_field("share", std::to_string(opt.share) + " of " + std::to_string(opt.shares) + " is not a share (0 … shares − 1)");
  if (opt.shares > 1 && opt.visibility != Visibility::ZBuffer)
    fail_field_value("visibility", to_string(opt.visibility), "a share of the triangles needs the z-buffer");
  // Sort-last: only the share is prepared, unless its shadow maps can only come from the whole scene.
  const bool share_only = opt.shares > 1 && (!opt.shadows || scene->lights.empty() || opt.merge_shadow_keys);
  if (share_only)
    meshes = raster_detail::prepare_mesh_share(*scene, options, pool, opt.share, opt.shares, triangle_total);
  else
    meshes = raster_detail::prepare_meshes(*scene, options, pool);
  geometry.clear();
  for (const MeshData& md : meshes) {
    geometry.push_back({md.positions, md.triangles, culls_back_faces(options.cull, md.closed)});
    if (!share_only) triangle_total += md.triangles.size();
  }

  // The materials by the one rule every renderer follows (shading/materials.h); a mesh's material
  // is its object's or one of its parts', checked again here.
  samplers = prepare_materials<float>(*scene).textures;
  for (const MeshData& md : meshes)
    if (md.material >= scene->materials.size()) fail(kMaterialIndexOutOfRange);
  if (scene->materials.size() > 65535) fail("too many materials for the raster renderer (at most 65535)");

  // The vertex attributes the shading mode needs, for G light groups (1 + the shadowed lights).
  bool any_texture = false;
  for (const TextureSampler& s : samplers) any_texture |= !s.empty();
  bool two_sided = false;
  for (const GeometryMesh& g : geometry) two_sided |= !g.cull_back_faces;
  bool uv_tangents = false;
  for (const MeshData& md : meshes) uv_tangents |= !md.tangents.empty();
  const raster_detail::LayoutNeeds needs{opt.shading, any_texture, two_sided, uv_tangents};
  // Every light casts shadows, as far as the interpolated attributes allow (Gouraud carries two
  // colours per shadowed light): beyond that the remaining lights light without shadows.
  int shadowed = opt.shadows && !meshes.empty() ? static_cast<int>(scene->lights.size()) : 0;
  while (shadowed > 0 && !raster_detail::layout_fits(needs, 1 + shadowed)) --shadowed;
  layout = raster_detail::attribute_layout(needs, 1 + shadowed);

  light_shadow_map.assign(scene->lights.size(), -1);
  if (shadowed > 0) {
    const MeshBounds bounds = world_bounds(*scene);
    // One resolution for every map, within the image's needs and the shadow-map budget
    // (shadow_map.h): a thousand lights do not get a thousand 2048² cubes.
    std::size_t faces = 0;
    for (std::size_t l = 0; l < static_cast<std::size_t>(shadowed); ++l)
      faces += static_cast<std::size_t>(shadow_face_count(scene->lights[l]));
    shadow_resolution = budget_shadow_resolution(opt.shadow_resolution, width, height, faces);
    shadow_maps.reserve(static_cast<std::size_t>(shadowed));
    for (std::size_t l = 0; l < static_cast<std::size_t>(shadowed); ++l) {
      light_shadow_map[l] = static_cast<int>(shadow_maps.size());
      shadow_maps.emplace_back(scene->lights[l], bounds, shadow_resolution, opt.shadow_bias);
    }
  }
  shading = std::make_unique<ShadingContext>(*scene, view, light_shadow_map);
  // Shadow maps depend on the scene and its lights only, not on the camera: rendered once, here.
  for (ShadowMap& sm : shadow_maps) {
    sm.render(geometry, pool);
    // A share's maps hold its own occluders: merged with the other shares' into the whole scene's.
    if (share_only)
      for (ShadowFace& f : sm.faces())
        opt.merge_shadow_keys(std::span<float>(f.depth.at(0, 0), static_cast<std::size_t>(f.depth.rect().width()) *
                                                                     static_cast<std::size_t>(f.depth.rect().height())));
  }
  // Sort-last from the whole scene: only the share is drawn (and kept), once the shadow maps have
  // seen every occluder.
  if (opt.shares > 1 && !share_only) {
    const auto bound = [&](int s) { return triangle_total * static_cast<std::size_t>(s) / static_cast<std::size_t>(opt.shares); };
    raster_detail::keep_triangle_share(meshes, bound(opt.share), bound(opt.share + 1));
    for (std::size_t m = 0; m < meshes.size(); ++m)
      geometry[m] = {meshes[m].positions, meshes[m].triangles, geometry[m].cull_back_faces};
  }

  targets.resize(static_cast<std::size_t>(pool.size()));
  for (TileTarget& t : targets) {
    t.rgb.assign(3 * TileTarget::kPlane, 0.0f);
    t.light_visibility.assign(static_cast<std::size_t>(std::max(shading->groups() - 1, 1)), 0.0f);
  }

  if (opt.visibility != Visibility::ZBuffer) {
    const char* method = to_string(opt.visibility);
    if (opt.depth_in || opt.color_in) fail_field_value("visibility", method, "depth_in and color_in need the z-buffer");
    if (opt.depth_test != DepthTest::Less) fail_field_value("visibility", method, "depth_test needs the z-buffer");
  }
  if (opt.abuffer_max_fragments < 1 || opt.abuffer_max_fragments > 65535)
    fail("A-buffer fragments per pixel must lie in 1..65535");
  opacity.resize(scene->materials.size());
  for (std::size_t m = 0; m < scene->materials.size(); ++m)
    opacity[m] = static_cast<float>(std::clamp(1.0 - scene->materials[m].transmit, 0.0, 1.0));
  if (opt.visibility == Visibility::Bsp) prepare_bsp();
}

// The BSP tree is built once, from the world-space triangles (before any view transform).
void RasterRenderer::Impl::prepare_bsp() {
  source_base.assign(meshes.size() + 1, 0);
  std::size_t sources = 0;
  for (std::size_t m = 0; m < meshes.size(); ++m) {
    source_base[m] = static_cast<std::uint32_t>(sources);
    sources += meshes[m].triangles.size();
  }
  source_base[meshes.size()] = static_cast<std::uint32_t>(sources);
  if (sources >= 0xffffffffu) fail("bsp: too many triangles");
  std::vector<std::pair<std::uint32_t, std::uint32_t>> at(sources);  // source → (mesh, triangle)
  for (std::size_t m = 0; m < meshes.size(); ++m)
    for (std::size_t t = 0; t < meshes[m].triangles.size(); ++t)
      at[source_base[m] + t] = {static_cast<std::uint32_t>(m), static_cast<std::uint32_t>(t)};
  bsp.build(sources, [&](std::size_t i) {
    const MeshData& md = meshes[at[i].first];
    const auto& tri = md.triangles[at[i].second];
    return std::array<Vec3, 3>{to_double(md.positions[tri[0]]), to_double(md.positions[tri[1]]), to_double(md.positions[tri[2]])};
  });
}

// The id-buffer methods: the visible polygon of every pixel, before the tiles shade them.
void RasterRenderer::Impl::run_visibility() {
  VisibilityStats& v = stats.visibility;
  switch (options.visibility) {
    case Visibility::Painter:
      gather_visibility_input(list, width, height, vis_input);
      painters_visibility(vis_input, ids, v, {}, capture.painter ? &capture.painter_trace : nullptr);
      break;
    case Visibility::ScanLine:
      gather_visibility_input(list, width, height, vis_input);
      scanline_visibility(vis_input, ids, v);
      break;
    case Visibility::Warnock:
      gather_visibility_input(list, width, height, vis_input);
      warnock_visibility(vis_input, ids, v, capture.warnock ? &capture.windows : nullptr);
      break;
    case Visibility::WeilerAtherton:
      gather_visibility_input(list, width, height, vis_input);
      weiler_atherton_visibility(vis_input, ids, v, &pieces);
      break;
    case Visibility::Bsp: {
      // The polygon of each source triangle this frame (none where culled or outside the view).
      source_polygon.assign(source_base.back(), kNoPolygon);
      for (std::size_t p = 0; p < list.parts.size(); ++p)
        for (std::size_t i = 0; i < list.parts[p].polygons.size(); ++i) {
          const ScreenPolygon& poly = list.parts[p].polygons[i];
          source_polygon[source_base[poly.mesh] + poly.triangle] = poly_base[p] + static_cast<std::uint32_t>(i);
        }
      // The polygons' fan triangles, so that a fragment covers exactly the pixels its polygon
      // covers under the z-buffer (its own rounded outline would not).
      gather_visibility_input(list, width, height, vis_input);
      std::vector<std::uint32_t> first_triangle(vis_input.polygon_count() + 1, 0);
      for (std::uint32_t o : vis_input.owner) ++first_triangle[o + 1];
      for (std::size_t i = 0; i + 1 < first_triangle.size(); ++i) first_triangle[i + 1] += first_triangle[i];
      // Pixel centre → world-space ray (through the near and far planes), to tell which fragment
      // of a split polygon a pixel belongs to.
      // M·(x_ndc, y_ndc, z_ndc, 1) = x_ndc·M₀ + y_ndc·M₁ + z_ndc·M₂ + M₃, the columns of M.
      const Mat4 clip_to_world = inverse(view.view_to_clip * view.world_to_view);
      Vec4 column[4];
      for (std::size_t c = 0; c < 4; ++c)
        column[c] = {clip_to_world.m[0][c], clip_to_world.m[1][c], clip_to_world.m[2][c], clip_to_world.m[3][c]};
      // (Only the frame's rows are painted: coverage is exact, so they get the whole image's ids.)
      const ScreenRect viewport{0, row_begin, width, row_end};
      const std::size_t stride = static_cast<std::size_t>(width);
      // Back to front for this eye: each fragment painted under its polygon's id.
      bsp.back_to_front(view.eye, view.perspective, view.direction, bsp_order);
      ids.assign(stride * static_cast<std::size_t>(height), kNoPolygon);
      if (capture.bsp_fragments) capture.fragments.assign(ids.size(), kNoPolygon);
      for (std::uint32_t f : bsp_order) {
        const std::uint32_t id = source_polygon[bsp.fragments()[f].source];
        if (id == kNoPolygon) continue;
        const bool whole = bsp.cuts(f).empty();
        auto inside = [&](int x, int y) {
          if (whole) return true;
          const double nx = 2.0 * (x + 0.5) / width - 1, ny = 1 - 2.0 * (y + 0.5) / height;
          const Vec4 ha = column[0] * nx + column[1] * ny + column[3], hb = ha + column[2];
          const Vec3 a = Vec3{ha.x, ha.y, ha.z} * (1 / ha.w), b = Vec3{hb.x, hb.y, hb.z} * (1 / hb.w);
          return bsp.line_meets_fragment(f, a, b);
        };
        for (std::uint32_t k = first_triangle[id]; k < first_triangle[id + 1]; ++k)
          rasterize(vis_input.triangles[k], viewport, [&](int x, int y, unsigned mask, simd::F8) {
            std::uint32_t* row = ids.data() + static_cast<std::size_t>(y) * stride;
            for (unsigned m = mask; m; m &= m - 1) {
              const int px = x + std::countr_zero(m);
              if (inside(px, y)) {
                row[px] = id;
                if (capture.bsp_fragments) capture.fragments[static_cast<std::size_t>(y) * stride + static_cast<std::size_t>(px)] = f;
              }
            }
          });
      }
      v.polygons = source_base.back();
      v.pieces = bsp.drawn_fragments().size();
      v.splits = bsp.splits();
      v.nodes = bsp.nodes().size();
      v.depth = bsp.depth();
      break;
    }
    default: break;
  }
}

void RasterRenderer::Impl::draw_tile(int tile, int worker, RasterFrame& frame) {
  TileTarget& tt = targets[static_cast<std::size_t>(worker)];
  const ScreenRect rect = record_bins.grid().tile(tile);
  tt.out_y0 = std::max(rect.y0, row_begin);
  tt.out_y1 = std::min(rect.y1, row_end);
  // A tile of the z-buffer's frame that no triangle touches is the background: written straight
  // into the image, the values the buffers would hold (nothing is read in, no depth kept).
  if (options.visibility == Visibility::ZBuffer && !options.depth_in && !options.color_in && !options.keep_depth &&
      !options.keep_depth_keys) {
    bool empty = true;
    for (std::size_t p = 0; p < record_bins.parts() && empty; ++p) empty = record_bins.get(p, tile).empty();
    if (empty) {
      const Rgba value{static_cast<float>(background.r), static_cast<float>(background.g), static_cast<float>(background.b), 1.0f};
      raster_detail::resolve_tile_background(rect, tt.out_y0, tt.out_y1, value, frame.color, row_begin);
      return;
    }
  }
  const std::size_t stride = static_cast<std::size_t>(rect.width());
  const std::size_t count = stride * static_cast<std::size_t>(rect.height());
  tt.depth.reset(rect);
  const DepthKey key = view.depth_key();
  if (options.depth_in) load_view_depths(tt.depth, *options.depth_in, width, key);
  // The colour buffer starts as the background (or the earlier image).
  if (options.color_in) {
    for (int y = rect.y0; y < rect.y1; ++y) {
      const std::size_t o = static_cast<std::size_t>(y - rect.y0) * stride;
      const Rgba* src = options.color_in->row(y) + rect.x0;
      for (std::size_t i = 0; i < stride; ++i) tt.r()[o + i] = src[i].r, tt.g()[o + i] = src[i].g, tt.b()[o + i] = src[i].b;
    }
  } else {
    std::fill_n(tt.r(), count, static_cast<float>(background.r));
    std::fill_n(tt.g(), count, static_cast<float>(background.g));
    std::fill_n(tt.b(), count, static_cast<float>(background.b));
  }
  VisibleSurfaces vs{ids.data(), width, &tt.abuffer};
  switch (options.visibility) {
    case Visibility::ZBuffer:
      if (options.depth_test == DepthTest::Less)
        draw_triangles<DrawMode::Less>(rect, tile, tt, vs);
      else
        draw_triangles<DrawMode::Test>(rect, tile, tt, vs);
      break;
    case Visibility::ABuffer:
      collect_fragments(rect, tile, tt);
      draw_triangles<DrawMode::Layers>(rect, tile, tt, vs);
      break;
    default: draw_triangles<DrawMode::Ids>(rect, tile, tt, vs); break;
  }
  // Resolve the tile into the image (and the view depths).
  raster_detail::resolve_tile_colors(tt, rect, tt.out_y0, tt.out_y1, frame.color, row_begin);
  if (options.keep_depth)
    raster_detail::resolve_tile_depths(tt.depth, tt.out_y0, tt.out_y1, frame.depth, width, row_begin, key);
  if (options.keep_depth_keys)
    for (int y = tt.out_y0; y < tt.out_y1; ++y)
      std::copy_n(tt.depth.at(rect.x0, y), rect.width(),
                  frame.depth_keys.data() + static_cast<std::size_t>(y - row_begin) * static_cast<std::size_t>(width) + rect.x0);
}

void RasterRenderer::Impl::render(RasterFrame& frame) {
  const std::size_t pixels = static_cast<std::size_t>(width) * static_cast<std::size_t>(height);
  if (options.depth_in && options.depth_in->size() != pixels)
    fail_field("depth_in", "the depth image does not have the output's size " + std::to_string(width) + "x" + std::to_string(height));
  if (options.color_in && (options.color_in->width() != width || options.color_in->height() != height))
    fail("the input image does not have the output's size " + std::to_string(width) + "x" + std::to_string(height));
  const int rows = row_end - row_begin;
  if (frame.color.width() != width || frame.color.height() != rows) frame.color = Image(width, rows);
  if (options.keep_depth)
    frame.depth.resize(static_cast<std::size_t>(width) * static_cast<std::size_t>(rows));
  else
    frame.depth.clear();
  if (options.keep_depth_keys)
    frame.depth_keys.resize(static_cast<std::size_t>(width) * static_cast<std::size_t>(rows));
  else
    frame.depth_keys.clear();

  stats = {};
  for (const ShadowMap& sm : shadow_maps) stats.shadow_maps += sm.faces().size();
  stats.shadow_resolution = shadow_resolution;

  // Geometry stage: the screen-space polygon list.
  GeometryOptions gopt;
  gopt.attribute_count = layout.count;
  VertexProgram vp;
  if (layout.count > 0)
    vp = [this](std::size_t mesh, std::size_t first, std::size_t count, float* out) {
      raster_detail::vertex_attributes(meshes[mesh], layout, layout.back > 0 && !geometry[mesh].cull_back_faces, *shading,
                                       first, count, out);
    };
  auto ms = [](SteadyClock::time_point a, SteadyClock::time_point b) { return std::chrono::duration<double, std::milli>(b - a).count(); };
  const SteadyClock::time_point t0 = SteadyClock::now();
  run_geometry_stage(geometry, view, gopt, vp, pool, list);
  stats.geometry_ms = ms(t0, SteadyClock::now());

  const std::size_t parts = list.parts.size();
  part_rasterized.assign(parts, 0);
  for (TileTarget& t : targets) t.fragments = 0, t.visibility = {};

  // Polygon ids (parts in order) and, for the id-buffer methods, the visibility pass.
  poly_base.assign(parts + 1, 0);
  for (std::size_t p = 0; p < parts; ++p)
    poly_base[p + 1] = poly_base[p] + static_cast<std::uint32_t>(list.parts[p].polygons.size());
  if (options.visibility != Visibility::ZBuffer && options.visibility != Visibility::ABuffer) {
    const SteadyClock::time_point tv = SteadyClock::now();
    run_visibility();
    stats.visibility_ms = ms(tv, SteadyClock::now());
  }

  // Bands of whole tile rows (the whole image when band_height is 0) over the tile rows that the
  // frame's rows reach; a triangle is binned when it reaches the band's part of those rows.
  const int band = options.band_height > 0 ? ((options.band_height + kTileSize - 1) / kTileSize) * kTileSize : height;
  const int tiles_y0 = row_begin / kTileSize * kTileSize;
  const int tiles_y1 = std::min(height, (row_end + kTileSize - 1) / kTileSize * kTileSize);
  int bands = 0;
  for (int y0 = tiles_y0; y0 < tiles_y1; y0 += band, ++bands) {
    const ScreenRect band_rect{0, y0, width, std::min(tiles_y1, y0 + band)};
    const ScreenRect band_rows = band_rect.intersect(ScreenRect{0, row_begin, width, row_end});
    record_bins.reset(TileGrid(band_rect), parts);
    plane_bins.reset(TileGrid(band_rect), parts);
    if (options.visibility != Visibility::ZBuffer) id_bins.reset(TileGrid(band_rect), parts);
    const SteadyClock::time_point t1 = SteadyClock::now();
    pool.parallel_for(parts, [&](std::size_t p, int) { setup_part(p, band_rows); });
    const SteadyClock::time_point t2 = SteadyClock::now();
    pool.parallel_for(static_cast<std::size_t>(record_bins.grid().count()),
                      [&](std::size_t tile, int worker) { draw_tile(static_cast<int>(tile), worker, frame); });
    stats.binning_ms += ms(t1, t2);
    stats.tiles_ms += ms(t2, SteadyClock::now());
    stats.tiles += record_bins.grid().count();
  }

  const GeometryStats g = list.stats();
  stats.triangles = g.triangles;
  stats.culled = g.culled;
  stats.outside = g.outside;
  stats.clipped = g.clipped;
  stats.polygons = g.polygons;
  for (std::size_t r : part_rasterized) stats.rasterized += r;
  for (const TileTarget& t : targets) stats.fragments += t.fragments;
  if (options.visibility == Visibility::ABuffer) {
    VisibilityStats& v = stats.visibility;
    v.polygons = g.polygons;
    for (const TileTarget& t : targets) {
      v.fragments += t.visibility.fragments;
      v.max_fragments = std::max(v.max_fragments, t.visibility.max_fragments);
      v.dropped += t.visibility.dropped;
      v.translucent += t.visibility.translucent;
    }
  }
  stats.bands = bands;
  stats.threads = pool.size();
}

RasterRenderer::RasterRenderer(const Scene& scene, const RasterOptions& options)
    : impl_(std::make_unique<Impl>(scene, options)) {}
RasterRenderer::~RasterRenderer() = default;
RasterRenderer::RasterRenderer(RasterRenderer&&) noexcept = default;
RasterRenderer& RasterRenderer::operator=(RasterRenderer&&) noexcept = default;

// Rows [begin, end) of the image for the next frames (RasterOptions::rows).
void RasterRenderer::Impl::set_rows(RowRange rows) {
  row_begin = rows.begin;
  row_end = rows.last(height);
  if (row_begin < 0 || rows.end < 0 || row_end > height || row_begin >= row_end) {
    // (Appended piece by piece: GCC 12 warns, wrongly, about "[" + std::to_string(…).)
    std::string detail = "[";
    detail += std::to_string(rows.begin);
    detail += ", ";
    detail += std::to_string(rows.end);
    detail += ") is not a range of the image's ";
    detail += std::to_string(height);
    detail += " rows (0 ≤ begin < end ≤ ";
    detail += std::to_string(height);
    detail += "; end 0: to the bottom)";
    fail_field("rows", detail);
  }
  options.rows = rows;
}

void RasterRenderer::render(RasterFrame& frame) { impl_->render(frame); }
void RasterRenderer::render_rows(RasterFrame& frame, RowRange rows) {
  impl_->set_rows(rows);
  impl_->render(frame);
}
RasterFrame RasterRenderer::render() {
  RasterFrame f;
  impl_->render(f);
  return f;
}
const RasterStats& RasterRenderer::stats() const { return impl_->stats; }
const VisibilityInput& RasterRenderer::visibility_input() const { return impl_->vis_input; }
const std::vector<VisiblePiece>& RasterRenderer::visible_pieces() const { return impl_->pieces; }
bool RasterRenderer::perspective() const { return impl_->view.perspective; }
std::size_t RasterRenderer::triangle_count() const { return impl_->triangle_total; }
std::size_t RasterRenderer::geometry_bytes() const { return raster_detail::mesh_bytes(impl_->meshes); }
int RasterRenderer::width() const { return impl_->width; }
int RasterRenderer::height() const { return impl_->height; }

RasterFrame render_raster(const Scene& scene, const RasterOptions& options) {
  return RasterRenderer(scene, options).render();
}

}  // namespace softgfx
