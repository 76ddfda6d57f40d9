// render_distributed: tiles through the work farm into rank 0's image; depth shares through the
// raster renderer's share option, binary-swap composited; the per-rank figures gathered last.
#include <softgfx/distribute/distributed_render.h>

#include <algorithm>
#include <chrono>

#include <softgfx/distribute/depth_composite.h>
#include <softgfx/distribute/max_allreduce.h>
#include <softgfx/distribute/scene_share.h>
#include <softgfx/distribute/work_farm.h>
#include <softgfx/util/error.h>
#include <softgfx/util/peak_memory.h>
#include <softgfx/util/stopwatch.h>

namespace softgfx::distribute {
namespace {


constexpr int kFiguresTag = 301;

DistributedResult render_tiles(Communicator& comm, const Scene& scene, const RenderOptions& options, RankFigures& me) {
  SceneRowRenderer renderer(scene, options);
  const int width = renderer.width(), height = renderer.height();
  const int rows = tile_rows_for(height, comm.size());
  const int tiles = (height + rows - 1) / rows;
  DistributedResult out;
  Image image;
  std::vector<float> depth;
  if (comm.rank() == 0) {
    image = Image(width, height);
    if (options.keep_depth) depth.assign(static_cast<std::size_t>(width) * static_cast<std::size_t>(height), 0.0f);
  }
  const std::size_t w = static_cast<std::size_t>(width);
  auto work = [&](int tile) {
    std::vector<float> z;
    const Image part = renderer.render({tile * rows, std::min(height, (tile + 1) * rows)}, z);
    BytesWriter b;
    b.put_span(std::span<const Rgba>(part.row(0), w * static_cast<std::size_t>(part.height())));
    b.put_span(std::span<const float>(z));
    return b.take();
  };
  auto sink = [&](int tile, Bytes result) {
    BytesReader r(result);
    const std::vector<Rgba> px = r.get_vector<Rgba>();
    const std::vector<float> z = r.get_vector<float>();
    const int y0 = tile * rows, y1 = std::min(height, (tile + 1) * rows);
    const std::size_t n = w * static_cast<std::size_t>(y1 - y0);
    if (px.size() != n || (options.keep_depth ? z.size() != n : !z.empty()))
      fail("a tile from another rank does not have the tile's size");
    std::copy(px.begin(), px.end(), image.row(y0));
    if (options.keep_depth) std::copy(z.begin(), z.end(), depth.begin() + static_cast<std::ptrdiff_t>(w * static_cast<std::size_t>(y0)));
  };
  const SteadyClock::time_point t0 = SteadyClock::now();
  FarmStats fs;
  run_farm(comm, tiles, work, sink, &fs);
  me.items = fs.items;
  me.render_ms = fs.work_ms;
  me.build_ms = renderer.result().build_ms;
  if (comm.rank() == 0) {
    out.result = renderer.result();
    out.result.color = std::move(image);
    out.result.depth = std::move(depth);
    out.result.render_ms = {ms_since(t0)};
    out.result.median_render_ms = out.result.render_ms[0];
    // The time rank 0 spent not rendering its own tiles: handing out and waiting for the others.
    out.composite_ms = std::max(0.0, out.result.median_render_ms - fs.work_ms);
  }
  return out;
}

DistributedResult render_depth(Communicator& comm, const Scene& scene, const RenderOptions& options, RankFigures& me) {
  RasterOptions ro = render_raster_options(options);
  ro.share = comm.rank();
  ro.shares = comm.size();
  ro.keep_depth_keys = true;
  // Each rank prepares only its share; the shadow maps of the shares merge into the scene's.
  ro.merge_shadow_keys = [&comm](std::span<float> keys) { max_allreduce(comm, keys); };
  const SteadyClock::time_point t0 = SteadyClock::now();
  RasterRenderer renderer(scene, ro);
  me.build_ms = ms_since(t0);
  me.geometry_bytes = renderer.geometry_bytes();
  const std::size_t t = renderer.triangle_count(), k = static_cast<std::size_t>(comm.size()), r = static_cast<std::size_t>(comm.rank());
  me.triangles = t * (r + 1) / k - t * r / k;
  me.triangles_loaded = mesh_triangles_held(scene);
  const SteadyClock::time_point t1 = SteadyClock::now();
  RasterFrame frame = renderer.render();
  me.render_ms = ms_since(t1);
  me.items = 1;

  DepthLayer layer;
  layer.width = frame.width();
  layer.height = frame.height();
  layer.keys = std::move(frame.depth_keys);
  layer.shares.assign(layer.keys.size(), static_cast<std::uint32_t>(comm.rank()));
  layer.color.assign(frame.color.row(0), frame.color.row(0) + layer.pixels());
  layer.view_z = std::move(frame.depth);
  frame = RasterFrame{};
  CompositeStats cs;
  layer = binary_swap_composite(comm, std::move(layer), &cs);
  me.composite_ms = cs.ms;
  me.composite_wait_ms = cs.wait_ms;
  me.pixels_sent = cs.pixels_sent;
  me.peak_rss_bytes = peak_resident_bytes();

  DistributedResult out;
  if (comm.rank() == 0) {
    RenderResult& res = out.result;
    res.method = RenderMethod::Raster;
    res.image_width = layer.width;
    res.image_height = layer.height;
    res.color = Image(layer.width, layer.height);
    std::copy(layer.color.begin(), layer.color.end(), res.color.row(0));
    res.depth = std::move(layer.view_z);
    res.triangles = t;
    res.build_ms = me.build_ms;
    res.render_ms = {me.render_ms};
    res.median_render_ms = me.render_ms;
    res.raster = renderer.stats();
    res.visibility = ro.visibility;
    out.composite_ms = cs.ms;
  }
  return out;
}

}  // namespace

void check_distribute_options(DistributeMode mode, const RenderOptions& options) {
  if (options.repeat != 1) fail_field("repeat", "not with distributed rendering (one frame)");
  if (mode != DistributeMode::Depth) return;
  if (options.method != RenderMethod::Raster) fail_field("method", "depth compositing needs the raster method");
  const RasterOptions& r = options.raster;
  if (r.visibility != Visibility::ZBuffer) fail_field("visibility", "depth compositing needs the z-buffer");
  if (r.depth_test != DepthTest::Less) fail_field("depth_test", "depth compositing needs the less test");
  if (r.depth_in || r.color_in) fail_field("depth_in", "not with depth compositing (the shares start empty)");
}

int tile_rows_for(int height, int ranks) {
  const int tiles = 4 * std::max(ranks, 1);
  return std::clamp((height + tiles - 1) / tiles, 1, 64);
}

DistributedResult render_distributed(Communicator& comm, const Scene& scene, const RenderOptions& options,
                                     DistributeMode mode) {
  check_distribute_options(mode, options);
  if (mode == DistributeMode::Frames) fail("frames are dealt by render_frames (frames.h)");
  const std::uint64_t sent0 = comm.bytes_sent();
  RankFigures me;
  me.rank = comm.rank();
  DistributedResult out = mode == DistributeMode::Tiles ? render_tiles(comm, scene, options, me)
                                                        : render_depth(comm, scene, options, me);
  me.bytes_sent = comm.bytes_sent() - sent0;
  out.ranks = gather_plain(comm, me, kFiguresTag);
  return out;
}

}  // namespace softgfx::distribute
