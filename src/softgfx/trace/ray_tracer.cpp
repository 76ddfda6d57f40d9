#include <softgfx/trace/ray_tracer.h>

#include <algorithm>
#include <atomic>
#include <bit>
#include <cmath>
#include <memory>
#include <type_traits>

#include <softgfx/math/camera.h>
#include <softgfx/scene/scene.h>
#include <softgfx/shading/materials.h>
#include <softgfx/shading/reflection.h>
#include <softgfx/shading/texture.h>
#include <softgfx/trace/batch_shading.h>
#include <softgfx/trace/optics.h>
#include <softgfx/trace/primary_rays.h>
#include <softgfx/trace/sampling.h>
#include <softgfx/trace/scene_accel.h>
#include <softgfx/util/error.h>
#include <softgfx/util/parallel.h>

namespace softgfx {
namespace {

using trace::Hit;
using trace::PrimTag;
using trace::SurfacePoint;

constexpr int kTile = 16;  // pixels per side of the unit of work handed to a thread
constexpr std::uint32_t kNoBatch = ~0u;  // an object whose hits the batched shading does not take

// Shadow rays stop this fraction short of the light, so a surface the light lies on (the
// ceiling around a Cornell-box lamp, the lamp's own quad) does not shadow it.
constexpr double kShadowShortening = 1e-4;

// N values of T without their default initialisation (written before they are read).
template <typename T, int N>
union UninitialisedLanes {
  UninitialisedLanes() {}
  T v[N];
};
static_assert(std::is_trivially_destructible_v<trace::Ray> && std::is_trivially_destructible_v<trace::Hit> &&
              std::is_trivially_destructible_v<Rgba>);

// A T made on first use only (std::optional would clear its storage up front).
template <typename T>
class MadeOnFirstUse {
 public:
  MadeOnFirstUse() {}
  T& get() {
    if (!made_) {
      std::construct_at(&slot_.v[0]);
      made_ = true;
    }
    return slot_.v[0];
  }

 private:
  static_assert(std::is_trivially_destructible_v<T>);
  UninitialisedLanes<T, 1> slot_;
  bool made_ = false;
};

// Ray counts of one worker (padded: workers update theirs without sharing a cache line).
struct alignas(64) Counters {
  std::uint64_t primary = 0, shadow = 0, secondary = 0, batched = 0;
};

}  // namespace

struct RayTracer::Impl {
  RayTraceOptions options;
  int width = 0, height = 0;
  trace::PrimaryRays rays;  // the camera's rays, clipped to near ≤ z_v ≤ far
  Color background;
  std::vector<Light> lights;
  std::vector<LightParams<double>> prepared_lights;  // per light, for light_sample
  std::vector<std::uint32_t> light_samples;          // per light: 1, or an area light's k samples
  std::vector<Material> materials;
  std::vector<SurfaceParams<double>> surface;       // per material
  std::vector<TextureSampler> textures;             // per material (empty: untextured)
  std::vector<std::uint32_t> object_material;       // per scene object
  trace::SceneAccel accel;
  // The batched shading of primary hits (trace/batch_shading.h), for frames of one ray per pixel
  // through the packet traversal without shadow rays, lights it supports, and objects of a material
  // it supports whose Whitted terms vanish: batched says whether frames use it, object_batch gives
  // each scene object's material in it (kNoBatch: shade's per-hit path), uniform_batch the one
  // material of every object where there is one.
  trace::BatchShading batch;
  bool batched = false;
  std::vector<std::uint32_t> object_batch;
  std::uint32_t uniform_batch = kNoBatch;
  ThreadPool pool;
  RayTraceStats stats;

