#include <softgfx/raster/clip.h>

#include <array>
#include <cmath>
#include <random>
#include <vector>

#include <gtest/gtest.h>

namespace softgfx {
namespace {

// Vertices: clip x, y, z, w and one attribute.
constexpr int kStride = 5;
using Vert = std::array<float, kStride>;

std::vector<Vert> clip(const std::vector<Vert>& in, unsigned planes = kClipAll, ClipVolume volume = {}) {
  float out[kMaxClipVertices * kMaxClipStride];
  const int n = clip_polygon(in.front().data(), static_cast<int>(in.size()), kStride, planes, volume, out);
  std::vector<Vert> r(static_cast<std::size_t>(n));
  for (int i = 0; i < n; ++i)
    for (int k = 0; k < kStride; ++k) r[static_cast<std::size_t>(i)][static_cast<std::size_t>(k)] = out[i * kStride + k];
  return r;
}

bool has_vertex(const std::vector<Vert>& poly, Vert v, float tol = 1e-5f) {
  for (const Vert& p : poly) {
    bool same = true;
    for (int k = 0; k < kStride; ++k) same &= std::fabs(p[static_cast<std::size_t>(k)] - v[static_cast<std::size_t>(k)]) <= tol;
    if (same) return true;
  }
  return false;
}

TEST(Clip, TriangleInsideIsUnchanged) {
  const std::vector<Vert> tri = {{{0, 0, 0.5f, 1, 7}}, {{0.5f, 0, 0.5f, 1, 8}}, {{0, 0.5f, 0.5f, 1, 9}}};
  EXPECT_EQ(clip(tri), tri);
}

TEST(Clip, TriangleCrossingTheNearPlane) {
  // One vertex in front (z = 1, w = 2), two behind the near plane z = 0 (z = −1).  Along the edge from
  // (0,0,1,2) to (2,0,−1,2) the near plane z = 0 is met at t = ½: (1, 0, 0, 2); attribute likewise.
  const std::vector<Vert> tri = {{{0, 0, 1, 2, 0}}, {{2, 0, -1, 2, 10}}, {{0, 2, -1, 2, 20}}};
  const auto out = clip(tri, kClipNear);
  ASSERT_EQ(out.size(), 3u);
  EXPECT_TRUE(has_vertex(out, {{0, 0, 1, 2, 0}}));
  EXPECT_TRUE(has_vertex(out, {{1, 0, 0, 2, 5}}));
  EXPECT_TRUE(has_vertex(out, {{0, 1, 0, 2, 10}}));
  for (const Vert& v : out) EXPECT_GE(v[2], -1e-6f);
}

TEST(Clip, QuadrilateralWhenTwoVerticesAreInside) {
  // Two vertices in front of the far plane z = w, one beyond it: four vertices come out.
  const std::vector<Vert> tri = {{{0, 0, 0.2f, 1, 0}}, {{0.5f, 0, 0.2f, 1, 0}}, {{0, 0, 1.8f, 1, 16}}};
  const auto out = clip(tri, kClipFar);
  ASSERT_EQ(out.size(), 4u);
  // Edge from (0,0,0.2,1) to (0,0,1.8,1): far plane z = 1 at t = 0.5 → attribute 8.
  EXPECT_TRUE(has_vertex(out, {{0, 0, 1, 1, 8}}));
  // Edge from (0.5,0,0.2,1) to (0,0,1.8,1): t = 0.5 → (0.25, 0, 1, 1, 8).
  EXPECT_TRUE(has_vertex(out, {{0.25f, 0, 1, 1, 8}}));
}

TEST(Clip, EverySidePlane) {
  // A triangle poking out through each side in turn: the new vertices lie on that side, x = ±w or y = ±w.
  struct Case {
    unsigned plane;
    int axis;
    float sign;
  };
  const Case cases[] = {{kClipLeft, 0, -1}, {kClipRight, 0, 1}, {kClipBottom, 1, -1}, {kClipTop, 1, 1}};
  for (const Case& c : cases) {
    Vert far_vertex{{0, 0, 0.5f, 1, 3}};
    far_vertex[static_cast<std::size_t>(c.axis)] = 3 * c.sign;  // outside: |coordinate| = 3w
    Vert a{{0, 0, 0.5f, 1, 0}}, b{{0, 0, 0.5f, 1, 0}};
    a[static_cast<std::size_t>(1 - c.axis)] = 0.5f;
    b[static_cast<std::size_t>(1 - c.axis)] = -0.5f;
    const auto out = clip({a, b, far_vertex});
    ASSERT_EQ(out.size(), 4u) << "plane " << c.plane;
    int on_plane = 0;
    for (const Vert& v : out) {
      EXPECT_LE(c.sign * v[static_cast<std::size_t>(c.axis)], v[3] + 1e-6f) << "plane " << c.plane;
      if (std::fabs(c.sign * v[static_cast<std::size_t>(c.axis)] - v[3]) < 1e-6f) {
        ++on_plane;
        // From the inside vertex (attribute 0, coordinate 0) to the outside one (3, coordinate 3): t = 1/3.
        EXPECT_NEAR(v[4], 1.0f, 1e-6f) << "plane " << c.plane;
      }
    }
    EXPECT_EQ(on_plane, 2) << "plane " << c.plane;
  }
}

TEST(Clip, TrianglesOutsideOrBehindTheEyeVanish) {
  // Wholly beyond the right plane.
  EXPECT_TRUE(clip({{{2, 0, 0.5f, 1, 0}}, {{3, 0, 0.5f, 1, 0}}, {{2, 1, 0.5f, 1, 0}}}).empty());
  // Behind the eye: a perspective projection gives w = z_v < 0 and z < 0 there.
  EXPECT_TRUE(clip({{{0, 0, -1.2f, -1, 0}}, {{0.5f, 0, -1.2f, -1, 0}}, {{0, 0.5f, -2.5f, -2, 0}}}).empty());
  // Behind the eye but with x, y inside ±w's mirror image: only the near plane removes it.
  EXPECT_TRUE(clip({{{-0.1f, 0, -1.2f, -1, 0}}, {{0.1f, 0, -1.2f, -1, 0}}, {{0, 0.1f, -1.2f, -1, 0}}}, kClipNear).empty());
}

TEST(Clip, GuardBandMovesTheSidePlanes) {
  const std::vector<Vert> tri = {{{0, 0, 0.5f, 1, 0}}, {{1.5f, 0, 0.5f, 1, 0}}, {{0, 0.5f, 0.5f, 1, 0}}};
  EXPECT_EQ(clip(tri, kClipAll, {2.0f, 2.0f}), tri);  // inside |x| ≤ 2w
  EXPECT_EQ(clip(tri, kClipAll).size(), 4u);          // crosses x = w
}

TEST(Clip, SharedEdgeGetsBitIdenticalVertices) {
  // Two triangles sharing the edge P–Q that crosses the near plane, listing it in opposite directions.
  const Vert p{{0.3f, -0.7f, 0.77f, 1.3f, 0.1f}}, q{{-0.6f, 0.45f, -0.33f, 0.9f, 0.9f}};
  const Vert r{{0.9f, 0.8f, 0.6f, 1.1f, 0.5f}}, s{{-0.9f, -0.8f, 0.4f, 1.2f, 0.2f}};
  const auto a = clip({p, q, r}, kClipNear), b = clip({q, p, s}, kClipNear);
  int shared = 0;
  for (const Vert& u : a)
    for (const Vert& v : b)
      if (u == v && std::fabs(u[2]) < 1e-6f) ++shared;
  EXPECT_EQ(shared, 1);
}

TEST(Clip, RandomTrianglesEndInsideTheVolumeWithLinearAttributes) {
  std::mt19937 rng(2024);
  std::uniform_real_distribution<float> u(-3, 3);
  const ClipVolume volume;
  for (int trial = 0; trial < 2000; ++trial) {
    std::vector<Vert> tri(3);
    for (Vert& v : tri) {
      v = {{u(rng), u(rng), u(rng), u(rng), 0}};
      // The attribute is an affine function of the clip coordinates: clipping must preserve it.
      v[4] = 2 * v[0] - v[1] + 0.5f * v[2] + 3 * v[3];
    }
    const auto out = clip(tri);
    ASSERT_TRUE(out.empty() || out.size() >= 3u);
    for (const Vert& v : out) {
      const float scale = 1 + std::fabs(v[3]);
      for (int pl = 0; pl < 6; ++pl) EXPECT_GE(volume.distance(pl, v.data()), -1e-5f * scale) << "trial " << trial;
      EXPECT_GE(v[3], -1e-6f) << "trial " << trial;  // |x| ≤ w and 0 ≤ z ≤ w imply w ≥ 0: nothing behind the eye
      EXPECT_NEAR(v[4], 2 * v[0] - v[1] + 0.5f * v[2] + 3 * v[3], 1e-4f * scale) << "trial " << trial;
    }
  }
}

TEST(Clip, OutcodesNameThePlanes) {
  const ClipVolume v;
  EXPECT_EQ(v.outcode(Vec4f{0, 0, 0.5f, 1}), 0u);
  EXPECT_EQ(v.outcode(Vec4f{-2, 0, 0.5f, 1}), unsigned{kClipLeft});
  EXPECT_EQ(v.outcode(Vec4f{2, 2, 0.5f, 1}), unsigned{kClipRight | kClipTop});
  EXPECT_EQ(v.outcode(Vec4f{0, -2, -0.5f, 1}), unsigned{kClipBottom | kClipNear});
  EXPECT_EQ(v.outcode(Vec4f{0, 0, 1.5f, 1}), unsigned{kClipFar});
  // On a plane is inside (the volume is closed).
  EXPECT_EQ(v.outcode(Vec4f{1, -1, 0, 1}), 0u);
}

}  // namespace
}  // namespace softgfx
