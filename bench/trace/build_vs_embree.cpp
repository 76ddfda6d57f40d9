// BVH build times side by side, interleaved run by run so that changes in the machine's load
// affect all alike: softgfx's SceneAccel (boxes, centroids, binned SAH, primitives reordered into
// leaf order) on 1 and 2 threads, the builder alone (from boxes and centroids) on 1 and 2
// threads, the earlier builder (trace/detail/bvh_reference.h, the BVH alone, with its
// SceneAccel-equivalent share measured separately), and Embree 3's rtcCommitScene
// on a device with threads=1.  Checks that 1 and 2 threads and the earlier builder give the same
// tree, and prints the SAH cost of each.
//   build_vs_embree SCENE.json [--runs N] [--json]
#include <embree3/rtcore.h>

#include <algorithm>
#include <chrono>
#include <ctime>
#include <iostream>

#include <nlohmann/json.hpp>

#include "bench_scene.h"

#include <softgfx/trace/bvh_build_cost.h>
#include <softgfx/trace/detail/bvh_reference.h>
#include <softgfx/trace/scene_accel.h>
#include <softgfx/util/parallel.h>

namespace {

using namespace softgfx;
using Clock = std::chrono::steady_clock;

double ms_since(Clock::time_point t0) { return std::chrono::duration<double, std::milli>(Clock::now() - t0).count(); }

// CPU time of the process (all its threads), ms: less disturbed than wall time on a loaded machine.
double cpu_ms() {
  timespec ts{};
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &ts);
  return double(ts.tv_sec) * 1e3 + double(ts.tv_nsec) * 1e-6;
}

double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  const std::size_t n = v.size();
  return n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

trace::SceneGeometry geometry(const bench::BenchScene& s) {
  trace::SceneGeometry geo;
  for (std::size_t k = 0; k < s.triangles(); ++k)
    geo.add_triangle(s.vertices[3 * k], s.vertices[3 * k + 1], s.vertices[3 * k + 2], {});
  return geo;
}

bool same_tree(const trace::Bvh& a, const trace::Bvh& b) {
  if (a.nodes.size() != b.nodes.size() || a.prim_indices != b.prim_indices || a.depth != b.depth) return false;
  for (std::size_t k = 0; k < a.nodes.size(); ++k) {
    const trace::BvhNode &x = a.nodes[k], &y = b.nodes[k];
    if (x.index != y.index || x.count != y.count || !(x.bounds.lo == y.bounds.lo) || !(x.bounds.hi == y.bounds.hi))
      return false;
  }
  return true;
}

double embree_build(RTCDevice device, const bench::BenchScene& s, double& cpu) {
  RTCScene scene = rtcNewScene(device);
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
  const double c0 = cpu_ms();
  rtcCommitScene(scene);
  cpu = cpu_ms() - c0;
  const double ms = ms_since(t0);
  rtcReleaseScene(scene);
  return ms;
}

// A calibration of the machine's parallelism in the same run: the ms of a fixed amount of pure
// arithmetic on one thread, or split in two halves over the pool.  On a machine whose other core
// is busy (and with the kernel's autogroup scheduling, which shares the CPU per session, not per
// thread) the halves take as long as the whole: no program can gain from a second thread then.
double busy_ms(ThreadPool* pool) {
  constexpr long kSteps = 8'000'000;
  double out[2] = {0, 0};
  auto half = [&](std::size_t h, int) {
    double x = 1.0 + static_cast<double>(h);
    for (long i = 0; i < kSteps / 2; ++i) x = x * 1.0000001 + 1e-9;
    out[h] = x;
  };
  const auto t0 = Clock::now();
  if (pool != nullptr) {
    pool->parallel_for(2, half);
  } else {
    half(0, 0);
    half(1, 0);
  }
  const double ms = ms_since(t0);
  if (out[0] + out[1] == 0) std::printf(" ");  // keeps the loops
  return ms;
}

}  // namespace