  Impl(const Scene& scene, const RayTraceOptions& opt)
      : options(opt),
        width(opt.width > 0 ? opt.width : scene.image.width),
        height(opt.height > 0 ? opt.height : scene.image.height),
        pool(opt.threads) {
    Image::check_size(width, height);
    if (options.max_depth < 0) fail_field("max_depth", "must be at least 0");
    if (options.samples < 1) fail_field("samples", "must be at least 1");
    rays = trace::PrimaryRays(camera_for(scene, width, height), width, height);  // the rasterizer's camera, near/far fitted if left open
    background = scene.image.background;
    lights = scene.lights;
    for (const Light& l : lights) {
      prepared_lights.push_back(light_params<double>(l));
      // An area light: k point lights of colour / k, stratified over the rectangle
      const int per_edge = std::max(1, l.samples);
      light_samples.push_back(l.type != LightType::Area ? 1u
                              : static_cast<std::uint32_t>(options.area_samples > 0 ? options.area_samples
                                                                                    : per_edge * per_edge));
    }
    MaterialTable<double> table = prepare_materials<double>(scene);  // the rasterizer's rule and Error
    materials = scene.materials;
    surface = std::move(table.surfaces);
    textures = std::move(table.textures);
    object_material = std::move(table.object_material);
    prepare_batch();

    trace::SceneGeometry geo = trace::scene_geometry(scene);
    stats.triangles = geo.triangle_count();
    accel = trace::SceneAccel(std::move(geo), options.bvh, pool);  // (the same tree on any pool)
    accel.use_four_wide_leaves(!options.reference_traversal);
    const auto& a = accel.stats();
    stats.bvh_build_ms = a.build_ms;
    stats.bvh_nodes = a.nodes;
    stats.bvh_leaves = a.leaves;
    stats.bvh_depth = a.depth;
    stats.primitives = a.primitives;
    stats.threads = pool.size();
  }

  void prepare_batch() {
    if (options.shadows || options.samples != 1 || options.reference_primary_rays || options.reference_traversal) return;
    for (std::size_t li = 0; li < lights.size(); ++li)
      if (light_samples[li] != 1 || !trace::BatchShading::supports(prepared_lights[li])) return;
    for (const LightParams<double>& l : prepared_lights) batch.add_light(l);
    std::vector<std::uint32_t> material_batch(materials.size(), kNoBatch);
    for (std::size_t mi = 0; mi < materials.size(); ++mi) {
      const Material& m = materials[mi];
      // (whitted adds nothing: below max_depth only the mirror and the transmitted rays)
      const bool local_only = options.max_depth == 0 || (!(m.reflect > 0) && !(m.transmit > 0));
      if (local_only && textures[mi].empty() && trace::BatchShading::supports(surface[mi]))
        material_batch[mi] = batch.add_material(surface[mi]);
    }
    object_batch.resize(object_material.size());
    for (std::size_t o = 0; o < object_material.size(); ++o) {
      object_batch[o] = material_batch[object_material[o]];
      batched = batched || object_batch[o] != kNoBatch;
    }
    if (!object_batch.empty() && std::all_of(object_batch.begin(), object_batch.end(),
                                             [&](std::uint32_t b) { return b == object_batch[0]; }))
      uniform_batch = object_batch[0];
  }

  bool occluded(const trace::Ray& r, Counters& c) const {
    ++c.shadow;
    return options.reference_traversal ? accel.occluded_binary(r) : accel.occluded(r);
  }

  bool intersect(trace::Ray& ray, Hit& hit, CullMode cull) const {
    return options.reference_traversal ? accel.intersect_binary(ray, hit, cull) : accel.intersect(ray, hit, cull);
  }

  // Whether a light sample reaches the side of the surface that n faces at all (else its term is 0
  // and no shadow ray is traced).
  static bool faces(const LightSample& ls, Vec3 n) { return !(ls.color == Color{} || dot(n, ls.l) <= 0); }

  // The shadow ray from p towards a light sample: it leaves the surface on the side the light is on.
  static trace::Ray shadow_ray(Vec3 p, Vec3 ng, const LightSample& ls) {
    const Vec3f from = trace::offset_ray_origin(to_float(p), to_float(dot(ng, ls.l) >= 0 ? ng : -ng));
    const bool finite = std::isfinite(ls.distance);
    const Vec3 dir = finite ? ls.l * ls.distance : ls.l;
    const double max_t = finite ? 1.0 - kShadowShortening : double(trace::kInfinity);
    return trace::Ray{from, to_float(dir), 0.0f, static_cast<float>(max_t)};
  }

