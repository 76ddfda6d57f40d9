// softgfx's BVH and Embree 3 side by side on identical rays: the primary rays of a scene (one
// through each pixel centre), nearest hit only.  Reports the build time of each (median over the
// runs), the throughput of softgfx's single rays and of Embree's rtcIntersect1 on 1 and 2
// threads, Embree's 8- and 16-wide packets (rtcIntersect8/16 on 4×2 and 4×4 pixel blocks, one
// thread) for reference, and how far softgfx's hit distances are from Embree's.  Also the split of
// softgfx's own frame: RayTracer::render (max_depth 0, no shadows, 1 thread: rays, traversal,
// shading of the hits, the image) against the traversal alone of the same rays (the renderer's
// rays, clipped to near/far, back faces of closed objects culled, made beforehand), interleaved,
// and the same frame with shadows (the renderer's shadow rays towards the scene's lights).
// Also the binary BVH's traversal against the 4-wide one on the same rays, and shadow rays
// (any hit) towards one light against Embree's rtcOccluded1.
//   trace_vs_embree SCENE.json [--runs N] [--json] [--view-turn AZ,EL,ZOOM,PAN_X,PAN_Y]
//   trace_vs_embree SCENE.json --count KIND     (one pass of one query kind, for callgrind)
//   trace_vs_embree SCENE.json --count-frame [shadows]   (one RayTracer frame of that size, for callgrind)
// SCENE may be a built-in scene's name; --view-turn (given before --count / --count-frame) turns
// its camera as `softgfx render --view-turn` does (a view that the scene fills).
#include <embree3/rtcore.h>

#include <algorithm>
#include <array>
#include <atomic>
#include <bit>
#include <chrono>
#include <cmath>
#include <cstring>
#include <functional>
#include <iostream>
#include <limits>
#include <thread>

#include <nlohmann/json.hpp>

#include "bench_scene.h"

#include <softgfx/trace/primary_rays.h>
#include <softgfx/trace/ray_tracer.h>
#include <softgfx/trace/scene_accel.h>

