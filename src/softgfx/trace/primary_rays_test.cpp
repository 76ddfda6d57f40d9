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
#include <softgfx/trace/scene_accel.h>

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

TEST(PrimaryRays, PacketsHoldTheReferenceRaysInTheRenderersBlocks) {
  // Tiles of every size up to 16 × 16 at random places: packets() against the reference ray of
  // each pixel at the place the renderer reads it, the packet of a row pair and a block of four
  // columns (narrower at the tile's right edge), lane r·cols + k.
  std::mt19937 rng(12);
  for (const NamedCamera& nc : cameras()) {
    const PrimaryRays rays(nc.camera, nc.width, nc.height);
    std::vector<Ray> out(256);
    std::size_t differ = 0;
    for (int t = 0; t < 200; ++t) {
      const int n = 1 + int(rng() % 16), rows = 1 + int(rng() % 16);
      const int x0 = int(rng() % unsigned(nc.width - n + 1)), y0 = int(rng() % unsigned(nc.height - rows + 1));
      rays.packets(y0, rows, x0, n, out.data());
      std::size_t at = 0;  // the renderer's walk: row pairs, blocks of four columns, lanes
      for (int j = y0; j < y0 + rows; j += 2) {
        const int rows_n = std::min(2, y0 + rows - j);
        for (int b = 0; b < n; b += 4) {
          const int cols = std::min(4, n - b);
          for (int r = 0; r < rows_n; ++r)
            for (int k = 0; k < cols; ++k) {
              const Ray ref = rays.reference(x0 + b + k + 0.5, j + r + 0.5);
              if (!same_bits(out[at + std::size_t(r * cols + k)], ref) && differ++ < 5)
                ADD_FAILURE() << nc.name << " tile " << x0 << "," << y0 << " " << n << "x" << rows << ": pixel "
                              << x0 + b + k << "," << j + r;
            }
          at += std::size_t(2 * cols);
        }
      }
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

// Whether the ray, as traced (its floats, t ≥ 0), meets the box grown by `pad` on every side: the
// slab test in double.
bool ray_meets_box(const Ray& r, const Aabb& box, double pad) {
  const double o[3] = {r.org.x, r.org.y, r.org.z}, d[3] = {r.dir.x, r.dir.y, r.dir.z};
  const double lo[3] = {box.lo.x - pad, box.lo.y - pad, box.lo.z - pad}, hi[3] = {box.hi.x + pad, box.hi.y + pad, box.hi.z + pad};
  double enter = 0, leave = INFINITY;
  for (int a = 0; a < 3; ++a) {
    if (d[a] == 0) {
      if (o[a] < lo[a] || o[a] > hi[a]) return false;
      continue;
    }
    const double t0 = (lo[a] - o[a]) / d[a], t1 = (hi[a] - o[a]) / d[a];
    enter = std::max(enter, std::min(t0, t1));
    leave = std::min(leave, std::max(t0, t1));
  }
  return enter <= leave;
}

TEST(PrimaryRays, TileMissesOnlyTilesWhoseRaysAllMissTheBox) {
  // Random boxes around and in the views of the cameras, random tiles (1 to 16 pixels a side):
  // where tile_misses says so, every pixel centre's ray misses the box even grown by 10⁻⁶ of the
  // scene's scale (a second method: the slab test of each ray); and it does say so for a good
  // share of the tiles whose rays all miss (otherwise the test would prove nothing).
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> u(0, 1);
  for (const NamedCamera& nc : cameras()) {
    const PrimaryRays rays(nc.camera, nc.width, nc.height);
    const double scale = length(nc.camera.pose().eye) + std::fabs(nc.camera.far());
    std::size_t culled = 0, all_miss = 0, wrong = 0;
    for (int s = 0; s < 3000; ++s) {
      // A box about a point of the view at a random depth, of a random size (some enclose the eye)
      const double depth = nc.camera.near() + u(rng) * 0.3 * (nc.camera.far() - nc.camera.near());
      const softgfx::Ray through = nc.camera.ray_through(u(rng) * nc.width, u(rng) * nc.height, nc.width, nc.height);
      const Vec3 centre = through.origin + through.direction * depth;
      const double half = depth * (s % 7 == 0 ? 2.0 : 0.02 + 0.2 * u(rng));
      const Aabb box{to_float(centre - Vec3{half, half * 0.5, half}), to_float(centre + Vec3{half, half * 0.5, half})};
      const int w = 1 + int(u(rng) * 16), h = 1 + int(u(rng) * 16);
      const int x0 = int(u(rng) * (nc.width - w)), y0 = int(u(rng) * (nc.height - h));
      const bool misses = rays.tile_misses(box, x0, x0 + w, y0, y0 + h);
      bool any = false;
      for (int j = y0; j < y0 + h; ++j)
        for (int i = x0; i < x0 + w; ++i) any = any || ray_meets_box(rays.reference(i + 0.5, j + 0.5), box, 1e-6 * scale);
      wrong += misses && any;
      all_miss += !any;
      culled += misses;
    }
    EXPECT_EQ(wrong, 0u) << nc.name;
    if (nc.camera.kind() == CameraProjection::Perspective) {
      EXPECT_GT(double(culled), 0.5 * double(all_miss)) << nc.name << ": " << culled << " of " << all_miss;
    } else {
      EXPECT_EQ(culled, 0u) << nc.name;  // (parallel cameras are not culled)
    }
  }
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
  // The teapot far off, small in a larger image: most tiles miss the scene's box and are the
  // background without rays (PrimaryRays::tile_misses); the per-pixel path traces every ray.
  Scene far = builtin_scene("teapot");
  far.camera.eye = far.camera.target + (far.camera.eye - far.camera.target) * 4.0;
  far.camera.near = far.camera.far = 0;  // (fitted again to the new view)
  RayTraceOptions wide = o;
  wide.width = 211;
  wide.height = 133;
  expect_same_image(far, wide, "teapot far off");
  {
    const SceneAccel accel(scene_geometry(far));
    const PrimaryRays far_rays(camera_for(far, wide.width, wide.height), wide.width, wide.height);
    int culled = 0, tiles = 0;
    for (int y0 = 0; y0 < wide.height; y0 += 16)
      for (int x0 = 0; x0 < wide.width; x0 += 16, ++tiles)
        culled += far_rays.tile_misses(accel.bvh().nodes[0].bounds, x0, std::min(x0 + 16, wide.width), y0,
                                       std::min(y0 + 16, wide.height));
    EXPECT_GT(culled, tiles / 2) << "teapot far off: tiles without rays";
    EXPECT_LT(culled, tiles);
  }
  o.samples = 2;
  expect_same_image(builtin_scene("teapot"), o, "teapot, 2 samples");
  o.samples = 1;
  o.rows = {10, 40};
  expect_same_image(builtin_scene("glass"), o, "glass, rows 10..40");
}

}  // namespace
}  // namespace softgfx::trace
