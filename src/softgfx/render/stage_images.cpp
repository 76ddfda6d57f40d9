// The stage pictures (stage_images.h): one ordinary frame is rendered with the stage's records
// switched on (Impl::capture), then its data is drawn: depths and shadow maps as greys, normals as
// colours, the polygon list as outlines, counts as heat maps, Warnock's windows, the painter's
// order and the BSP tree.  The overdraw and the normals replay the z-buffer: the same fan
// triangles, in the same order, under the same depth test, into one whole-image z-buffer.
#include <softgfx/render/stage_images.h>

#include <algorithm>
#include <bit>
#include <cmath>
#include <limits>

#include <softgfx/color/color_models.h>
#include <softgfx/raster/detail/depth_lanes.h>
#include <softgfx/raster/detail/rasterize.h>
#include <softgfx/raster2d/clip_line.h>
#include <softgfx/raster2d/lines.h>
#include <softgfx/render/detail/raster_impl.h>
#include <softgfx/render/detail/stage_svg.h>
#include <softgfx/util/error.h>
#include <softgfx/util/format.h>

namespace softgfx {

RasterStage parse_raster_stage(const std::string& text, const std::string& what) {
  if (const std::optional<RasterStage> s = find_enum(kRasterStageNames, text)) return *s;
  fail_field(what, "unknown stage '" + text + "' (expected " + enum_choices(kRasterStageNames) + ")");
}

const char* to_string(RasterStage s) { return enum_c_name(kRasterStageNames, s); }

std::optional<Visibility> stage_visibility(RasterStage stage) {
  switch (stage) {
    case RasterStage::Overdraw: return Visibility::ZBuffer;
    case RasterStage::Warnock: return Visibility::Warnock;
    case RasterStage::Painter: return Visibility::Painter;
    case RasterStage::Bsp: return Visibility::Bsp;
    case RasterStage::ABufferCount: return Visibility::ABuffer;
    default: return std::nullopt;
  }
}

bool stage_supports(RasterStage stage, StageFormat format) { return format == StageFormat::Image || stage == RasterStage::Bsp; }

RasterOptions stage_raster_options(RasterOptions options, RasterStage stage) {
  if (stage == RasterStage::Depth) options.keep_depth = true;
  // Gouraud interpolates colours, not normals: the picture shows the normals Phong interpolates.
  if (stage == RasterStage::Normals && options.shading == ShadingMode::Gouraud) options.shading = ShadingMode::Phong;
  return options;
}

Color heat_color(double t) {
  t = std::clamp(std::isfinite(t) ? t : 0.0, 0.0, 1.0);
  // Black → red → yellow → white, each third linear.
  return {std::min(1.0, 3 * t), std::clamp(3 * t - 1, 0.0, 1.0), std::clamp(3 * t - 2, 0.0, 1.0)};
}

namespace {

constexpr float kNone = std::numeric_limits<float>::quiet_NaN();

Rgba rgba(Color c) { return {static_cast<float>(c.r), static_cast<float>(c.g), static_cast<float>(c.b), 1.0f}; }

// A rounded figure for a legend (three decimals).
std::string figure(double v) { return format_number(std::round(v * 1000) / 1000); }

// The grey of a depth d in [lo, hi]: 1 (white) at the nearest, 0.25 at the farthest, so that the
// farthest surface stays apart from the black of "nothing".
float depth_grey(double d, double lo, double hi) { return hi > lo ? static_cast<float>(1 - 0.75 * (d - lo) / (hi - lo)) : 1.0f; }

// The range of the finite values.
void value_range(const std::vector<float>& v, double& lo, double& hi) {
  lo = std::numeric_limits<double>::infinity();
  hi = -lo;
  for (float x : v)
    if (std::isfinite(x)) lo = std::min(lo, double{x}), hi = std::max(hi, double{x});
  if (lo > hi) lo = hi = 0;
}

// A segment between two points in raster coordinates (pixel centres at i + ½), clipped to the
// image (Liang–Barsky) and drawn by Bresenham on the lattice of pixel centres.
template <typename Plot>
void draw_segment(int width, int height, Vec2 a, Vec2 b, Plot&& plot) {
  const LineClip c = liang_barsky({{a.x - 0.5, a.y - 0.5}, {b.x - 0.5, b.y - 0.5}}, Rect2{0, 0, width - 1.0, height - 1.0});
  if (!c.visible) return;
  auto lattice = [&](Vec2 p) {
    return Pixel{std::clamp(static_cast<int>(std::lround(p.x)), 0, width - 1), std::clamp(static_cast<int>(std::lround(p.y)), 0, height - 1)};
  };
  for (const Pixel& p : bresenham_line(lattice(c.segment.p0), lattice(c.segment.p1))) plot(p.x, p.y);
}

}  // namespace

// Distinct colours for consecutive indices (hues a golden angle apart).
Color stage_index_color(std::size_t i) {
  const double h = std::fmod(static_cast<double>(i) * 137.50776405003785, 360.0);
  return from_hsv({h, 0.7, 0.95});
}

// The z-buffer once more over the whole image: every fan triangle of the list in scene order under
// the frame's depth test, fn(part, polygon, triangle, corners, x, y, pass, z) for the lanes that
// pass.  The same triangles, order and test as the tiles, so the same fragments pass.
template <typename Fn>
void RasterRenderer::Impl::replay_zbuffer(Fn&& fn) const {
  const ScreenRect viewport{0, 0, width, height};
  ZBuffer zb(viewport);
  if (options.depth_in) load_view_depths(zb, *options.depth_in, width, view.depth_key());
  for (const ScreenPolygonList::Part& part : list.parts)
    for (const ScreenPolygon& poly : part.polygons)
      for_each_fan_triangle(list, part, poly, viewport, [&](const RasterTriangle& t, const std::uint32_t* corners) {
        rasterize(t, viewport, [&](int x, int y, unsigned mask, simd::F8 z) {
          const unsigned pass = zb.test_and_write(x, y, mask, z, options.depth_test);
          if (pass) fn(part, poly, t, corners, x, y, pass, z);
        });
      });
}

StageImage RasterRenderer::Impl::render_stage(RasterStage stage, StageFormat format) {
  const std::string name = to_string(stage);
  if (row_begin != 0 || row_end != height) fail_field("rows", "a stage picture shows the whole image");
  // A picture holds the frame, its own image and per-pixel values (about 40 bytes a pixel).
  if (static_cast<long long>(width) * height > kMaxStagePixels)
    fail_field_value("stage", name, "a stage picture has at most 4096 x 4096 pixels (the image is " + std::to_string(width) +
                                        "x" + std::to_string(height) + ")");
  if (const std::optional<Visibility> need = stage_visibility(stage); need && *need != options.visibility)
    fail_field_value("stage", name, std::string("needs visibility ") + to_string(*need));
  if (!stage_supports(stage, format)) fail_field_value("stage", name, "has no SVG diagram (only bsp has)");
  if (stage == RasterStage::Normals && layout.normal < 0 && options.shading != ShadingMode::Flat)
    fail_field_value("stage", name, "needs the normals of Phong shading (stage_raster_options)");
  const int light_map = light_shadow_map.empty() ? -1 : light_shadow_map[0];
  if (stage == RasterStage::ShadowMap && light_map < 0)
    fail_field_value("stage", name, "needs a light that casts shadows (shadows on, and the scene's first light)");

  // One frame, with the stage's records kept.
  capture.abuffer_counts = stage == RasterStage::ABufferCount;
  capture.bsp_fragments = stage == RasterStage::Bsp;
  capture.painter = stage == RasterStage::Painter;
  capture.warnock = stage == RasterStage::Warnock;
  if (capture.abuffer_counts) capture.counts.assign(static_cast<std::size_t>(width) * static_cast<std::size_t>(height), 0);
  const bool keep = options.keep_depth;
  options.keep_depth = keep || stage == RasterStage::Depth;
  RasterFrame frame;
  try {
    render(frame);
  } catch (...) {
    options.keep_depth = keep;
    capture = {};
    throw;
  }
  options.keep_depth = keep;

  StageImage out;
  out.stage = stage;
  const std::size_t pixels = static_cast<std::size_t>(width) * static_cast<std::size_t>(height);
  out.image = Image(width, height, {0, 0, 0, 1});
  auto index = [&](int x, int y) { return static_cast<std::size_t>(y) * static_cast<std::size_t>(width) + static_cast<std::size_t>(x); };

  switch (stage) {
    case RasterStage::Depth: {
      out.values.assign(frame.depth.begin(), frame.depth.end());
      for (float& z : out.values)
        if (!std::isfinite(z)) z = kNone;
      value_range(out.values, out.min, out.max);
      for (int y = 0; y < height; ++y)
        for (int x = 0; x < width; ++x)
          if (const float z = out.values[index(x, y)]; !std::isnan(z)) {
            const float g = depth_grey(z, out.min, out.max);
            out.image.at(x, y) = {g, g, g, 1};
          }
      out.legend = "view depth z_v from " + figure(out.min) + " (white) to " + figure(out.max) +
                   " (grey 0.25), linear; black: nothing";
      break;
    }
    case RasterStage::Normals: {
      const bool flat = options.shading == ShadingMode::Flat;
      const bool persp = view.perspective;
      replay_zbuffer([&](const ScreenPolygonList::Part& part, const ScreenPolygon& poly,
                                               const RasterTriangle& t, const std::uint32_t* corners, int x, int y,
                                               unsigned pass, simd::F8 z) {
        const bool back = poly.flags & ScreenPolygon::kBackFacing;
        float zeta[8];
        simd::store(zeta, z);
        ScreenPlane pl[3];
        Vec3f face = meshes[poly.mesh].face_normals[poly.triangle];
        if (back) face = -face;
        if (!flat) {
          // The normal attribute's planes (times ζ under perspective, divided back per pixel).
          const int at = layout.normal + (back ? layout.back : 0);
          float va[3], vb[3], vc[3];
          const float* a[3] = {list.attributes_of(part, corners[0]), list.attributes_of(part, corners[1]),
                               list.attributes_of(part, corners[2])};
          const float w0 = persp ? list.vertex(part, corners[0]).depth : 1.0f;
          const float w1 = persp ? list.vertex(part, corners[1]).depth : 1.0f;
          const float w2 = persp ? list.vertex(part, corners[2]).depth : 1.0f;
          for (int c = 0; c < 3; ++c) va[c] = a[0][at + c] * w0, vb[c] = a[1][at + c] * w1, vc[c] = a[2][at + c] * w2;
          t.planes(va, vb, vc, 3, pl);
        }
        for (unsigned m = pass; m; m &= m - 1) {
          const int lane = std::countr_zero(m);
          const int px = x + lane;
          Vec3f n = face;
          if (!flat) {
            const int u = px - t.bounds.x0, v = y - t.bounds.y0;
            const float inv = persp ? 1.0f / zeta[lane] : 1.0f;
            n = {pl[0].at(u, v) * inv, pl[1].at(u, v) * inv, pl[2].at(u, v) * inv};
            const float len2 = dot(n, n);
            n = len2 > 1e-20f ? n * (1.0f / std::sqrt(len2)) : face;
          }
          out.image.at(px, y) = {n.x * 0.5f + 0.5f, n.y * 0.5f + 0.5f, n.z * 0.5f + 0.5f, 1};
        }
      });
      out.legend = std::string(flat ? "face normals" : "interpolated vertex normals (Phong's)") +
                   " of the nearest surface, world space, as colour n·0.5 + 0.5; black: nothing";
      break;
    }
    case RasterStage::ShadowMap: {
      const ShadowMap& sm = shadow_maps[static_cast<std::size_t>(light_map)];
      const int res = sm.resolution();
      const int side = std::min(res, 512), gap = 4;
      const int faces = static_cast<int>(sm.faces().size());
      const int cols = faces > 1 ? 3 : 1, rows = (faces + cols - 1) / cols;
      out.image = Image(cols * side + (cols - 1) * gap, rows * side + (rows - 1) * gap, {0, 0, 0.25f, 1});
      const int iw = out.image.width();
      out.values.assign(static_cast<std::size_t>(iw) * static_cast<std::size_t>(out.image.height()), kNone);
      for (int f = 0; f < faces; ++f) {
        const ShadowFace& face = sm.faces()[static_cast<std::size_t>(f)];
        const DepthKey key = face.view.depth_key();
        const ScreenRect& r = face.depth.rect();
        const int ox = (f % cols) * (side + gap), oy = (f / cols) * (side + gap);
        for (int j = 0; j < side; ++j)
          for (int i = 0; i < side; ++i) {
            // The texel under the centre of the picture's pixel (the map point-sampled, not filtered).
            const int tx = std::min(r.x0 + static_cast<int>((i + 0.5) * res / side), r.x1 - 1);
            const int ty = std::min(r.y0 + static_cast<int>((j + 0.5) * res / side), r.y1 - 1);
            const double d = key.to_view_z(face.depth.key(tx, ty));
            out.values[static_cast<std::size_t>(oy + j) * static_cast<std::size_t>(iw) + static_cast<std::size_t>(ox + i)] =
                std::isfinite(d) ? static_cast<float>(d) : kNone;
            out.image.at(ox + i, oy + j) = {0, 0, 0, 1};  // empty texels black
          }
      }
      value_range(out.values, out.min, out.max);
      for (int y = 0; y < out.image.height(); ++y)
        for (int x = 0; x < iw; ++x)
          if (const float d = out.values[static_cast<std::size_t>(y) * static_cast<std::size_t>(iw) + static_cast<std::size_t>(x)];
              !std::isnan(d)) {
            const float g = depth_grey(d, out.min, out.max);
            out.image.at(x, y) = {g, g, g, 1};
          }
      out.items = sm.faces().size();
      out.legend = "the first light's shadow map: " + std::to_string(faces) + (faces > 1 ? " cube faces" : " face") + " of " +
                   std::to_string(res) + "² texels shown at " + std::to_string(side) + "², depth from the light " +
                   figure(out.min) + " (white) to " + figure(out.max) + " (grey 0.25); black: empty";
      break;
    }
    case RasterStage::Clip: {
      out.values.assign(pixels, kNone);
      // Unclipped triangles first (grey), those the clipper made over them (orange).
      for (int pass = 0; pass < 2; ++pass)
        for (const ScreenPolygonList::Part& part : list.parts)
          for (const ScreenPolygon& poly : part.polygons) {
            const bool clipped = poly.flags & ScreenPolygon::kClipped;
            if (clipped != (pass == 1)) continue;
            const Rgba color = clipped ? Rgba{1, 0.55f, 0, 1} : Rgba{0.7f, 0.7f, 0.7f, 1};
            const std::uint32_t* c = part.corners.data() + poly.first;
            auto at = [&](int k) {
              const ScreenVertex& v = list.vertex(part, c[k]);
              return Vec2{v.x, v.y};
            };
            for (int k = 1; k + 1 < poly.count; ++k) {
              const Vec2 tri[3] = {at(0), at(k), at(k + 1)};
              for (int e = 0; e < 3; ++e)
                draw_segment(width, height, tri[e], tri[(e + 1) % 3], [&](int x, int y) {
                  out.image.at(x, y) = color;
                  out.values[index(x, y)] = clipped ? 2.0f : 1.0f;
                });
              ++out.items;
              if (clipped) ++out.marked;
            }
          }
      out.min = 1, out.max = 2;
      out.legend = std::to_string(out.items) + " triangles after clipping outlined, " + std::to_string(out.marked) +
                   " of them made by the clipper (orange); " + std::to_string(stats.culled) + " back faces culled, " +
                   std::to_string(stats.outside) + " outside, " + std::to_string(stats.clipped) + " clipped";
      break;
    }
    case RasterStage::Overdraw:
    case RasterStage::ABufferCount: {
      std::vector<std::uint32_t> counts;
      if (stage == RasterStage::Overdraw) {
        counts.assign(pixels, 0);
        replay_zbuffer([&](const ScreenPolygonList::Part&, const ScreenPolygon&, const RasterTriangle&,
                                                 const std::uint32_t*, int x, int y, unsigned pass, simd::F8) {
          for (unsigned m = pass; m; m &= m - 1) ++counts[index(x + std::countr_zero(m), y)];
        });
      } else {
        counts = std::move(capture.counts);
      }
      std::size_t total = 0;
      std::uint32_t most = 0;
      for (std::uint32_t c : counts) total += c, most = std::max(most, c);
      out.values.assign(counts.begin(), counts.end());
      out.min = 0, out.max = most;
      for (int y = 0; y < height; ++y)
        for (int x = 0; x < width; ++x)
          if (const std::uint32_t c = counts[index(x, y)]) out.image.at(x, y) = rgba(heat_color(static_cast<double>(c) / most));
      out.items = total;
      out.legend = std::string(stage == RasterStage::Overdraw ? "fragments written per pixel by the z-buffer"
                                                               : "fragments listed per pixel by the A-buffer") +
                   ", 0 (black) to " + std::to_string(most) + " (white) through red and yellow; " + std::to_string(total) +
                   " in all";
      break;
    }
    case RasterStage::Warnock: {
      // The image, dimmed, under the decided windows' outlines (single pixels filled).
      for (int y = 0; y < height; ++y)
        for (int x = 0; x < width; ++x) {
          const Rgba c = frame.color.at(x, y);
          out.image.at(x, y) = {c.r * 0.45f, c.g * 0.45f, c.b * 0.45f, 1};
        }
      out.values.assign(pixels, kNone);
      out.windows = std::move(capture.windows);
      const Rgba colors[4] = {{0.35f, 0.45f, 1, 1}, {0.2f, 1, 0.3f, 1}, {1, 0.9f, 0.1f, 1}, {1, 0.15f, 0.15f, 1}};
      std::size_t count[5] = {};
      for (const WarnockWindow& w : out.windows) {
        const auto c = static_cast<std::size_t>(w.decided);
        ++count[c];
        if (w.decided == WarnockCase::Subdivided) continue;
        ++out.marked;
        const ScreenRect& r = w.rect;
        for (int y = r.y0; y < r.y1; ++y)
          for (int x = r.x0; x < r.x1; ++x) {
            out.values[index(x, y)] = static_cast<float>(c);
            if (y == r.y0 || y == r.y1 - 1 || x == r.x0 || x == r.x1 - 1) out.image.at(x, y) = colors[c];
          }
      }
      out.items = out.windows.size();
      out.min = 0, out.max = 3;
      out.legend = std::to_string(out.items) + " windows examined: " + std::to_string(count[0]) + " empty (blue), " +
                   std::to_string(count[1]) + " single (green), " + std::to_string(count[2]) + " surrounded (yellow), " +
                   std::to_string(count[3]) + " pixels (red), " + std::to_string(count[4]) + " subdivided";
      break;
    }
    case RasterStage::Painter: {
      const PainterTrace& tr = capture.painter_trace;
      out.values.assign(pixels, kNone);
      const std::size_t n = tr.order.size();
      for (const PainterTrace::Piece& p : tr.order) out.marked += p.split ? 1 : 0;
      for (int y = 0; y < height; ++y)
        for (int x = 0; x < width; ++x) {
          const std::uint32_t r = tr.pixel_piece[index(x, y)];
          if (r == kNoPolygon) continue;
          out.values[index(x, y)] = static_cast<float>(r);
          // First painted (farthest) blue, last (nearest) red; pieces of split polygons striped.
          const double t = n > 1 ? static_cast<double>(r) / static_cast<double>(n - 1) : 1.0;
          Color c = from_hsv({240 * (1 - t), 0.85, 1});
          if (tr.order[r].split && ((x + y) / 3) % 2 == 0) c = c * 0.5 + Color::gray(0.5);
          out.image.at(x, y) = rgba(c);
        }
      out.items = n;
      out.min = 0, out.max = n > 0 ? static_cast<double>(n - 1) : 0;
      out.legend = std::to_string(n) + " pieces in painting order, first (blue, farthest) to last (red, nearest); " +
                   std::to_string(out.marked) + " pieces of split polygons striped";
      break;
    }
    case RasterStage::Bsp: {
      // Each fragment's node: the node that holds it among its coplanar fragments.
      std::vector<std::uint32_t> node_of(bsp.fragments().size(), kNoPolygon);
      const std::span<const BspTree::Node> nodes = bsp.nodes();
      for (std::size_t k = 0; k < nodes.size(); ++k)
        for (std::uint32_t i = 0; i < nodes[k].count; ++i)
          node_of[bsp.drawn_fragments()[nodes[k].first + i]] = static_cast<std::uint32_t>(k);
      out.values.assign(pixels, kNone);
      for (int y = 0; y < height; ++y)
        for (int x = 0; x < width; ++x) {
          const std::uint32_t f = capture.fragments[index(x, y)];
          if (f == kNoPolygon) continue;
          const std::uint32_t node = node_of[f];
          out.values[index(x, y)] = static_cast<float>(node);
          out.image.at(x, y) = rgba(stage_index_color(node));
        }
      out.items = nodes.size();
      out.min = 0, out.max = nodes.empty() ? 0 : static_cast<double>(nodes.size() - 1);
      out.legend = std::to_string(nodes.size()) + " nodes (depth " + std::to_string(bsp.depth()) +
                   "); each pixel coloured by the node of the fragment painted there";
      if (format == StageFormat::Svg) {
        out.svg = raster_detail::bsp_tree_svg(bsp, out.marked);
        out.legend = std::to_string(nodes.size()) + " nodes (depth " + std::to_string(bsp.depth()) + "), " +
                     std::to_string(out.marked) + " drawn: splitting polygons with their front (green) and back (red) children";
      }
      break;
    }
  }
  capture = {};
  return out;
}

StageImage RasterRenderer::render_stage(RasterStage stage, StageFormat format) { return impl_->render_stage(stage, format); }

}  // namespace softgfx