namespace {

using namespace softgfx;
using Clock = std::chrono::steady_clock;

double ms_since(Clock::time_point t0) { return std::chrono::duration<double, std::milli>(Clock::now() - t0).count(); }

double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  const std::size_t n = v.size();
  return n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

// Runs body(first_row, last_row) over bands of rows on `threads` threads (dynamic scheduling).
void parallel_rows(int height, int threads, const std::function<void(int, int)>& body) {
  constexpr int kBand = 8;
  std::atomic<int> next{0};
  auto worker = [&] {
    for (;;) {
      const int j0 = next.fetch_add(kBand);
      if (j0 >= height) return;
      body(j0, std::min(height, j0 + kBand));
    }
  };
  std::vector<std::thread> pool;
  for (int t = 1; t < threads; ++t) pool.emplace_back(worker);
  worker();
  for (auto& t : pool) t.join();
}

// One frame of nearest-hit queries on `threads` threads; returns its time and fills t_out.
double frame(const bench::BenchScene& s, int threads, std::vector<float>& t_out,
             const std::function<float(std::size_t)>& trace_one) {
  const auto t0 = Clock::now();
  parallel_rows(s.height, threads, [&](int j0, int j1) {
    for (std::size_t k = std::size_t(j0) * s.width; k < std::size_t(j1) * s.width; ++k) t_out[k] = trace_one(k);
  });
  return ms_since(t0);
}

// One frame of softgfx's packets (SceneAccel::intersect8 on 4 × 2 pixel blocks, as the renderer
// traces them) on `threads` threads; fills t_out.
double packet_frame(const trace::SceneAccel& accel, const bench::BenchScene& s, const std::vector<trace::Ray>& rays,
                    int threads, std::vector<float>& t_out, CullMode cull = CullMode::Off) {
  const auto t0 = Clock::now();
  parallel_rows((s.height + 1) / 2, threads, [&](int b0, int b1) {
    for (int j = 2 * b0; j < std::min(s.height, 2 * b1); j += 2) {
      const int rows_n = std::min(2, s.height - j);
      for (int i = 0; i < s.width; i += 4) {
        const int cols = std::min(4, s.width - i);
        trace::Ray p[8];
        trace::Hit h[8];
        for (int r = 0; r < rows_n; ++r)
          for (int k = 0; k < cols; ++k) p[r * cols + k] = rays[std::size_t(j + r) * s.width + std::size_t(i + k)];
        const unsigned found = accel.intersect8(p, h, rows_n * cols, cull);
        for (int r = 0; r < rows_n; ++r)
          for (int k = 0; k < cols; ++k)
            t_out[std::size_t(j + r) * s.width + std::size_t(i + k)] = found >> (r * cols + k) & 1u ? h[r * cols + k].t : trace::kInfinity;
      }
    }
  });
  return ms_since(t0);
}

// --- softgfx ----------------------------------------------------------------------------------

// The nearest hit of `r` among all of the scene's triangles in double precision (Möller–Trumbore
// with edge hits counted), or infinity: the referee where softgfx's and Embree's distances differ
// by more than the agreement bound (each is a float test, and at an edge either may slip through).
double exact_nearest_hit(const bench::BenchScene& s, const trace::Ray& r) {
  using D3 = std::array<double, 3>;
  const auto d3 = [](Vec3f v) { return D3{v.x, v.y, v.z}; };
  const auto minus = [](const D3& p, const D3& q) { return D3{p[0] - q[0], p[1] - q[1], p[2] - q[2]}; };
  const auto cross = [](const D3& p, const D3& q) {
    return D3{p[1] * q[2] - p[2] * q[1], p[2] * q[0] - p[0] * q[2], p[0] * q[1] - p[1] * q[0]};
  };
  const auto dot = [](const D3& p, const D3& q) { return p[0] * q[0] + p[1] * q[1] + p[2] * q[2]; };
  const D3 o = d3(r.org), d = d3(r.dir);
  double best = std::numeric_limits<double>::infinity();
  for (std::size_t i = 0; i < s.triangles(); ++i) {
    const D3 a = d3(s.vertices[3 * i]);
    const D3 e1 = minus(d3(s.vertices[3 * i + 1]), a), e2 = minus(d3(s.vertices[3 * i + 2]), a);
    const D3 p = cross(d, e2);
    const double det = dot(e1, p);
    if (det == 0) continue;
    const D3 tv = minus(o, a);
    const double u = dot(tv, p) / det;
    if (u < 0 || u > 1) continue;
    const D3 q = cross(tv, e1);
    const double v = dot(d, q) / det;
    if (v < 0 || u + v > 1) continue;
    const double t = dot(e2, q) / det;
    if (t > r.tmin && t < best) best = t;
  }
  return best;
}

trace::SceneAccel build_softgfx(const bench::BenchScene& s, int runs, double& build_ms) {
  std::vector<double> builds;
  trace::SceneAccel accel;
  for (int r = 0; r < runs; ++r) {
    trace::SceneGeometry geo;
    for (std::size_t k = 0; k < s.triangles(); ++k)
      geo.add_triangle(s.vertices[3 * k], s.vertices[3 * k + 1], s.vertices[3 * k + 2], {});
    accel = {};  // the previous build freed outside the clock, as Embree's rtcReleaseScene is
    const auto t0 = Clock::now();
    accel = trace::SceneAccel(std::move(geo));
    builds.push_back(ms_since(t0));
  }
  build_ms = median(builds);
  return accel;
}

// --- Embree -----------------------------------------------------------------------------------

void set_ray(RTCRayHit& rh, const trace::Ray& r) {
  rh.ray.org_x = r.org.x;
  rh.ray.org_y = r.org.y;
  rh.ray.org_z = r.org.z;
  rh.ray.dir_x = r.dir.x;
  rh.ray.dir_y = r.dir.y;
  rh.ray.dir_z = r.dir.z;
  rh.ray.tnear = r.tmin;
  rh.ray.tfar = r.tmax;
  rh.ray.time = 0;
  rh.ray.mask = 0xffffffffu;
  rh.ray.id = 0;
  rh.ray.flags = 0;
  rh.hit.geomID = RTC_INVALID_GEOMETRY_ID;
  rh.hit.instID[0] = RTC_INVALID_GEOMETRY_ID;
}

template <typename Packet>
void set_packet(Packet& p, int lane, const trace::Ray& r) {
  p.ray.org_x[lane] = r.org.x;
  p.ray.org_y[lane] = r.org.y;
  p.ray.org_z[lane] = r.org.z;
  p.ray.dir_x[lane] = r.dir.x;
  p.ray.dir_y[lane] = r.dir.y;
  p.ray.dir_z[lane] = r.dir.z;
  p.ray.tnear[lane] = r.tmin;
  p.ray.tfar[lane] = r.tmax;
  p.ray.time[lane] = 0;
  p.ray.mask[lane] = 0xffffffffu;
  p.ray.id[lane] = 0;
  p.ray.flags[lane] = 0;
  p.hit.geomID[lane] = RTC_INVALID_GEOMETRY_ID;
  p.hit.instID[0][lane] = RTC_INVALID_GEOMETRY_ID;
}

// One frame of packets of N = BW×BH rays over pixel blocks, on one thread.
template <int N, int BW, int BH, typename Packet, typename Fn>
double embree_packet_frame(RTCScene scene, const bench::BenchScene& s, const std::vector<trace::Ray>& rays,
                           Fn intersect) {
  const auto t0 = Clock::now();
  for (int j0 = 0; j0 < s.height; j0 += BH)
    for (int i0 = 0; i0 < s.width; i0 += BW) {
      alignas(64) Packet p;
      alignas(64) int valid[N];
      for (int lane = 0; lane < N; ++lane) {
        const int i = i0 + lane % BW, j = j0 + lane / BW;
        valid[lane] = (i < s.width && j < s.height) ? -1 : 0;
        set_packet(p, lane, rays[std::size_t(std::min(j, s.height - 1)) * s.width + std::min(i, s.width - 1)]);
      }
      RTCIntersectContext ctx;
      rtcInitIntersectContext(&ctx);
      intersect(valid, scene, &ctx, &p);
    }
  return ms_since(t0);
}

RTCScene build_embree(RTCDevice device, const bench::BenchScene& s, int runs, double& build_ms) {
  std::vector<double> builds;
  RTCScene scene = nullptr;
  for (int r = 0; r < runs; ++r) {
    if (scene) rtcReleaseScene(scene);
    scene = rtcNewScene(device);
    RTCGeometry geom = rtcNewGeometry(device, RTC_GEOMETRY_TYPE_TRIANGLE);
    auto* v = static_cast<float*>(rtcSetNewGeometryBuffer(geom, RTC_BUFFER_TYPE_VERTEX, 0, RTC_FORMAT_FLOAT3,
                                                          3 * sizeof(float), s.vertices.size()));
    auto* idx = static_cast<unsigned*>(rtcSetNewGeometryBuffer(geom, RTC_BUFFER_TYPE_INDEX, 0, RTC_FORMAT_UINT3,
                                                               3 * sizeof(unsigned), s.triangles()));
    for (std::size_t k = 0; k < s.vertices.size(); ++k) {
      v[3 * k] = s.vertices[k].x;
      v[3 * k + 1] = s.vertices[k].y;
      v[3 * k + 2] = s.vertices[k].z;
      idx[k] = static_cast<unsigned>(k);
    }
    rtcCommitGeometry(geom);
    rtcAttachGeometry(scene, geom);
    rtcReleaseGeometry(geom);
    const auto t0 = Clock::now();
    rtcCommitScene(scene);
    builds.push_back(ms_since(t0));
  }
  build_ms = median(builds);
  return scene;
}

struct Results {
  double build_ms[2] = {0, 0};  // softgfx, Embree
  double single_ms[2][2] = {};  // [softgfx (4-wide BVH), Embree][1 thread, 2 threads]
  double binary_ms[2] = {};     // softgfx's binary BVH traversal, [1 thread, 2 threads]
  double packets_ms[2] = {};    // softgfx's 8-ray packets (intersect8 on 4×2 blocks), [1 thread, 2 threads]
  double packet8_ms = 0, packet16_ms = 0;
  // Shadow rays towards one point light from the hit points: [binary, 4-wide, Embree rtcOccluded1,
  // softgfx's packets of 8 consecutive rays (occluded8)][1 thread, 2 threads]
  double shadow_ms[4][2] = {};
  std::size_t shadow_rays = 0, shadow_disagreements = 0;
};

// One shadow ray from each hit point (the point along the primary ray at softgfx's t) towards a
// point light above the scene (at a fixed place relative to the bounding box of the triangles),
// over t in [1e-3, 1 − 1e-3] of the segment: the same rays for softgfx and Embree.
std::vector<trace::Ray> shadow_rays(const bench::BenchScene& s, const std::vector<trace::Ray>& primary,
                                    const std::vector<float>& t) {
  trace::Aabb box;
  for (Vec3f v : s.vertices) box.extend(v);
  const Vec3f e = box.extent();
  const Vec3f light = box.center() + Vec3f{0.3f, 1.0f, 0.5f} * std::max({e.x, e.y, e.z});
  std::vector<trace::Ray> out;
  for (std::size_t k = 0; k < primary.size(); ++k) {
    if (!std::isfinite(t[k])) continue;
    const Vec3f p = primary[k].at(t[k]);
    out.push_back({p, light - p, 1e-3f, 1.0f - 1e-3f});
  }
  return out;
}

// A frame of shadow rays split into bands over `threads` threads; fills blocked.
double shadow_frame(std::size_t n, int threads, std::vector<char>& blocked, const std::function<bool(std::size_t)>& test) {
  const auto t0 = Clock::now();
  constexpr int kBand = 4096;
  parallel_rows(int((n + kBand - 1) / kBand), threads, [&](int b0, int b1) {
    for (std::size_t k = std::size_t(b0) * kBand; k < std::min(n, std::size_t(b1) * kBand); ++k) blocked[k] = test(k);
  });
  return ms_since(t0);
}

// Both are measured in the same loop, a frame of each in turn, so a change in the machine's load
// during the run affects both alike.
Results run_both(const bench::BenchScene& s, const std::vector<trace::Ray>& rays, int runs, std::vector<float>& t_ours,
                 std::vector<float>& t_embree, trace::AccelStats& stats) {
  Results res;
  const trace::SceneAccel accel = build_softgfx(s, runs, res.build_ms[0]);
  stats = accel.stats();
  RTCDevice device = rtcNewDevice("threads=1");
  RTCScene scene = build_embree(device, s, runs, res.build_ms[1]);

  auto ours = [&](std::size_t k) {
    trace::Ray ray = rays[k];
    trace::Hit hit;
    return accel.intersect(ray, hit) ? hit.t : trace::kInfinity;
  };
  auto binary = [&](std::size_t k) {
    trace::Ray ray = rays[k];
    trace::Hit hit;
    return accel.intersect_binary(ray, hit) ? hit.t : trace::kInfinity;
  };
  auto embree = [&](std::size_t k) {
    RTCIntersectContext ctx;
    rtcInitIntersectContext(&ctx);
    RTCRayHit rh;
    set_ray(rh, rays[k]);
    rtcIntersect1(scene, &ctx, &rh);
    return rh.hit.geomID != RTC_INVALID_GEOMETRY_ID ? rh.ray.tfar : trace::kInfinity;
  };
  t_ours.assign(rays.size(), trace::kInfinity);
  t_embree.assign(rays.size(), trace::kInfinity);
  std::vector<float> t_binary(rays.size(), trace::kInfinity), t_packets(rays.size(), trace::kInfinity);
  std::vector<double> times[2][2], bin[2], pk[2], p8, p16;
  for (int r = 0; r < runs; ++r) {
    for (int threads : {1, 2}) {
      bin[threads - 1].push_back(frame(s, threads, t_binary, binary));
      pk[threads - 1].push_back(packet_frame(accel, s, rays, threads, t_packets));
      times[0][threads - 1].push_back(frame(s, threads, t_ours, ours));
      times[1][threads - 1].push_back(frame(s, threads, t_embree, embree));
    }
    p8.push_back(embree_packet_frame<8, 4, 2, RTCRayHit8>(scene, s, rays, rtcIntersect8));
    p16.push_back(embree_packet_frame<16, 4, 4, RTCRayHit16>(scene, s, rays, rtcIntersect16));
  }
  for (int w = 0; w < 2; ++w)
    for (int t = 0; t < 2; ++t) res.single_ms[w][t] = median(times[w][t]);
  res.packet8_ms = median(p8);
  res.packet16_ms = median(p16);
  for (int t = 0; t < 2; ++t) res.binary_ms[t] = median(bin[t]);
  for (int t = 0; t < 2; ++t) res.packets_ms[t] = median(pk[t]);
  for (std::size_t k = 0; k < rays.size(); ++k)
    if (std::memcmp(&t_binary[k], &t_ours[k], sizeof(float)) != 0 || std::memcmp(&t_packets[k], &t_ours[k], sizeof(float)) != 0) {
      std::cerr << "trace_vs_embree: the binary, 4-wide and packet traversals differ at ray " << k << "\n";
      std::exit(1);
    }

  // Shadow rays (any hit), interleaved the same way
  const std::vector<trace::Ray> shadow = shadow_rays(s, rays, t_ours);
  res.shadow_rays = shadow.size();
  auto occ_binary = [&](std::size_t k) { return accel.occluded_binary(shadow[k]); };
  auto occ_wide = [&](std::size_t k) { return accel.occluded(shadow[k]); };
  auto occ_embree = [&](std::size_t k) {
    RTCIntersectContext ctx;
    rtcInitIntersectContext(&ctx);
    RTCRayHit rh;
    set_ray(rh, shadow[k]);
    rtcOccluded1(scene, &ctx, &rh.ray);
    return rh.ray.tfar < 0;  // Embree sets tfar to −inf for an occluded ray
  };
  std::vector<char> blocked[4];
  for (auto& b : blocked) b.assign(shadow.size(), 0);
  std::vector<double> st[4][2];
  const std::function<bool(std::size_t)> occ[3] = {occ_binary, occ_wide, occ_embree};
  // Packets of 8 consecutive shadow rays (neighbouring pixels' hits towards the one light)
  auto occ_packets = [&](int threads) {
    constexpr std::size_t kBand = 4096;
    const std::size_t n = shadow.size();
    const auto t0 = Clock::now();
    parallel_rows(int((n + kBand - 1) / kBand), threads, [&](int b0, int b1) {
      for (std::size_t k = std::size_t(b0) * kBand; k < std::min(n, std::size_t(b1) * kBand); k += 8) {
        const int m = int(std::min<std::size_t>(8, std::min(n, std::size_t(b1) * kBand) - k));
        const unsigned b = accel.occluded8(&shadow[k], m);
        for (int q = 0; q < m; ++q) blocked[3][k + std::size_t(q)] = char(b >> q & 1u);
      }
    });
    return ms_since(t0);
  };
  for (int r = 0; r < runs; ++r)
    for (int threads : {1, 2}) {
      for (int v = 0; v < 3; ++v) st[v][threads - 1].push_back(shadow_frame(shadow.size(), threads, blocked[v], occ[v]));
      st[3][threads - 1].push_back(occ_packets(threads));
    }
  for (int v = 0; v < 4; ++v)
    for (int t = 0; t < 2; ++t) res.shadow_ms[v][t] = median(st[v][t]);
  for (std::size_t k = 0; k < shadow.size(); ++k) {
    if (blocked[0][k] != blocked[1][k] || blocked[3][k] != blocked[1][k]) {
      std::cerr << "trace_vs_embree: binary, 4-wide and packet occlusion differ at shadow ray " << k << "\n";
      std::exit(1);
    }
    res.shadow_disagreements += blocked[1][k] != blocked[2][k];
  }
  rtcReleaseScene(scene);
  rtcReleaseDevice(device);
  return res;
}

// The renderer's frame against the traversal of its rays, a run of each in turn (medians), and
// the frame's other parts measured alone in the same loop: the rays made tile by tile as the
// renderer makes them (PrimaryRays::packets into a 256-ray buffer), and writing every pixel of
// the image and the depth buffer once.  Shading is what is left: frame − rays − traversal − write.
struct FrameSplit {
  // traversal: the renderer's packets (4 × 2 blocks of each 16 × 16 tile); single_ms: the same rays one by one
  double frame_ms = 0, traversal_ms = 0, rays_ms = 0, write_ms = 0, single_ms = 0;
  double frame_2t_ms = 0;  // RayTracer::render on 2 threads
  // RayTracer::render with shadows (1 thread, max depth 0: the shadow rays of its hits towards the
  // scene's lights, in packets), and how many shadow rays it traced
  double shadows_frame_ms = 0;
  std::uint64_t shadows_frame_rays = 0;
  std::uint64_t batched_hits = 0;  // of the frame without shadows: hits shaded eight at a time
  double shading_ms() const { return frame_ms - traversal_ms - rays_ms - write_ms; }
};

FrameSplit frame_vs_traversal(const Scene& scene, int runs) {
  RayTraceOptions o;
  o.max_depth = 0;
  o.shadows = false;
  o.threads = 1;
  RayTracer tracer(scene, o);
  const int w = tracer.width(), h = tracer.height();
  const trace::SceneAccel accel(trace::scene_geometry(scene), o.bvh);
  const trace::PrimaryRays primary(camera_for(scene, w, h), w, h);
  std::vector<trace::Ray> rays(std::size_t(w) * std::size_t(h));
  for (int j = 0; j < h; ++j) primary.row(j, 0, w, rays.data() + std::size_t(j) * std::size_t(w));
  RayTraceOptions o2 = o;
  o2.threads = 2;
  RayTracer tracer2(scene, o2);
  RayTraceOptions o3 = o;
  o3.shadows = true;
  RayTracer tracer3(scene, o3);
  RayTraceFrame frame, frame2, frame3;
  tracer.render(frame);  // the image allocated once, as with --repeat
  tracer2.render(frame2);
  tracer3.render(frame3);
  std::vector<float> depth(std::size_t(w) * std::size_t(h));
  std::vector<double> f, t, g, wr, t1, f2, f3;
  std::size_t hits = 0;
  double checksum = 0;
  constexpr int kTileSide = 16;  // the renderer's tile
  for (int r = 0; r < runs; ++r) {
    auto t0 = Clock::now();
    tracer.render(frame);
    f.push_back(ms_since(t0));
    t0 = Clock::now();
    tracer2.render(frame2);
    f2.push_back(ms_since(t0));
    t0 = Clock::now();
    tracer3.render(frame3);
    f3.push_back(ms_since(t0));
    t0 = Clock::now();
    for (const trace::Ray& ray0 : rays) {
      trace::Ray ray = ray0;
      trace::Hit hit;
      hits += accel.intersect(ray, hit, o.cull);
    }
    t1.push_back(ms_since(t0));
    t0 = Clock::now();
    for (int y0 = 0; y0 < h; y0 += kTileSide)
      for (int x0 = 0; x0 < w; x0 += kTileSide)
        for (int j = y0; j < std::min(h, y0 + kTileSide); j += 2) {
          const int rows_n = std::min(2, std::min(h, y0 + kTileSide) - j), n = std::min(kTileSide, w - x0);
          for (int b = 0; b < n; b += 4) {
            const int cols = std::min(4, n - b);
            trace::Ray p[8];
            trace::Hit ph[8];
            for (int r2 = 0; r2 < rows_n; ++r2)
              for (int k = 0; k < cols; ++k) p[r2 * cols + k] = rays[std::size_t(j + r2) * std::size_t(w) + std::size_t(x0 + b + k)];
            hits += std::popcount(accel.intersect8(p, ph, rows_n * cols, o.cull));
          }
        }
    t.push_back(ms_since(t0));
    t0 = Clock::now();
    std::vector<trace::Ray> buf(kTileSide * kTileSide);
    for (int y0 = 0; y0 < h; y0 += kTileSide)
      for (int x0 = 0; x0 < w; x0 += kTileSide) {
        const int n = std::min(kTileSide, w - x0), rows_n = std::min(kTileSide, h - y0);
        primary.packets(y0, rows_n, x0, n, buf.data());
        checksum += buf[0].tmax;  // (> 0: every ray ends at the far plane)
      }
    g.push_back(ms_since(t0));
    t0 = Clock::now();
    const Rgba px{float(r), 0.5f, 0.25f, 1.0f};
    for (int y0 = 0; y0 < h; y0 += kTileSide)
      for (int x0 = 0; x0 < w; x0 += kTileSide)
        for (int j = y0; j < std::min(h, y0 + kTileSide); ++j) {
          Rgba* row = frame.color.row(j);
          float* drow = depth.data() + std::size_t(j) * std::size_t(w);
          for (int i = x0; i < std::min(w, x0 + kTileSide); ++i) {
            row[i] = px;
            drow[i] = trace::kInfinity;
          }
        }
    wr.push_back(ms_since(t0));
  }
  if (hits == 0 || checksum == 0 || frame.color.row(0)[0].g != 0.5f || depth[0] != trace::kInfinity)
    std::cerr << "(no hits)\n";
  FrameSplit split{median(f), median(t), median(g), median(wr), median(t1)};
  split.frame_2t_ms = median(f2);
  split.shadows_frame_ms = median(f3);
  split.shadows_frame_rays = tracer3.stats().shadow_rays;
  split.batched_hits = tracer.stats().batched_hits;
  return split;
}

// One pass of one kind of query over the rays of a quarter-size image (for instruction counts:
// `valgrind --tool=callgrind trace_vs_embree SCENE --count KIND`, less the count of KIND none,
// which builds, makes the rays and traces the shadow rays' primary hits just the same).
int count_mode(const Scene& source, const std::string& kind) {
  bench::BenchScene s = bench::load_bench_scene(source);
  s.width /= 4;
  s.height /= 4;
  const std::vector<trace::Ray> rays = bench::primary_rays(s);
  double unused_ms;
  trace::SceneAccel accel = build_softgfx(s, 1, unused_ms);
  RTCDevice device = rtcNewDevice("threads=1");
  RTCScene scene = build_embree(device, s, 1, unused_ms);
  std::vector<float> t(rays.size());
  for (std::size_t k = 0; k < rays.size(); ++k) {
    trace::Ray ray = rays[k];
    trace::Hit hit;
    t[k] = accel.intersect(ray, hit) ? hit.t : trace::kInfinity;
  }
  const std::vector<trace::Ray> shadow = shadow_rays(s, rays, t);
  std::size_t found = 0;
  // KIND-1: the same query with the leaves' triangles tested one at a time
  std::string query = kind;
  if (query.size() > 2 && query.ends_with("-1")) {
    accel.use_four_wide_leaves(false);
    query.resize(query.size() - 2);
  }
  RTCIntersectContext ctx;
  rtcInitIntersectContext(&ctx);
  if (query == "binary" || query == "wide") {
    for (const trace::Ray& r : rays) {
      trace::Ray ray = r;
      trace::Hit hit;
      found += query == "binary" ? accel.intersect_binary(ray, hit) : accel.intersect(ray, hit);
    }
  } else if (query == "packets") {
    for (int j = 0; j < s.height; j += 2)
      for (int i = 0; i < s.width; i += 4) {
        const int rows_n = std::min(2, s.height - j), cols = std::min(4, s.width - i);
        trace::Ray p[8];
        trace::Hit h[8];
        for (int r2 = 0; r2 < rows_n; ++r2)
          for (int k = 0; k < cols; ++k) p[r2 * cols + k] = rays[std::size_t(j + r2) * s.width + std::size_t(i + k)];
        found += std::size_t(std::popcount(accel.intersect8(p, h, rows_n * cols)));
      }
  } else if (query == "shadow-packets") {
    for (std::size_t k = 0; k < shadow.size(); k += 8)
      found += std::size_t(std::popcount(accel.occluded8(&shadow[k], int(std::min<std::size_t>(8, shadow.size() - k)))));
  } else if (query == "embree") {
    for (const trace::Ray& r : rays) {
      RTCRayHit rh;
      set_ray(rh, r);
      rtcIntersect1(scene, &ctx, &rh);
      found += rh.hit.geomID != RTC_INVALID_GEOMETRY_ID;
    }
  } else if (query == "shadow-binary" || query == "shadow-wide") {
    for (const trace::Ray& r : shadow) found += query == "shadow-binary" ? accel.occluded_binary(r) : accel.occluded(r);
  } else if (query == "shadow-embree") {
    for (const trace::Ray& r : shadow) {
      RTCRayHit rh;
      set_ray(rh, r);
      rtcOccluded1(scene, &ctx, &rh.ray);
      found += rh.ray.tfar < 0;
    }
  } else if (query != "none") {
    std::cerr << "trace_vs_embree: --count takes none, binary, wide, packets, embree, shadow-binary, shadow-wide,"
                 " shadow-packets or shadow-embree"
                 " (binary and wide also as KIND-1: one triangle at a time)\n";
    return 2;
  }
  std::printf("%s: %zu primary rays, %zu shadow rays, %zu found\n", kind.c_str(), rays.size(), shadow.size(), found);
  rtcReleaseScene(scene);
  rtcReleaseDevice(device);
  return 0;
}

// One RayTracer frame of a quarter-size image (1 thread, max depth 0, shadows as asked), for
// callgrind's inclusive counts of its parts (PrimaryRays::row, SceneAccel::intersect, shade).
int count_frame(const Scene& scene, bool shadows) {
  RayTraceOptions o;
  o.width = scene.image.width / 4;
  o.height = scene.image.height / 4;
  o.max_depth = 0;
  o.shadows = shadows;
  o.threads = 1;
  RayTracer tracer(scene, o);
  const RayTraceFrame frame = tracer.render();
  std::printf("frame: %dx%d, %llu primary rays, %llu shadow rays, %llu hits shaded in batches\n", o.width, o.height,
              static_cast<unsigned long long>(tracer.stats().primary_rays),
              static_cast<unsigned long long>(tracer.stats().shadow_rays),
              static_cast<unsigned long long>(tracer.stats().batched_hits));
  return frame.color.width() == o.width ? 0 : 1;
}

}  // namespace

