#include <softgfx/trace/primary_rays.h>

#include <gtest/gtest.h>

#include <bit>
#include <cmath>
#include <cstdint>
#include <random>
#include <string>
#include <vector>

#include <softgfx/scene/builtin_scenes.h>
#include <softgfx/scene/scene.h>
#include <softgfx/trace/ray_tracer.h>

namespace softgfx::trace {
namespace {

// Whether two rays are the same eight floats, bit for bit (−0 ≠ +0).
bool same_bits(const Ray& a, const Ray& b) {
  const float fa[8] = {a.org.x, a.org.y, a.org.z, a.dir.x, a.dir.y, a.dir.z, a.tmin, a.tmax};
  const float fb[8] = {b.org.x, b.org.y, b.org.z, b.dir.x, b.dir.y, b.dir.z, b.tmin, b.tmax};
  for (int k = 0; k < 8; ++k)
    if (std::bit_cast<std::uint32_t>(fa[k]) != std::bit_cast<std::uint32_t>(fb[k])) return false;
  return true;
}

std::string show(const Ray& r) {
  return "org " + std::to_string(r.org.x) + "," + std::to_string(r.org.y) + "," + std::to_string(r.org.z) + " dir " +
         std::to_string(r.dir.x) + "," + std::to_string(r.dir.y) + "," + std::to_string(r.dir.z) + " t " +
         std::to_string(r.tmin) + ".." + std::to_string(r.tmax);
}

struct NamedCamera {
  const char* name;
  Camera camera;
  int width, height;
};

std::vector<NamedCamera> cameras() {
  const CameraPose tilted{{2, 3, 7}, {0, 0.5, 0}, {0, 1, 0}, 17};
  const CameraPose far_off{{1e3, -2e2, 3e2}, {1e3 + 1, -2e2 + 0.3, 3e2 - 2}, {0, 0, 1}, -40};
  return {{"perspective 1080p", Camera::perspective_fov(tilted, 45, 16.0 / 9.0, 0.05, 80), 1920, 1080},
          {"perspective, wide, odd size", Camera::perspective_fov(far_off, 120, 0.7, 0.5, 5e3), 333, 477},
          {"perspective, narrow", Camera::perspective_fov({{0, 0, 4}, {0, 0, 0}, {0, 1, 0}, 0}, 2, 1.5, 1, 9), 301, 200},
          {"orthographic", Camera::orthographic(tilted, 6, 4.0 / 3.0, 0.5, 50), 640, 480},
          {"oblique", Camera::parallel(far_off, {-4, -3, 4, 3}, -2, 50, {0.5, 0.25, 1}), 257, 193}};
}

TEST(PrimaryRays, RowsAndPointsAreTheReferenceRaysBitForBit) {
  // Every pixel centre of every camera by row() (whole rows in tile-sized pieces, so the AVX2
  // blocks and the scalar tail both run) and by at(), and stratified-sample points by at().
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> u(0, 1);
  for (const NamedCamera& nc : cameras()) {
    const PrimaryRays rays(nc.camera, nc.width, nc.height);
    std::vector<Ray> row(16);
    std::size_t differ = 0;
    for (int j = 0; j < nc.height; ++j)
      for (int x0 = 0; x0 < nc.width; x0 += 16) {
        const int n = std::min(16, nc.width - x0);
        rays.row(j, x0, n, row.data());
        for (int k = 0; k < n; ++k) {
          const Ray ref = rays.reference(x0 + k + 0.5, j + 0.5);
          if (!same_bits(row[std::size_t(k)], ref) && differ++ < 5)
            ADD_FAILURE() << nc.name << " row(): pixel " << x0 + k << "," << j << ": " << show(row[std::size_t(k)])
                          << " vs " << show(ref);
          if (!same_bits(rays.at(x0 + k + 0.5, j + 0.5), ref) && differ++ < 5)
            ADD_FAILURE() << nc.name << " at(): pixel " << x0 + k << "," << j;
        }
      }
    for (int s = 0; s < 20000; ++s) {
      const double x = u(rng) * nc.width, y = u(rng) * nc.height;
      if (!same_bits(rays.at(x, y), rays.reference(x, y)) && differ++ < 5)
        ADD_FAILURE() << nc.name << " at(" << x << ", " << y << ")";
    }
    EXPECT_EQ(differ, 0u) << nc.name;
  }
}

TEST(PrimaryRays, IncrementalRaysAreRayThroughWithinFloatTolerance) {
  // The affine basis alone (no comparison with the reference) against Camera::ray_through in
  // double: the origin and the unit direction within a float's rounding (2^-24 relative, here
  // 1e-6 of the scene's scale), t within the planes' float rounding; and the rounding check lets
  // most rays of a perspective camera through (the fallback is the exception, but it does occur).
  for (const NamedCamera& nc : cameras()) {
    const PrimaryRays rays(nc.camera, nc.width, nc.height);
    const Vec3 z = nc.camera.frame().z_v, eye = nc.camera.pose().eye;
    const double scale = length(eye) + std::fabs(nc.camera.far()) + 1;
    std::size_t checked = 0, unsafe = 0;
    for (int j = 0; j < nc.height; j += 3)
      for (int i = 0; i < nc.width; i += 2) {
        const double x = i + 0.5, y = j + 0.5;
        Ray r;
        unsafe += !rays.incremental(x, y, r);
        ++checked;
        const softgfx::Ray exact = nc.camera.ray_through(x, y, nc.width, nc.height);
        ASSERT_LT(length(to_double(r.dir) - exact.direction), 1e-6) << nc.name << " pixel " << i << "," << j;
        ASSERT_LT(length(to_double(r.org) - exact.origin), 1e-6 * scale) << nc.name << " pixel " << i << "," << j;
        // The planes z_v = near and z_v = far at tmin and tmax (tmin ≥ 0 clamps a near plane behind
        // the origin of a parallel ray, which starts on it)
        const double dz = dot(exact.direction, z), z0 = dot(exact.origin - eye, z);
        EXPECT_NEAR(r.tmin, std::max(0.0, (nc.camera.near() - z0) / dz), 1e-6 * scale) << nc.name;
        EXPECT_NEAR(r.tmax, (nc.camera.far() - z0) / dz, 1e-6 * scale) << nc.name;
      }
    // Perspective: a float within 2^-40 of a rounding boundary is rare (more so for larger
    // components: the narrow view's x and y are small).  Parallel: the reference's tmin is the
    // rounding residue of near − z0 for an origin on the near plane (about ±1e-17, not 0), which
    // no bound decides, so those rays take the reference's path (correct, not faster).
    if (nc.camera.kind() == CameraProjection::Perspective) {
      EXPECT_LT(double(unsafe), 0.05 * double(checked)) << nc.name;
    }
  }
  // Over a 1080p frame some float does lie that close to a rounding boundary.
  const std::vector<NamedCamera> all = cameras();  // (held: a reference into a temporary dangles)
  const NamedCamera& hd = all[0];
  const PrimaryRays rays(hd.camera, hd.width, hd.height);
  std::size_t unsafe = 0;
  for (int j = 0; j < hd.height; ++j)
    for (int i = 0; i < hd.width; ++i) {
      Ray r;
      unsafe += !rays.incremental(i + 0.5, j + 0.5, r);
    }
  EXPECT_GT(unsafe, 0u);
}

// The ray tracer's image with the incremental rays (tile rows, shading only hits) against the
// per-pixel path with Camera::ray_through kept as the scalar twin: identical colours, alpha and
// depths, bit for bit.
void expect_same_image(const Scene& scene, RayTraceOptions o, const std::string& what, bool misses = true) {
  o.keep_depth = true;
  o.threads = 2;
  const RayTraceFrame fast = render_raytrace(scene, o);
  o.reference_primary_rays = true;
  const RayTraceFrame ref = render_raytrace(scene, o);
  ASSERT_EQ(fast.color.pixels().size(), ref.color.pixels().size()) << what;
  std::size_t hits = 0;
  for (std::size_t k = 0; k < ref.color.pixels().size(); ++k) {
    const Rgba a = fast.color.pixels()[k], b = ref.color.pixels()[k];
    const float fa[5] = {a.r, a.g, a.b, a.a, fast.depth[k]}, fb[5] = {b.r, b.g, b.b, b.a, ref.depth[k]};
    for (int c = 0; c < 5; ++c)
      ASSERT_EQ(std::bit_cast<std::uint32_t>(fa[c]), std::bit_cast<std::uint32_t>(fb[c]))
          << what << ": pixel " << k % std::size_t(fast.color.width()) << "," << k / std::size_t(fast.color.width())
          << " channel " << c << ": " << fa[c] << " vs " << fb[c];
    hits += std::isfinite(ref.depth[k]);
  }
  EXPECT_GT(hits, 0u) << what;
  if (misses) {
    EXPECT_LT(hits, ref.color.pixels().size()) << what << " (some rays should miss)";
  }
}

TEST(PrimaryRays, RayTracerImageIsThePerPixelReferenceImage) {
  RayTraceOptions o;
  o.width = 97;
  o.height = 61;
  for (const char* name : {"teapot", "glass", "cornell"}) {
    Scene s = builtin_scene(name);
    s.image.background = {0.2, -0.0, 0.1};  // a negative zero must come out as it does per pixel
    expect_same_image(s, o, name, std::string(name) != "cornell");  // the box fills the cornell view
  }
  Scene glass = builtin_scene("glass");
  glass.camera.projection = SceneProjection::Orthographic;
  glass.camera.height = 5;
  expect_same_image(glass, o, "orthographic glass");
  o.samples = 2;
  expect_same_image(builtin_scene("teapot"), o, "teapot, 2 samples");
  o.samples = 1;
  o.rows = {10, 40};
  expect_same_image(builtin_scene("glass"), o, "glass, rows 10..40");
}

}  // namespace
}  // namespace softgfx::trace