  // Sample j of light li seen from p: the light itself, or point j of an area light's
  // light_samples[li] over its rectangle (colour / k each, the pattern from the pixel's seed).
  LightSample light_sample_at(std::size_t li, std::uint32_t j, Vec3 p, std::uint32_t seed) const {
    const Light& light = lights[li];
    if (light.type != LightType::Area) return light_sample(prepared_lights[li], p);
    const std::uint32_t k = light_samples[li];
    const Color color = light.color / double(k);
    const std::uint32_t pattern = trace::hash_combine(seed, static_cast<std::uint32_t>(li));
    const Vec2 uv = trace::cmj_sample(j, k, pattern);
    const Vec3 point = light.corner + light.edge1 * uv.x + light.edge2 * uv.y;
    return point_light_sample<double>(point, color, light.attenuation, p, light.area_normal());
  }

  // The light that reaches p from one point-like sample, unless something is in the way.
  template <ReflectionModel M>
  Color direct(const SurfaceParams<double>& s, const LightSample& ls, Vec3 p, Vec3 n, Vec3 ng, Vec3 v,
               Counters& c) const {
    if (!faces(ls, n)) return {};
    if (options.shadows && occluded(shadow_ray(p, ng, ls), c)) return {};
    return reflect_light<M>(s, ls, n, v);
  }

  // Σ over the lights (area lights sampled over their rectangle), shadowed.
  template <ReflectionModel M>
  Color direct_all(const SurfaceParams<double>& s, Vec3 p, Vec3 n, Vec3 ng, Vec3 v, std::uint32_t seed,
                   Counters& c) const {
    Color sum;
    for (std::size_t li = 0; li < lights.size(); ++li)
      for (std::uint32_t j = 0; j < light_samples[li]; ++j)
        sum += direct<M>(s, light_sample_at(li, j, p, seed), p, n, ng, v, c);
    return sum;
  }

  Color trace_secondary(Vec3f from, Vec3 dir, int depth, std::uint32_t seed, Counters& c) const {
    ++c.secondary;
    trace::Ray ray{from, to_float(dir), 0.0f, trace::kInfinity};
    Hit hit;
    if (!intersect(ray, hit, CullMode::Off)) return background;
    return shade(ray, hit, depth, trace::hash_combine(seed, 0x5eed0000u + static_cast<std::uint32_t>(depth)), c);
  }

  // A hit as shade sees it before its lights: the surface point, its material (textured, with the
  // mesh's tangent) and both normals turned toward the side the ray comes from.  `s` is the
  // material's own parameters, or `own` where a texel or a tangent changes them (no copy per hit
  // otherwise).
  struct ShadingPoint {
    SurfacePoint sp;
    std::uint32_t material = 0;
    const SurfaceParams<double>* s = nullptr;
    SurfaceParams<double> own;
    Vec3 p, d, v, ng, n;
    ShadingPoint() = default;
    ShadingPoint(const ShadingPoint&) = delete;  // (s may point at own)
    ShadingPoint& operator=(const ShadingPoint&) = delete;
  };

  void shading_point(const trace::Ray& ray, const Hit& hit, ShadingPoint& q) const {
    q.sp = accel.surface(ray, hit);
    const SurfacePoint& sp = q.sp;
    const std::uint32_t mi = q.material = object_material[sp.tag.object];
    q.s = &surface[mi];
    // A texture multiplies the colour O_d (ambient and diffuse parts) by the texel at (u, v)
    if (!textures[mi].empty() && sp.has_uv) {
      q.own = q.s->textured(to_color(textures[mi].sample(sp.uv.x, sp.uv.y)));
      q.s = &q.own;
    }
    // An anisotropic surface without a "tangent" of its own takes the mesh's u direction here.
    if (is_anisotropic(q.s->model) && sp.tangent != Vec3f{}) {
      q.own = q.s->with_point_tangent(to_double(sp.tangent));
      q.s = &q.own;
    }

    q.p = to_double(sp.position);
    q.d = normalize(to_double(ray.dir));
    q.v = -q.d;
    // Both normals turned toward the side the ray comes from: an open surface is lit on the side
    // that faces the eye, and inside a closed one (glass) the inner side faces the ray.
    q.ng = to_double(sp.geometric_normal);
    q.n = to_double(sp.shading_normal);
    if (dot(q.ng, q.v) < 0) {
      q.ng = -q.ng;
      q.n = -q.n;
    }
    if (dot(q.n, q.ng) <= 0) q.n = q.ng;  // an interpolated normal pointing into the surface
  }