int main(int argc, char** argv) {
  if (argc < 2) {
    std::cerr << "usage: trace_vs_embree SCENE.json [--runs N] [--json] [--view-turn AZ,EL,ZOOM,PAN_X,PAN_Y]\n";
    return 2;
  }
  std::string path = argv[1];
  int runs = 5;
  bool json = false;
  std::string view_turn;
  try {
    for (int a = 2; a < argc; ++a) {
      const std::string arg = argv[a];
      if (arg == "--runs" && a + 1 < argc) runs = std::max(1, std::atoi(argv[++a]));
      else if (arg == "--json") json = true;
      else if (arg == "--view-turn" && a + 1 < argc) view_turn = argv[++a];
      else if (arg == "--count" && a + 1 < argc) return count_mode(bench::load_bench_source(path, view_turn), argv[++a]);
      else if (arg == "--count-frame")
        return count_frame(bench::load_bench_source(path, view_turn), a + 1 < argc && std::string(argv[a + 1]) == "shadows");
    }
  } catch (const std::exception& e) {
    std::cerr << "trace_vs_embree: " << e.what() << "\n";
    return 1;
  }
  try {
    const Scene scene = bench::load_bench_source(path, view_turn);
    const bench::BenchScene s = bench::load_bench_scene(scene);
    const std::vector<trace::Ray> rays = bench::primary_rays(s);
    std::vector<float> t_ours, t_embree;
    trace::AccelStats stats;
    const Results res = run_both(s, rays, runs, t_ours, t_embree, stats);
    const FrameSplit split = frame_vs_traversal(scene, runs);

    // Agreement of the hit distances
    std::size_t hits = 0, disagree = 0;
    double max_rel = 0;
    constexpr std::size_t kExactChecks = 1000;  // at most this many brute-force passes
    std::size_t over_bound = 0, ours_nearer_exact = 0;
    for (std::size_t k = 0; k < rays.size(); ++k) {
      const bool a = std::isfinite(t_ours[k]), b = std::isfinite(t_embree[k]);
      if (a != b) {
        ++disagree;
        continue;
      }
      if (!a) continue;
      ++hits;
      const double rel = std::fabs(double(t_ours[k]) - t_embree[k]) / t_embree[k];
      max_rel = std::max(max_rel, rel);
      // Over the bound, the double-precision nearest hit says which of the two is nearer the truth
      // (a brute-force pass over the triangles: only for the few such rays).
      if (rel > 1e-5 && ++over_bound <= kExactChecks) {
        const double exact = exact_nearest_hit(s, rays[k]);
        if (std::fabs(t_ours[k] - exact) <= std::fabs(t_embree[k] - exact)) ++ours_nearer_exact;
      }
    }
    const double mrays = double(rays.size()) / 1e3;  // rays per ms → Mrays/s
    nlohmann::json j{{"scene", path},
                     {"view_turn", view_turn},
                     {"width", s.width},
                     {"height", s.height},
                     {"triangles", s.triangles()},
                     {"runs", runs},
                     {"hits", hits},
                     {"hit_miss_disagreements", disagree},
                     {"max_relative_t_error", max_rel},
                     {"t_differences_over_1e-5", over_bound},
                     {"softgfx_nearer_exact_hit", ours_nearer_exact},
                     {"exact_hits_checked", std::min(over_bound, kExactChecks)},
                     {"softgfx",
                      {{"build_ms", res.build_ms[0]},
                       {"nodes", stats.nodes},
                       {"depth", stats.depth},
                       {"frame_ms_1t", res.single_ms[0][0]},
                       {"frame_ms_2t", res.single_ms[0][1]},
                       {"binary_frame_ms_1t", res.binary_ms[0]},
                       {"binary_frame_ms_2t", res.binary_ms[1]},
                       {"shadow_binary_ms_1t", res.shadow_ms[0][0]},
                       {"shadow_binary_ms_2t", res.shadow_ms[0][1]},
                       {"shadow_ms_1t", res.shadow_ms[1][0]},
                       {"shadow_ms_2t", res.shadow_ms[1][1]},
                       {"packets_frame_ms_1t", res.packets_ms[0]},
                       {"packets_frame_ms_2t", res.packets_ms[1]},
                       {"shadow_packets_ms_1t", res.shadow_ms[3][0]},
                       {"shadow_packets_ms_2t", res.shadow_ms[3][1]},
                       {"render_single_traversal_ms_1t", split.single_ms},
                       {"render_frame_ms_2t", split.frame_2t_ms},
                       {"render_shadows_frame_ms_1t", split.shadows_frame_ms},
                       {"render_shadows_frame_shadow_rays", split.shadows_frame_rays},
                       {"render_batched_hits", split.batched_hits},
                       {"mrays_1t", mrays / res.single_ms[0][0]},
                       {"mrays_2t", mrays / res.single_ms[0][1]},
                       {"render_frame_ms_1t", split.frame_ms},
                       {"render_traversal_ms_1t", split.traversal_ms},
                       {"render_rays_ms_1t", split.rays_ms},
                       {"render_write_ms_1t", split.write_ms},
                       {"render_shading_ms_1t", split.shading_ms()}}},
                     {"embree",
                      {{"build_ms", res.build_ms[1]},
                       {"frame_ms_1t", res.single_ms[1][0]},
                       {"frame_ms_2t", res.single_ms[1][1]},
                       {"mrays_1t", mrays / res.single_ms[1][0]},
                       {"mrays_2t", mrays / res.single_ms[1][1]},
                       {"packet8_frame_ms", res.packet8_ms},
                       {"packet16_frame_ms", res.packet16_ms},
                       {"occluded1_ms_1t", res.shadow_ms[2][0]},
                       {"occluded1_ms_2t", res.shadow_ms[2][1]}}},
                     {"shadow_rays", res.shadow_rays},
                     {"shadow_disagreements", res.shadow_disagreements}};
    if (json) {
      std::cout << j.dump() << "\n";
    } else {
      std::printf("%s: %zu triangles, %dx%d primary rays, median of %d runs\n", path.c_str(), s.triangles(), s.width,
                  s.height, runs);
      std::printf("  build        softgfx %7.2f ms (%zu nodes, depth %d)   embree %7.2f ms   ratio %.2f\n",
                  res.build_ms[0], stats.nodes, stats.depth, res.build_ms[1], res.build_ms[0] / res.build_ms[1]);
      for (int t = 0; t < 2; ++t)
        std::printf("  %d thread%s    softgfx %7.2f ms %6.2f Mrays/s   embree rtcIntersect1 %7.2f ms %6.2f Mrays/s   ratio %.2f\n",
                    t + 1, t ? "s" : " ", res.single_ms[0][t], mrays / res.single_ms[0][t], res.single_ms[1][t],
                    mrays / res.single_ms[1][t], res.single_ms[1][t] / res.single_ms[0][t]);
      for (int t = 0; t < 2; ++t)
        std::printf("  %d thread%s    softgfx binary BVH %7.2f ms: 4-wide / binary %.3f\n", t + 1, t ? "s" : " ",
                    res.binary_ms[t], res.single_ms[0][t] / res.binary_ms[t]);
      for (int t = 0; t < 2; ++t)
        std::printf("  %d thread%s    %zu shadow rays: binary %7.2f ms, 4-wide %7.2f ms, embree rtcOccluded1 %7.2f ms"
                    "   4-wide / embree %.2f   (%zu occlusion disagreements)\n",
                    t + 1, t ? "s" : " ", res.shadow_rays, res.shadow_ms[0][t], res.shadow_ms[1][t], res.shadow_ms[2][t],
                    res.shadow_ms[1][t] / res.shadow_ms[2][t], res.shadow_disagreements);
      for (int t = 0; t < 2; ++t)
        std::printf("  %d thread%s    softgfx packets (intersect8, 4x2) %7.2f ms %6.2f Mrays/s: / embree rtcIntersect1 %.2f"
                    "   shadow packets (occluded8) %7.2f ms: / embree rtcOccluded1 %.2f\n",
                    t + 1, t ? "s" : " ", res.packets_ms[t], mrays / res.packets_ms[t], res.single_ms[1][t] / res.packets_ms[t],
                    res.shadow_ms[3][t], res.shadow_ms[3][t] / res.shadow_ms[2][t]);
      std::printf("  softgfx render frame (1 thread) %7.2f ms, traversal of its rays %7.2f ms (packets; single rays %7.2f ms):"
                  " frame / traversal %.3f\n",
                  split.frame_ms, split.traversal_ms, split.single_ms, split.frame_ms / split.traversal_ms);
      for (int t = 0; t < 2; ++t) {
        const double fr = t ? split.frame_2t_ms : split.frame_ms;
        std::printf("  %d thread%s    softgfx render frame %7.2f ms: throughput / embree rtcIntersect1 %.2f\n", t + 1,
                    t ? "s" : " ", fr, res.single_ms[1][t] / fr);
      }
      std::printf("  softgfx render frame with shadows (1 thread) %7.2f ms, %llu shadow rays:"
                  " time / (embree rtcIntersect1 frame + rtcOccluded1 of one shadow ray per hit) %.2f\n",
                  split.shadows_frame_ms, static_cast<unsigned long long>(split.shadows_frame_rays),
                  split.shadows_frame_ms / (res.single_ms[1][0] + res.shadow_ms[2][0]));
      std::printf("  frame split: rays %.2f ms, traversal %.2f ms, shading %.2f ms (the rest), write %.2f ms;"
                  " %llu hits shaded in batches\n",
                  split.rays_ms, split.traversal_ms, split.shading_ms(), split.write_ms,
                  static_cast<unsigned long long>(split.batched_hits));
      std::printf("  embree packets (1 thread): 8-wide %.2f ms, 16-wide %.2f ms\n", res.packet8_ms, res.packet16_ms);
      std::printf("  hit distances: %zu hits, %zu hit/miss disagreements, max relative difference %.3g;"
                  " %zu differ by more than 1e-5, softgfx nearer the double-precision nearest hit in %zu of %zu checked\n",
                  hits, disagree, max_rel, over_bound, ours_nearer_exact, std::min(over_bound, kExactChecks));
    }
  } catch (const std::exception& e) {
    std::cerr << "trace_vs_embree: " << e.what() << "\n";
    return 1;
  }
  return 0;
}
