// Test helpers of the ray tracer (used by the *_test.cpp files only): procedural closed meshes
// with exactly shared vertices, random rays and a brute-force nearest hit to check the BVH by.
#pragma once

#include <array>
#include <cmath>
#include <cstdint>
#include <random>
#include <vector>

#include <gtest/gtest.h>

#include <softgfx/trace/triangle.h>

namespace softgfx::trace::testing {

struct TriangleSoup {
  std::vector<Vec3f> vertices;                      // shared by index
  std::vector<std::array<std::uint32_t, 3>> faces;  // counterclockwise seen from outside
  std::array<Vec3f, 3> triangle(std::size_t f) const {
    return {vertices[faces[f][0]], vertices[faces[f][1]], vertices[faces[f][2]]};
  }
};

// A UV sphere of `rings` × `segments` (poles are single vertices), each vertex's radius scaled by
// a random factor in [1 − jitter, 1 + jitter]: still closed, since every vertex is stored once.
inline TriangleSoup make_sphere(Vec3f center, float radius, int rings, int segments, float jitter = 0,
                                std::uint32_t seed = 1) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<float> u(1 - jitter, 1 + jitter);
  TriangleSoup s;
  const double pi = 3.14159265358979323846;
  s.vertices.push_back(center + Vec3f{0, radius * u(rng), 0});  // north pole
  for (int r = 1; r < rings; ++r)
    for (int k = 0; k < segments; ++k) {
      const double th = pi * r / rings, ph = 2 * pi * k / segments;
      const Vec3f d{float(std::sin(th) * std::cos(ph)), float(std::cos(th)), float(-std::sin(th) * std::sin(ph))};
      s.vertices.push_back(center + d * (radius * u(rng)));
    }
  s.vertices.push_back(center + Vec3f{0, -radius * u(rng), 0});  // south pole
  auto ring = [&](int r, int k) { return std::uint32_t(1 + (r - 1) * segments + (k % segments)); };
  const auto south = std::uint32_t(s.vertices.size() - 1);
  for (int k = 0; k < segments; ++k) s.faces.push_back({0, ring(1, k), ring(1, k + 1)});
  for (int r = 1; r + 1 < rings; ++r)
    for (int k = 0; k < segments; ++k) {
      s.faces.push_back({ring(r, k), ring(r + 1, k), ring(r + 1, k + 1)});
      s.faces.push_back({ring(r, k), ring(r + 1, k + 1), ring(r, k + 1)});
    }
  for (int k = 0; k < segments; ++k) s.faces.push_back({ring(rings - 1, k), south, ring(rings - 1, k + 1)});
  return s;
}

// Adds a soup's triangles to a scene geometry (SceneGeometry or any type with its add_triangle),
// each tagged with its face index as the object and `closed` as the culling flag.
template <class Geometry>
void add_soup_triangles(Geometry& g, const TriangleSoup& soup, bool closed) {
  for (std::size_t f = 0; f < soup.faces.size(); ++f) {
    const auto t = soup.triangle(f);
    g.add_triangle(t[0], t[1], t[2], {static_cast<std::uint32_t>(f), closed});
  }
}

// The same tree node for node: depth, primitive order, and every node's index, count and box
// (a Bvh; a template so that this header needs only the triangle types).
template <class Tree>
void expect_same_bvh(const Tree& a, const Tree& b) {
  ASSERT_EQ(a.nodes.size(), b.nodes.size());
  EXPECT_EQ(a.depth, b.depth);
  EXPECT_EQ(a.prim_indices, b.prim_indices);
  for (std::size_t k = 0; k < a.nodes.size(); ++k) {
    const auto &x = a.nodes[k], &y = b.nodes[k];
    ASSERT_TRUE(x.index == y.index && x.count == y.count && x.bounds.lo == y.bounds.lo && x.bounds.hi == y.bounds.hi)
        << "node " << k;
  }
}

inline Vec3f random_unit(std::mt19937& rng) {
  std::normal_distribution<float> n(0, 1);
  for (;;) {
    const Vec3f v{n(rng), n(rng), n(rng)};
    const float l = length(v);
    if (l > 1e-3f) return v / l;
  }
}

// The nearest hit over all triangles (t = inf when none), with the same watertight test.
inline float brute_force_nearest(const TriangleSoup& s, Ray ray) {
  const TriangleRay pre(ray.dir);
  float best = kInfinity;
  for (std::size_t f = 0; f < s.faces.size(); ++f) {
    const auto t = s.triangle(f);
    TriangleHit h;
    if (intersect_triangle(ray, pre, t[0], t[1], t[2], h) && h.t < best) best = h.t;
  }
  return best;
}

}  // namespace softgfx::trace::testing
