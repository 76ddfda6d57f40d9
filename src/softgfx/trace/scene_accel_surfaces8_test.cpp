// SceneAccel::triangle_surfaces8 (AVX2) and its scalar twin against SceneAccel::surface, the
// definition: for hits of random rays, eight at a time under random lane masks, the lanes
// returned are exactly the triangles without baked radiance, and each of them holds surface()'s
// position, geometric and shading normal bit for bit.
#include <softgfx/trace/scene_accel.h>

#include <gtest/gtest.h>

#include <bit>
#include <cmath>
#include <random>
#include <vector>

#include <softgfx/math/transform3d.h>

namespace softgfx::trace {
namespace {

// Scene objects of the mixed geometry below, by what their primitives are.
enum SurfacesObject : std::uint32_t { kSurfacesWithNormals, kSurfacesFlat, kSurfacesBaked, kSurfacesSphere, kSurfacesQuad };

struct SurfacesRayHit {
  Ray ray;
  Hit hit;
};

std::vector<SurfacesRayHit> hits_of_random_rays(const SceneAccel& accel, std::mt19937& rng, int rays) {
  std::uniform_real_distribution<float> u(-1, 1);
  std::vector<SurfacesRayHit> out;
  for (int k = 0; k < rays; ++k) {
    Ray r{{u(rng) * 0.2f, u(rng) * 0.2f, -6.0f}, normalize(Vec3f{u(rng) * 0.45f, u(rng) * 0.45f, 1.0f})};
    Hit h;
    if (accel.intersect(r, h)) out.push_back({r, h});
  }
  return out;
}

bool same_surface_float(float a, float b) { return std::bit_cast<std::uint32_t>(a) == std::bit_cast<std::uint32_t>(b); }

// Every hit of `found` in groups of eight, under random masks, by both versions; returns the lanes
// taken.  `taken(sp)` says which hits the batch should take.
template <typename Taken>
std::size_t expect_surfaces_of_hits(const SceneAccel& accel, const std::vector<SurfacesRayHit>& found, std::mt19937& rng,
                                    const char* what, Taken taken) {
  std::size_t lanes = 0, differ = 0;
  for (std::size_t first = 0; first + 8 <= found.size(); first += 8) {
    Hit hits[8];
    for (int k = 0; k < 8; ++k) hits[k] = found[first + std::size_t(k)].hit;
    const unsigned mask = first % 3 == 0 ? 0xffu : unsigned(rng()) & 0xffu;
    for (const bool simd : {true, false}) {
      TriangleSurfaces8 out;
      const unsigned got = simd ? accel.triangle_surfaces8(hits, mask, true, out)
                                : accel.triangle_surfaces8_scalar(hits, mask, true, out);
      for (int k = 0; k < 8; ++k) {
        const SurfacePoint sp = accel.surface(found[first + std::size_t(k)].ray, hits[k]);
        const bool expected = (mask >> k & 1u) && taken(sp);
        EXPECT_EQ(bool(got >> k & 1u), expected) << what << " lane " << k << (simd ? " (AVX2)" : " (scalar)");
        if (!expected) continue;
        lanes += simd;
        const Vec3f want[3] = {sp.position, sp.geometric_normal, sp.shading_normal};
        const float (*have[3])[8] = {out.position, out.geometric_normal, out.shading_normal};
        for (int q = 0; q < 3; ++q) {
          const bool same = same_surface_float(have[q][0][k], want[q].x) && same_surface_float(have[q][1][k], want[q].y) &&
                            same_surface_float(have[q][2][k], want[q].z);
          if (!same && differ++ < 5)
            ADD_FAILURE() << what << (simd ? " (AVX2)" : " (scalar)") << ": hit " << first + std::size_t(k)
                          << ", part " << q;
        }
      }
    }
  }
  EXPECT_EQ(differ, 0u) << what;
  return lanes;
}

TEST(SceneAccelSurfaces8, LanesAreSurfacesOfTrianglesWithoutBakedRadiance) {
  std::mt19937 rng(3);
  std::uniform_real_distribution<float> u(-1, 1);
  SceneGeometry g;
  // A field of small triangles across the view, three kinds interleaved (vertex normals that are
  // random, some turned against the face, one pair summing to zero at the midpoint of an edge; no
  // normals; baked radiance), a sphere and a quad among them.
  for (int k = 0; k < 600; ++k) {
    const Vec3f c{u(rng) * 2.5f, u(rng) * 2.5f, 2.0f + u(rng)};
    const Vec3f v0 = c + Vec3f{u(rng), u(rng), u(rng)} * 0.4f, v1 = c + Vec3f{u(rng), u(rng), u(rng)} * 0.4f,
                v2 = c + Vec3f{u(rng), u(rng), u(rng)} * 0.4f;
    TriangleShading sh;
    const std::uint32_t kind = std::uint32_t(k % 3);
    if (kind == kSurfacesWithNormals) {
      sh.has_normals = true;
      for (Vec3f& n : sh.normals) n = normalize(Vec3f{u(rng), u(rng), u(rng)});
      if (k % 7 == 0) sh.normals[1] = -sh.normals[0];
    } else if (kind == kSurfacesBaked) {
      sh.has_radiance = true;
      sh.has_normals = k % 2 == 0;
      for (Vec3f& n : sh.normals) n = {0, 0, -1};
      for (Vec3f& r : sh.radiance) r = {0.5f, 0.25f, 1.0f};
    }
    g.add_triangle(v0, v1, v2, {kind, false}, sh);
  }
  g.add_sphere({0.5, -0.5, 2.5}, 0.6, Mat4::identity(), {kSurfacesSphere, true});
  g.add_quad({-1.5, 0.8, 2.2}, {1, 0, 0.2}, {0, 1, 0}, {kSurfacesQuad, false});
  const SceneAccel accel(std::move(g));
  const std::vector<SurfacesRayHit> found = hits_of_random_rays(accel, rng, 6000);
  ASSERT_GT(found.size(), 2000u);
  const std::size_t lanes = expect_surfaces_of_hits(accel, found, rng, "mixed", [](const SurfacePoint& sp) {
    return sp.tag.object == kSurfacesWithNormals || sp.tag.object == kSurfacesFlat;
  });
  EXPECT_GT(lanes, found.size() / 4);
}

TEST(SceneAccelSurfaces8, AllTrianglesTakeEveryLaneOfTheMask) {
  // Only triangles, some with vertex normals: every lane of the mask is taken (no lane test).
  std::mt19937 rng(8);
  std::uniform_real_distribution<float> u(-1, 1);
  SceneGeometry g;
  for (int k = 0; k < 400; ++k) {
    const Vec3f c{u(rng) * 2.5f, u(rng) * 2.5f, 2.0f + u(rng)};
    TriangleShading sh;
    sh.has_normals = k % 2 == 1;
    for (Vec3f& n : sh.normals) n = normalize(Vec3f{u(rng), u(rng), 1.0f});
    g.add_triangle(c + Vec3f{-0.5f, -0.3f, u(rng) * 0.3f}, c + Vec3f{0.5f, -0.3f, u(rng) * 0.3f},
                   c + Vec3f{0.0f, 0.5f, u(rng) * 0.3f}, {std::uint32_t(k % 2), true}, sh);
  }
  const SceneAccel accel(std::move(g));
  const std::vector<SurfacesRayHit> found = hits_of_random_rays(accel, rng, 4000);
  ASSERT_GT(found.size(), 2000u);
  const std::size_t lanes = expect_surfaces_of_hits(accel, found, rng, "triangles", [](const SurfacePoint&) { return true; });
  EXPECT_GT(lanes, found.size() / 2);
}

}  // namespace
}  // namespace softgfx::trace