  // The colour seen along `ray` at its hit: the local model plus the Whitted terms.
  Color shade(const trace::Ray& ray, const Hit& hit, int depth, std::uint32_t seed, Counters& c) const {
    ShadingPoint q;
    shading_point(ray, hit, q);
    // Baked radiance (a radiosity solution) is the light leaving the surface already: shown as it
    // is, unlit — no ambient, emission or shadow rays; the Whitted terms below still apply.
    const Color result = q.sp.has_radiance ? to_color(q.sp.radiance) : with_reflection_model(q.s->model, [&](auto model) {
      return q.s->ambient + q.s->emission + direct_all<decltype(model)::value>(*q.s, q.p, q.n, q.ng, q.v, seed, c);
    });
    return whitted(q, hit, result, depth, seed, c);
  }

  // `result` (the local model at q) plus the mirror and transmitted rays' colours, below max_depth.
  Color whitted(const ShadingPoint& q, const Hit& hit, Color result, int depth, std::uint32_t seed, Counters& c) const {
    if (depth >= options.max_depth) return result;
    const Material& m = materials[q.material];
    const Vec3 d = q.d, v = q.v, n = q.n, ng = q.ng;
    const Vec3f above = trace::offset_ray_origin(q.sp.position, to_float(ng));
    const Vec3f below = trace::offset_ray_origin(q.sp.position, to_float(-ng));
    // The mirror direction about n, or about the geometric normal where n would send it below.
    auto mirror = [&] {
      const Vec3 r = trace::reflect(d, n);
      return dot(r, ng) > 0 ? r : trace::reflect(d, ng);
    };
    if (m.reflect > 0) result += trace_secondary(above, mirror(), depth + 1, seed, c) * m.reflect;
    if (m.transmit > 0) {
      // Meeting the front (the side the normal points to) the ray enters the material.
      const double n1 = hit.front ? 1.0 : m.ior, n2 = hit.front ? m.ior : 1.0;
      std::optional<Vec3> t = trace::refract(d, n, n1 / n2);
      if (t && dot(*t, ng) >= 0) t = trace::refract(d, ng, n1 / n2);
      Color transmitted;
      if (!t) {
        transmitted = trace_secondary(above, mirror(), depth + 1, seed ^ 0x7u, c);  // total internal reflection
      } else {
        transmitted = trace_secondary(below, *t, depth + 1, seed ^ 0x7u, c);
        if (options.fresnel) {
          const double f = trace::fresnel_dielectric(dot(v, n), n1, n2);
          transmitted = transmitted * (1 - f) + trace_secondary(above, mirror(), depth + 1, seed ^ 0xbu, c) * f;
        }
      }
      result += transmitted * m.transmit;
    }
    return result;
  }

  // Tiles cover the rows [row0, row1) of the image; j is the image row, j − row0 the frame's.
  void render_tile(int tile, int row0, int row1, RayTraceFrame& frame, Counters& c) const {
    const int tiles_x = (width + kTile - 1) / kTile;
    const int x0 = (tile % tiles_x) * kTile, y0 = row0 + (tile / tiles_x) * kTile;
    const int x1 = std::min(width, x0 + kTile), y1 = std::min(row1, y0 + kTile);
    if (options.samples == 1 && !options.reference_primary_rays) render_centres(x0, x1, y0, y1, row0, frame, c);
    else render_samples(x0, x1, y0, y1, row0, frame, c);
  }

  // One ray per pixel, through its centre: the rays of a tile's row made at once (PrimaryRays::row,
  // incremental), shading only where they hit; a miss writes the background directly.  Every
  // value is the one render_samples gives with one sample (the sum of one term, divided by 1).
  // The default traversal takes the rays in packets (render_centre_packets); the reference
  // traversal one by one.
  void render_centres(int x0, int x1, int y0, int y1, int row0, RayTraceFrame& frame, Counters& c) const {
    Color miss_sum;
    miss_sum += background;
    const Color miss_px = miss_sum / 1.0;
    const Rgba miss{float(miss_px.r), float(miss_px.g), float(miss_px.b), 0.0f};
    if (!options.reference_traversal) {
      render_centre_packets(x0, x1, y0, y1, row0, miss, frame, c);
      c.primary += std::uint64_t(x1 - x0) * std::uint64_t(y1 - y0);
      return;
    }
    trace::Ray row_rays[kTile];
    for (int j = y0; j < y1; ++j) {
      Rgba* row = frame.color.row(j - row0);
      float* depth_row = options.keep_depth ? frame.depth.data() + std::size_t(j - row0) * std::size_t(width) : nullptr;
      rays.row(j, x0, x1 - x0, row_rays);
      for (int i = x0; i < x1; ++i) {
        trace::Ray& ray = row_rays[i - x0];
        Hit hit;
        if (!intersect(ray, hit, options.cull)) {
          row[i] = miss;
          if (depth_row) depth_row[i] = trace::kInfinity;
          continue;
        }
        shade_centre(i, j, ray, hit, row, depth_row, c);
      }
    }
    c.primary += std::uint64_t(x1 - x0) * std::uint64_t(y1 - y0);
  }

