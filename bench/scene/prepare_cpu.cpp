// The scene preparation against the BVH build in one fresh process, in thread CPU time (which the
// other processes of a loaded machine disturb far less than wall time) and wall time: the ray
// tracer's preparation (trace::scene_geometry: tessellation, vertex normals, the closed test, the
// copy into its primitive arrays), its BVH (the SceneAccel constructor, one thread), or the
// rasterizer's whole build (the RasterRenderer constructor: Gouraud, no shadows, one thread).
// Usage: prepare_cpu SCENE.json rt      → "prep_cpu_ms bvh_cpu_ms prep_wall_ms bvh_wall_ms prep_faults bvh_faults"
//        prepare_cpu SCENE.json raster  → "build_cpu_ms build_wall_ms build_faults"
// (the faults: the minor page faults of the thread in that phase, getrusage(RUSAGE_THREAD)).
// bench/scene/prepare_cpu.py runs it round after round for two builds.
#include <chrono>
#include <cstdio>
#include <cstring>
#include <ctime>

#include <sys/resource.h>

#include <softgfx/render/raster_renderer.h>
#include <softgfx/scene/scene_json.h>
#include <softgfx/trace/scene_accel.h>

namespace {

double thread_cpu_ms() {
  timespec t{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &t);
  return double(t.tv_sec) * 1e3 + double(t.tv_nsec) * 1e-6;
}

long minor_faults() {
  rusage u{};
  getrusage(RUSAGE_THREAD, &u);
  return u.ru_minflt;
}

double steady_ms() {
  return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now().time_since_epoch()).count();
}

}  // namespace

int main(int argc, char** argv) {
  using namespace softgfx;
  if (argc != 3 || (std::strcmp(argv[2], "rt") != 0 && std::strcmp(argv[2], "raster") != 0)) {
    std::fprintf(stderr, "usage: prepare_cpu SCENE.json rt|raster\n");
    return 2;
  }
  const Scene scene = load_scene(argv[1]).scene;
  if (std::strcmp(argv[2], "rt") == 0) {
    const long f0 = minor_faults();
    const double c0 = thread_cpu_ms(), w0 = steady_ms();
    trace::SceneGeometry geometry = trace::scene_geometry(scene);
    const double c1 = thread_cpu_ms(), w1 = steady_ms();
    const long f1 = minor_faults();
    const trace::SceneAccel accel(std::move(geometry), trace::BvhConfig{});
    const double c2 = thread_cpu_ms(), w2 = steady_ms();
    const long f2 = minor_faults();
    std::printf("%.3f %.3f %.3f %.3f %ld %ld\n", c1 - c0, c2 - c1, w1 - w0, w2 - w1, f1 - f0, f2 - f1);
    return 0;
  }
  RasterOptions options;
  options.shading = ShadingMode::Gouraud;
  options.shadows = false;
  options.threads = 1;
  const long f0 = minor_faults();
  const double c0 = thread_cpu_ms(), w0 = steady_ms();
  const RasterRenderer renderer(scene, options);
  const double c1 = thread_cpu_ms(), w1 = steady_ms();
  const long f1 = minor_faults();
  std::printf("%.3f %.3f %ld\n", c1 - c0, w1 - w0, f1 - f0);
  return 0;
}
