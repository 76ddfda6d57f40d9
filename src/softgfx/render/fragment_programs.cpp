// The four fragment programs (constant, Gouraud, terms, Phong) over one tile's bins, under each
// draw mode: the z-buffer's depth test (`less` or any test), an id buffer, or A-buffer layers.
// Invariants: a tile's triangles are drawn in scene order; the program is chosen per triangle at
// set-up, never per pixel; every mode shades a visible fragment with the same code.
#include <softgfx/raster/detail/depth_lanes.h>
#include <softgfx/raster/detail/rasterize_narrow.h>
#include <softgfx/render/detail/raster_impl.h>

#include <bit>
#include <cmath>

namespace softgfx {

namespace {

using namespace raster_detail;

// The lanes of `mask` that pass the depth test (0: none); their keys are then written, and
// `lanes` is the pass mask expanded for the colour writes.  The buffers are tile-local.
template <DrawMode M>
inline unsigned depth_test(ZBuffer& zb, int x, int y, unsigned mask, simd::F8 z, DepthTest test, simd::LaneMask& lanes) {
  float* p = zb.at(x, y);
  const simd::F8 stored = simd::load(p);
  const unsigned pass = mask & (M == DrawMode::Less ? simd::gt_mask(z, stored) : depth_pass_mask(test, z, stored));
  if (pass) {
    lanes = simd::lane_mask(pass);
    simd::blend_store(p, z, lanes);
  }
  return pass;
}

// The lanes where polygon `id` is the visible surface (Ids), or one of the visible layers (Layers:
// `weight` receives each lane's compositing weight).  The depth key of the nearest surface is
// written for --depth-out.
template <DrawMode M>
inline unsigned visible_lanes(ZBuffer& zb, const VisibleSurfaces& vs, std::uint32_t id, int x, int y, unsigned mask,
                              simd::F8 z, float* weight, simd::LaneMask& lanes) {
  unsigned pass = 0, nearest = 0;
  if constexpr (M == DrawMode::Ids) {
    const std::uint32_t* row = vs.ids + static_cast<std::size_t>(y) * static_cast<std::size_t>(vs.width) + static_cast<std::size_t>(x);
    for (unsigned m = mask; m; m &= m - 1) {
      const int lane = std::countr_zero(m);
      if (row[lane] == id) pass |= 1u << lane;
    }
    nearest = pass;
  } else {
    for (unsigned m = mask; m; m &= m - 1) {
      const int lane = std::countr_zero(m);
      int count = 0;
      const ABufferTile::Layer* l = vs.layers->layers(x + lane, y, count);
      for (int i = 0; i < count; ++i)
        if (l[i].id == id) {
          pass |= 1u << lane;
          weight[lane] = l[i].weight;
          if (l[i].nearest) nearest |= 1u << lane;
          break;
        }
    }
  }
  if (nearest) simd::blend_store(zb.at(x, y), z, simd::lane_mask(nearest));
  if (pass) lanes = simd::lane_mask(pass);
  return pass;
}

// Colour writes: replace (every mode but Layers) or add weight · colour (Layers).
template <DrawMode M>
inline void put(float* p, simd::F8 v, simd::LaneMask lanes, const float* weight) {
  if constexpr (M == DrawMode::Layers)
    simd::blend_store(p, simd::load(p) + v * simd::load(weight), lanes);
  else
    simd::blend_store(p, v, lanes);
}
template <DrawMode M>
inline void put(float& p, float v, float weight) {
  if constexpr (M == DrawMode::Layers)
    p += weight * v;
  else
    p = v;
}

// A record's walk over the tile: the 32-bit walk straight away where set-up found it enough.
template <typename Fn>
inline void walk_record(const TileRecord& rec, const ScreenRect& rect, Fn&& fn) {
  if (rec.narrow)
    detail::rasterize_narrow(rec.edges, rect, fn);
  else
    rasterize(rec.edges, rect, fn);
}

// The planes of a record evaluated at eight pixels (x .. x+7, y), divided by ζ under perspective:
// out[j][lane].
inline void eval_planes(const RasterEdges& t, const ScreenPlane* pl, int n, int x, int y, simd::F8 z, bool persp,
                        float (*out)[8]) {
  using namespace simd;
  const F8 u = splat(static_cast<float>(x - t.bounds.x0)) + lane_index();
  const float v = static_cast<float>(y - t.bounds.y0);
  const F8 inv = persp ? rcp(z) : splat(1.0f);
  for (int j = 0; j < n; ++j) store(out[j], fma(splat(pl[j].dx), u, splat(pl[j].c + pl[j].dy * v)) * inv);
}

}  // namespace

// (Flattened: each program's walk and pixel code inlined into it, as when the programs shared the
// frame loop's file; the Phong model stays in its own out-of-line function, below.)
template <DrawMode D>
__attribute__((flatten)) void RasterRenderer::Impl::draw_triangles(const ScreenRect& rect, int tile, TileTarget& tt, const VisibleSurfaces& vs) {
  using namespace simd;
  const int stride = rect.width();
  float* R = tt.r();
  float* G = tt.g();
  float* B = tt.b();
  const DepthTest test = options.depth_test;
  const bool persp = view.perspective;
  std::size_t fragments = 0;
  auto offset = [&](int x, int y) { return static_cast<std::size_t>(y - rect.y0) * static_cast<std::size_t>(stride) + static_cast<std::size_t>(x - rect.x0); };

  constexpr bool kById = D == DrawMode::Ids || D == DrawMode::Layers;
  // Which fragments a record shades: the depth test, or the visibility method's decision.
  std::uint32_t id = 0;
  float weight[8] = {1, 1, 1, 1, 1, 1, 1, 1};
  // Rows of the tile outside the frame's rows are walked (for their depth steps) but not drawn.
  const int out_y0 = tt.out_y0;
  const unsigned out_rows = static_cast<unsigned>(tt.out_y1 - tt.out_y0);
  auto test_lanes = [&](int x, int y, unsigned mask, F8 z, LaneMask& lanes) -> unsigned {
    if (static_cast<unsigned>(y - out_y0) >= out_rows) return 0;
    if constexpr (kById)
      return visible_lanes<D>(tt.depth, vs, id, x, y, mask, z, weight, lanes);
    else
      return depth_test<D>(tt.depth, x, y, mask, z, test, lanes);
  };
  for (std::size_t p = 0; p < record_bins.parts(); ++p) {
    const std::span<const ScreenPlane> part_planes = plane_bins.get(p, tile);
    std::span<const std::uint32_t> part_ids;
    if constexpr (kById) part_ids = id_bins.get(p, tile);
    std::size_t next_plane = 0;
    std::size_t next_record = 0;
    for (const TileRecord& rec : record_bins.get(p, tile)) {
      if constexpr (kById) id = part_ids[next_record];
      ++next_record;
      const RasterEdges& t = rec.edges;
      const ScreenPlane* pl = part_planes.data() + next_plane;
      next_plane += rec.plane_count;
      switch (rec.program) {
        case Program::Constant: {
          const F8 cr = splat(pl[0].c), cg = splat(pl[0].dx), cb = splat(pl[0].dy);
          walk_record(rec, rect, [&](int x, int y, unsigned mask, F8 z) {
            LaneMask lanes;
            const unsigned pass = test_lanes(x, y, mask, z, lanes);
            if (!pass) return;
            const std::size_t o = offset(x, y);
            put<D>(R + o, cr, lanes, weight);
            put<D>(G + o, cg, lanes, weight);
            put<D>(B + o, cb, lanes, weight);
            fragments += static_cast<std::size_t>(std::popcount(pass));
          });
          break;
        }
        case Program::Gouraud: {
          // Intensities interpolated along the span, perspective-correct: (i·ζ)/ζ.
          const ScreenPlane pr = pl[0], pg = pl[1], pb = pl[2];
          walk_record(rec, rect, [&](int x, int y, unsigned mask, F8 z) {
            LaneMask lanes;
            const unsigned pass = test_lanes(x, y, mask, z, lanes);
            if (!pass) return;
            const F8 u = splat(static_cast<float>(x - t.bounds.x0)) + lane_index();
            const float v = static_cast<float>(y - t.bounds.y0);
            const F8 inv = persp ? rcp(z) : splat(1.0f);
            const std::size_t o = offset(x, y);
            put<D>(R + o, fma(splat(pr.dx), u, splat(pr.c + pr.dy * v)) * inv, lanes, weight);
            put<D>(G + o, fma(splat(pg.dx), u, splat(pg.c + pg.dy * v)) * inv, lanes, weight);
            put<D>(B + o, fma(splat(pb.dx), u, splat(pb.c + pb.dy * v)) * inv, lanes, weight);
            fragments += static_cast<std::size_t>(std::popcount(pass));
          });
          break;
        }
        case Program::Terms: {
          const int groups = shading->groups();
          const int nterms = 6 * groups;
          const bool shadowed = groups > 1;
          const TextureSampler& tex = samplers[rec.material];
          const int n_planes = rec.plane_count - 1;
          const Vec3f face_normal{pl[n_planes].c, pl[n_planes].dx, pl[n_planes].dy};
          walk_record(rec, rect, [&](int x, int y, unsigned mask, F8 z) {
            LaneMask lanes;
            const unsigned pass = test_lanes(x, y, mask, z, lanes);
            if (!pass) return;
            float a[kMaxClipStride][8];
            eval_planes(t, pl, n_planes, x, y, z, persp, a);
            const std::size_t o = offset(x, y);
            for (unsigned m = pass; m; m &= m - 1) {
              const int lane = std::countr_zero(m);
              float terms[kMaxClipStride];
              for (int j = 0; j < nterms; ++j) terms[j] = a[j][lane];
              int next = nterms;
              float* vis = tt.light_visibility.data();
              if (shadowed) {
                const Vec3f pos{a[next][lane], a[next + 1][lane], a[next + 2][lane]};
                next += 3;
                for (int g = 1; g < groups; ++g)
                  vis[g - 1] = shadow_maps[static_cast<std::size_t>(shading->group_shadow_map(g))].visibility(pos, face_normal);
              }
              const Vec3f texel = tex.empty() ? Vec3f{1, 1, 1} : tex.sample(a[next][lane], a[next + 1][lane]);
              const Vec3f c = shading->combine(terms, texel, vis);
              put<D>(R[o + static_cast<std::size_t>(lane)], c.x, weight[lane]);
              put<D>(G[o + static_cast<std::size_t>(lane)], c.y, weight[lane]);
              put<D>(B[o + static_cast<std::size_t>(lane)], c.z, weight[lane]);
            }
            fragments += static_cast<std::size_t>(std::popcount(pass));
          });
          break;
        }
        case Program::Phong: {
          const int groups = shading->groups();
          const TextureSampler& tex = samplers[rec.material];
          const int n_planes = rec.plane_count - 1;
          const Vec3f face_normal{pl[n_planes].c, pl[n_planes].dx, pl[n_planes].dy};
          // (Kept out of line so that the per-pixel model is inlined into it.  Without it GCC merges
          // this into each of the four draw modes and calls the model out of line: measured with
          // callgrind, 4% more instructions per Phong frame of the bunny.)
          with_reflection_model(rec.model, [&](auto model) __attribute__((noinline, flatten)) {
            constexpr ReflectionModel M = decltype(model)::value;
            walk_record(rec, rect, [&](int x, int y, unsigned mask, F8 z) {
              LaneMask lanes;
              const unsigned pass = test_lanes(x, y, mask, z, lanes);
              if (!pass) return;
              float a[11][8];  // normal, position, uv (textured), u direction (anisotropic UV meshes)
              eval_planes(t, pl, n_planes, x, y, z, persp, a);
              const std::size_t o = offset(x, y);
              for (unsigned m = pass; m; m &= m - 1) {
                const int lane = std::countr_zero(m);
                // The interpolated normal, renormalised (the face's where it vanishes).
                Vec3f n{a[0][lane], a[1][lane], a[2][lane]};
                const float len2 = dot(n, n);
                n = len2 > 1e-20f ? n * (1.0f / std::sqrt(len2)) : face_normal;
                const Vec3f pos{a[3][lane], a[4][lane], a[5][lane]};
                float* vis = tt.light_visibility.data();
                for (int g = 1; g < groups; ++g)
                  vis[g - 1] = shadow_maps[static_cast<std::size_t>(shading->group_shadow_map(g))].visibility(pos, face_normal);
                const Vec3f texel = tex.empty() ? Vec3f{1, 1, 1} : tex.sample(a[6][lane], a[7][lane]);
                Vec3f tangent{};
                if constexpr (is_anisotropic(M)) {
                  const int at = tex.empty() ? 6 : 8;
                  if (n_planes >= at + 3) tangent = {a[at][lane], a[at + 1][lane], a[at + 2][lane]};
                }
                const Vec3f c = shading->pixel<M>(rec.material, pos, n, texel, vis, tangent);
                put<D>(R[o + static_cast<std::size_t>(lane)], c.x, weight[lane]);
                put<D>(G[o + static_cast<std::size_t>(lane)], c.y, weight[lane]);
                put<D>(B[o + static_cast<std::size_t>(lane)], c.z, weight[lane]);
              }
              fragments += static_cast<std::size_t>(std::popcount(pass));
            });
          });
          break;
        }
      }
    }
  }
  tt.fragments += fragments;
}


template void RasterRenderer::Impl::draw_triangles<DrawMode::Less>(const ScreenRect&, int, TileTarget&, const VisibleSurfaces&);
template void RasterRenderer::Impl::draw_triangles<DrawMode::Test>(const ScreenRect&, int, TileTarget&, const VisibleSurfaces&);
template void RasterRenderer::Impl::draw_triangles<DrawMode::Ids>(const ScreenRect&, int, TileTarget&, const VisibleSurfaces&);
template void RasterRenderer::Impl::draw_triangles<DrawMode::Layers>(const ScreenRect&, int, TileTarget&, const VisibleSurfaces&);

}  // namespace softgfx