  // The colour of a pixel whose centre's ray hits (`ray` shortened to the hit), as render_centres
  // and render_samples give it with one sample, and its depth.
  void shade_centre(int i, int j, const trace::Ray& ray, const Hit& hit, Rgba* row, float* depth_row,
                    Counters& c) const {
    const std::uint32_t pixel = static_cast<std::uint32_t>(j) * static_cast<std::uint32_t>(width) + static_cast<std::uint32_t>(i);
    write_centre(i, ray, hit, shade(ray, hit, 0, centre_seed(pixel), c), row, depth_row);
  }

  // The seed of a pixel's one sample (render_samples's hash_combine(pattern, s) with s = 0).
  static std::uint32_t centre_seed(std::uint32_t pixel) { return trace::hash_combine(trace::hash32(pixel), 0u); }

  // A hit pixel's colour from its one sample's colour (the sum of one term, divided by 1), and its depth.
  void write_centre(int i, const trace::Ray& ray, const Hit& hit, Color shaded, Rgba* row, float* depth_row) const {
    Color sum;
    sum += shaded;
    const Color px = sum / 1.0;
    row[i] = {float(px.r), float(px.g), float(px.b), 1.0f};
    if (depth_row) depth_row[i] = static_cast<float>(rays.view_depth(ray, hit.t));
  }

  // shade at depth 0 for the hits `found` of a packet, each colour shade's bit for bit, with the
  // shadow rays traced in packets: for each light sample in turn a gather pass makes the shadow
  // rays of the hits it reaches (those facing it), SceneAccel::occluded8 traces them together
  // (each result occluded's), and a use pass adds each hit's term in shade's order (Σ over the
  // lights and samples, a blocked or facing-away sample adding 0, as direct returns).
  // (Made once per tile: default values per packet cost as much as a packet's shading.)
  struct PacketShading {
    ShadingPoint point[8];
    std::uint32_t seed[8];  // of the hits' pixels
    Color sum[8], out[8];
    LightSample light[8];
    trace::Ray shadow[8];
    int lane[8];
  };

  void shade_packet(const trace::Ray* ray, const Hit* hit, unsigned found, PacketShading& buf, Counters& c) const {
    ShadingPoint* q = buf.point;
    const std::uint32_t* seed = buf.seed;
    Color* sum = buf.sum;
    LightSample* ls = buf.light;
    trace::Ray* shadow = buf.shadow;
    int* lane = buf.lane;
    unsigned lit = 0;  // the hits that the lights shade (no baked radiance)
    for (unsigned m = found; m != 0; m &= m - 1) {
      const int k = std::countr_zero(m);
      shading_point(ray[k], hit[k], q[k]);
      sum[k] = Color{};
      if (!q[k].sp.has_radiance) lit |= 1u << k;
    }
    for (std::size_t li = 0; li < lights.size() && lit != 0; ++li)
      for (std::uint32_t j = 0; j < light_samples[li]; ++j) {
        unsigned reach = 0;
        int n = 0;
        for (unsigned m = lit; m != 0; m &= m - 1) {  // gather
          const int k = std::countr_zero(m);
          ls[k] = light_sample_at(li, j, q[k].p, seed[k]);
          if (!faces(ls[k], q[k].n)) continue;
          reach |= 1u << k;
          if (options.shadows) {
            lane[n] = k;
            shadow[n++] = shadow_ray(q[k].p, q[k].ng, ls[k]);
          }
        }
        if (n > 0) {
          c.shadow += std::uint64_t(n);
          for (unsigned b = accel.occluded8(shadow, n); b != 0; b &= b - 1) reach &= ~(1u << lane[std::countr_zero(b)]);
        }
        for (unsigned m = lit; m != 0; m &= m - 1) {  // use
          const int k = std::countr_zero(m);
          if (!(reach >> k & 1u)) {
            sum[k] += Color{};
            continue;
          }
          sum[k] += with_reflection_model(q[k].s->model, [&](auto model) {
            return reflect_light<decltype(model)::value>(*q[k].s, ls[k], q[k].n, q[k].v);
          });
        }
      }
    for (unsigned m = found; m != 0; m &= m - 1) {
      const int k = std::countr_zero(m);
      const Color local = q[k].sp.has_radiance ? to_color(q[k].sp.radiance) : q[k].s->ambient + q[k].s->emission + sum[k];
      buf.out[k] = options.max_depth > 0 ? whitted(q[k], hit[k], local, 0, seed[k], c) : local;  // (whitted's first test)
    }
  }