int main(int argc, char** argv) {
  if (argc < 2) {
    std::cerr << "usage: build_vs_embree SCENE.json [--runs N] [--json]\n";
    return 2;
  }
  const std::string path = argv[1];
  int runs = 7;
  bool json = false;
  for (int a = 2; a < argc; ++a) {
    const std::string arg = argv[a];
    if (arg == "--runs" && a + 1 < argc) runs = std::max(1, std::atoi(argv[++a]));
    else if (arg == "--json") json = true;
  }
  try {
    const bench::BenchScene s = bench::load_bench_scene(path);
    ThreadPool pool2(2);
    RTCDevice device = rtcNewDevice("threads=1");
    // The earlier builder's inputs, as SceneAccel makes them (boxes, centroids)
    std::vector<trace::Aabb> boxes;
    for (std::size_t k = 0; k < s.triangles(); ++k) {
      trace::Aabb b = trace::Aabb::of_point(s.vertices[3 * k]);
      b.extend(s.vertices[3 * k + 1]);
      b.extend(s.vertices[3 * k + 2]);
      boxes.push_back(b);
    }
    std::vector<double> t1, t2, tref, tnew, tnew2, temb, c1, c2, cemb, busy1, busy2, build_ratio, busy_ratio;
    bool alone_same = true;
    trace::Bvh ref, bvh1, bvh2;
    auto softgfx1 = [&] {
      trace::SceneGeometry g = geometry(s);
      const auto t0 = Clock::now();
      const double cpu0 = cpu_ms();
      trace::SceneAccel accel(std::move(g));
      c1.push_back(cpu_ms() - cpu0);
      t1.push_back(ms_since(t0));
      bvh1 = accel.bvh();
    };
    auto softgfx2 = [&] {
      trace::SceneGeometry g = geometry(s);
      const auto t0 = Clock::now();
      const double cpu0 = cpu_ms();
      trace::SceneAccel accel(std::move(g), {}, pool2);
      c2.push_back(cpu_ms() - cpu0);
      t2.push_back(ms_since(t0));
      bvh2 = accel.bvh();
    };
    auto embree = [&] {
      double cpu = 0;
      temb.push_back(embree_build(device, s, cpu));
      cemb.push_back(cpu);
    };
    for (int r = 0; r < runs; ++r) {
      // The order alternates: whichever runs first after the others' memory was freed meets
      // different allocator states (fresh pages to fault in or reused ones).
      if (r % 2 == 0) {
        softgfx1();
        softgfx2();
        embree();
      } else {
        embree();
        softgfx2();
        softgfx1();
      }
      busy1.push_back(busy_ms(nullptr));
      busy2.push_back(busy_ms(&pool2));
      build_ratio.push_back(t2.back() / t1.back());
      busy_ratio.push_back(busy2.back() / busy1.back());
      {
        const auto t0 = Clock::now();
        std::vector<Vec3f> centers(boxes.size());
        for (std::size_t i = 0; i < boxes.size(); ++i) centers[i] = boxes[i].center();
        ref = trace::testing::build_bvh_reference(boxes, centers);
        tref.push_back(ms_since(t0));
      }
      {
        const auto t0 = Clock::now();
        std::vector<Vec3f> centers(boxes.size());
        for (std::size_t i = 0; i < boxes.size(); ++i) centers[i] = boxes[i].center();
        const trace::Bvh b = trace::build_bvh(boxes, centers);
        tnew.push_back(ms_since(t0));
      }
      {
        const auto t0 = Clock::now();
        std::vector<Vec3f> centers(boxes.size());
        for (std::size_t i = 0; i < boxes.size(); ++i) centers[i] = boxes[i].center();
        const trace::Bvh b = trace::build_bvh(boxes, centers, {}, pool2);
        tnew2.push_back(ms_since(t0));
        alone_same = alone_same && same_tree(b, ref);
      }
    }
    rtcReleaseDevice(device);
    const bool same = same_tree(bvh1, bvh2) && same_tree(bvh1, ref) && alone_same;
    const nlohmann::json j{{"scene", path},
                           {"triangles", s.triangles()},
                           {"runs", runs},
                           {"softgfx_1t_ms", median(t1)},
                           {"softgfx_2t_ms", median(t2)},
                           {"embree_1t_ms", median(temb)},
                           {"softgfx_1t_cpu_ms", median(c1)},
                           {"softgfx_2t_cpu_ms", median(c2)},
                           {"embree_1t_cpu_ms", median(cemb)},
                           {"bvh_only_new_ms", median(tnew)},
                           {"bvh_only_new_2t_ms", median(tnew2)},
                           {"busy_1t_ms", median(busy1)},
                           {"busy_2t_ms", median(busy2)},
                           {"build_2t_over_1t", build_ratio},
                           {"busy_2t_over_1t", busy_ratio},
                           {"bvh_only_reference_ms", median(tref)},
                           {"sah_cost", trace::sah_cost(bvh1)},
                           {"sah_cost_reference", trace::sah_cost(ref)},
                           {"nodes", bvh1.nodes.size()},
                           {"depth", bvh1.depth},
                           {"same_tree", same}};
    if (json) {
      std::cout << j.dump() << "\n";
    } else {
      std::printf("%s: %zu triangles, medians of %d interleaved runs\n", path.c_str(), s.triangles(), runs);
      std::printf("  SceneAccel build  softgfx 1 thread %7.2f ms  2 threads %7.2f ms   embree 1 thread %7.2f ms"
                  "   ratios %.2f / %.2f\n",
                  median(t1), median(t2), median(temb), median(t1) / median(temb), median(t2) / median(temb));
      std::printf("  CPU time         softgfx 1 thread %7.2f ms  2 threads %7.2f ms   embree 1 thread %7.2f ms"
                  "   ratio (1 thread) %.2f\n",
                  median(c1), median(c2), median(cemb), median(c1) / median(cemb));
      std::printf("  2 threads / 1    SceneAccel build %.2f   pure arithmetic (the machine's parallelism now) %.2f\n",
                  median(build_ratio), median(busy_ratio));
      std::printf("  BVH alone         this builder %7.2f ms  2 threads %7.2f ms   earlier builder %7.2f ms\n", median(tnew),
                  median(tnew2), median(tref));
      std::printf("  SAH cost %.4f (earlier builder %.4f), %zu nodes, depth %d, same tree: %s\n", trace::sah_cost(bvh1),
                  trace::sah_cost(ref), bvh1.nodes.size(), bvh1.depth, same ? "yes" : "NO");
    }
    return same ? 0 : 1;
  } catch (const std::exception& e) {
    std::cerr << "build_vs_embree: " << e.what() << "\n";
    return 1;
  }
}