  // Whether no ray of the tile can hit anything: its cone (PrimaryRays::tile_cone) misses every
  // box of the BVH's top levels that it reaches, down to kCullLevels levels below the root (a box
  // contains everything below it; a leaf or the last level that the cone may meet decides "no").
  bool tile_misses_scene(int x0, int x1, int y0, int y1) const {
    constexpr int kCullLevels = 7;
    const std::vector<trace::BvhNode>& nodes = accel.bvh().nodes;
    if (nodes.empty()) return false;
    const trace::PrimaryRays::TileCone cone = rays.tile_cone(x0, x1, y0, y1);
    if (cone.planes == 0) return false;
    std::uint32_t stack[kCullLevels + 1];
    int level[kCullLevels + 1];
    stack[0] = 0;
    level[0] = 0;
    for (int n = 1; n > 0;) {  // depth first: at most one pending sibling per level
      --n;
      const trace::BvhNode& node = nodes[stack[n]];
      const int l = level[n];
      if (cone.misses(node.bounds)) continue;
      if (node.is_leaf() || l == kCullLevels) return false;
      stack[n] = node.index;
      level[n] = l + 1;
      stack[n + 1] = node.index + 1;
      level[n + 1] = l + 1;
      n += 2;
    }
    return true;
  }

  // render_centres's rays traced in packets of 4 × 2 pixels (SceneAccel::intersect8: each ray's
  // hit is intersect's, bit for bit), the tile's rays made two rows at a time.  A tile whose rays
  // certainly all miss (tile_misses_scene) is the background without making or tracing its rays:
  // each of them would miss (the reference traversal and the per-pixel path check this one).
  void render_centre_packets(int x0, int x1, int y0, int y1, int row0, Rgba miss, RayTraceFrame& frame,
                             Counters& c) const {
    if (tile_misses_scene(x0, x1, y0, y1)) {
      for (int j = y0; j < y1; ++j) {
        std::fill(frame.color.row(j - row0) + x0, frame.color.row(j - row0) + x1, miss);
        if (options.keep_depth) {
          float* depth_row = frame.depth.data() + std::size_t(j - row0) * std::size_t(width);
          std::fill(depth_row + x0, depth_row + x1, trace::kInfinity);
        }
      }
      return;
    }
    // The tile's rays made at once, in packet order (PrimaryRays::packets: each pair of rows in
    // blocks of 4 × 2, a last narrower block or single row as the packets take them)
    const int n = x1 - x0;
    // (left uninitialised: their default values would cost more than a tile's loop)
    UninitialisedLanes<trace::Ray, kTile * kTile> made_rays;
    UninitialisedLanes<Hit, 8> packet_hits;
    UninitialisedLanes<Rgba, 8> batch_pixels;
    trace::Ray* const made = made_rays.v;
    Hit* const hits = packet_hits.v;
    Rgba* const batch_out = batch_pixels.v;
    rays.packets(y0, y1 - y0, x0, n, made);
    MadeOnFirstUse<PacketShading> lazy_shading;  // for the first hit that the batched shading does not take
    trace::TriangleSurfaces8 surfaces;
    std::uint32_t batch_material[8];
    const std::uint32_t* lane_material = uniform_batch == kNoBatch ? batch_material : nullptr;
    for (int j = y0; j < y1; j += 2) {
      const int rows_n = std::min(2, y1 - j);
      Rgba* row[2] = {frame.color.row(j - row0), rows_n > 1 ? frame.color.row(j + 1 - row0) : nullptr};
      float* depth_row[2] = {nullptr, nullptr};
      if (options.keep_depth)
        for (int r = 0; r < rows_n; ++r) depth_row[r] = frame.depth.data() + std::size_t(j + r - row0) * std::size_t(width);
      trace::Ray* const pair = made + 2 * n * ((j - y0) / 2);
      for (int b = 0; b < n; b += 4) {
        const int cols = std::min(4, n - b), lanes = rows_n * cols;
        trace::Ray* const packet = pair + 2 * b;
        const unsigned found = accel.intersect8(packet, hits, lanes, options.cull);
        // The hits the batched shading takes (triangles of its materials), the others one by one
        unsigned lean = 0;
        if (batched && found != 0) {
          lean = accel.triangle_surfaces8(hits, found, batch.needs_positions(), surfaces);
          if (lane_material)
            for (unsigned m = lean; m != 0; m &= m - 1) {
              const int q = std::countr_zero(m);
              batch_material[q] = object_batch[accel.object_of(hits[q])];
              if (batch_material[q] == kNoBatch) lean &= ~(1u << q);
            }
          if (lean != 0) {
            c.batched += unsigned(std::popcount(lean));
            if (lean == 0xffu && !options.keep_depth) {  // a whole 4 × 2 block: straight into the image
              batch.shade8(packet, surfaces, lane_material, uniform_batch, lean, row[0] + x0 + b, row[1] + x0 + b);
              continue;
            }
            batch.shade8(packet, surfaces, lane_material, uniform_batch, lean, batch_out, batch_out + 4);
          }
        }
        const unsigned rest = found & ~lean;
        if (rest != 0) {
          PacketShading& shading = lazy_shading.get();
          for (unsigned m = rest; m != 0; m &= m - 1) {
            const int q = std::countr_zero(m), r = q / cols, k = q - r * cols;
            shading.seed[q] = centre_seed(static_cast<std::uint32_t>(j + r) * static_cast<std::uint32_t>(width) +
                                           static_cast<std::uint32_t>(x0 + b + k));
          }
          shade_packet(packet, hits, rest, shading, c);
        }
        for (int r = 0; r < rows_n; ++r)
          for (int k = 0; k < cols; ++k) {
            const int q = r * cols + k, i = x0 + b + k;
            if (lean >> q & 1u) {
              row[r][i] = batch_out[q];
              if (depth_row[r]) depth_row[r][i] = static_cast<float>(rays.view_depth(packet[q], hits[q].t));
            } else if (found >> q & 1u) {
              write_centre(i, packet[q], hits[q], lazy_shading.get().out[q], row[r], depth_row[r]);
            } else {
              row[r][i] = miss;
              if (depth_row[r]) depth_row[r][i] = trace::kInfinity;
            }
          }
      }
    }
  }

  // `samples` rays per pixel: through the centre for one, else stratified over the pixel's square
  // (and, for the depth, one more through the centre).  With reference_primary_rays, the rays of
  // Camera::ray_through.
  void render_samples(int x0, int x1, int y0, int y1, int row0, RayTraceFrame& frame, Counters& c) const {
    const auto n_samples = static_cast<std::uint32_t>(options.samples);
    auto ray_at = [&](double x, double y) { return options.reference_primary_rays ? rays.reference(x, y) : rays.at(x, y); };
    for (int j = y0; j < y1; ++j) {
      Rgba* row = frame.color.row(j - row0);
      const std::size_t frame_row = std::size_t(j - row0) * std::size_t(width);
      for (int i = x0; i < x1; ++i) {
        const std::uint32_t pixel = static_cast<std::uint32_t>(j) * static_cast<std::uint32_t>(width) + static_cast<std::uint32_t>(i);
        const std::uint32_t pattern = trace::hash32(pixel);
        Color sum;
        int hits = 0;
        float depth = trace::kInfinity;
        for (std::uint32_t s = 0; s < n_samples; ++s) {
          const Vec2 o = n_samples == 1 ? Vec2{0.5, 0.5} : trace::cmj_sample(s, n_samples, pattern);
          trace::Ray ray = ray_at(i + o.x, j + o.y);
          ++c.primary;
          Hit hit;
          if (!intersect(ray, hit, options.cull)) {
            sum += background;
            continue;
          }
          ++hits;
          if (n_samples == 1) depth = static_cast<float>(rays.view_depth(ray, hit.t));
          sum += shade(ray, hit, 0, trace::hash_combine(pattern, s), c);
        }
        if (options.keep_depth && n_samples > 1) {
          // The depth of a pixel is that of the surface its centre sees
          trace::Ray ray = ray_at(i + 0.5, j + 0.5);
          ++c.primary;
          Hit hit;
          if (intersect(ray, hit, options.cull)) depth = static_cast<float>(rays.view_depth(ray, hit.t));
        }
        const Color px = sum / double(n_samples);
        row[i] = {float(px.r), float(px.g), float(px.b), float(hits) / float(n_samples)};
        if (options.keep_depth) frame.depth[frame_row + std::size_t(i)] = depth;
      }
    }
  }

  void render(RayTraceFrame& frame, RowRange rows) {
    const int row0 = rows.begin, row1 = rows.last(height);
    if (row0 < 0 || row0 >= row1 || row1 > height)
      fail_field("rows", std::to_string(row0) + ".." + std::to_string(row1) + " is not a range of rows of an image " +
                             std::to_string(height) + " high");
    const int rows_n = row1 - row0;
    if (frame.color.width() != width || frame.color.height() != rows_n) frame.color = Image(width, rows_n);
    frame.first_row = row0;
    // Every pixel (and depth) is written once by its tile: no clearing, and a frame of the same
    // size is reused as it is.
    if (options.keep_depth) frame.depth.resize(std::size_t(width) * std::size_t(rows_n));
    else frame.depth.clear();
    const int tiles_x = (width + kTile - 1) / kTile;
    const int tiles = tiles_x * ((rows_n + kTile - 1) / kTile);
    std::vector<Counters> counters(static_cast<std::size_t>(pool.size()));
    pool.parallel_for(static_cast<std::size_t>(tiles), [&](std::size_t tile, int worker) {
      render_tile(static_cast<int>(tile), row0, row1, frame, counters[static_cast<std::size_t>(worker)]);
      if (options.progress) {
        const int x0 = (static_cast<int>(tile) % tiles_x) * kTile, y0 = (static_cast<int>(tile) / tiles_x) * kTile;
        options.progress(std::size_t(std::min(kTile, width - x0)) * std::size_t(std::min(kTile, rows_n - y0)));
      }
    });
    stats.primary_rays = stats.shadow_rays = stats.secondary_rays = stats.batched_hits = 0;
    for (const Counters& c : counters) {
      stats.batched_hits += c.batched;
      stats.primary_rays += c.primary;
      stats.shadow_rays += c.shadow;
      stats.secondary_rays += c.secondary;
    }
    stats.tiles = tiles;
  }
};

RayTracer::RayTracer(const Scene& scene, const RayTraceOptions& options) : impl_(std::make_unique<Impl>(scene, options)) {}
RayTracer::~RayTracer() = default;
RayTracer::RayTracer(RayTracer&&) noexcept = default;
RayTracer& RayTracer::operator=(RayTracer&&) noexcept = default;

void RayTracer::render(RayTraceFrame& frame) { impl_->render(frame, impl_->options.rows); }
RayTraceFrame RayTracer::render() {
  RayTraceFrame f;
  impl_->render(f, impl_->options.rows);
  return f;
}
void RayTracer::render_rows(RayTraceFrame& frame, RowRange rows) { impl_->render(frame, rows); }
const RayTraceStats& RayTracer::stats() const { return impl_->stats; }
int RayTracer::width() const { return impl_->width; }
int RayTracer::height() const { return impl_->height; }

RayTraceFrame render_raytrace(const Scene& scene, const RayTraceOptions& options, RayTraceStats* stats) {
  RayTracer tracer(scene, options);
  RayTraceFrame frame = tracer.render();
  if (stats) *stats = tracer.stats();
  return frame;
}

}  // namespace softgfx
