// Ranks that each read only their share of an OBJ file (K = 1 … 5, in-process ranks) agree on the
// whole mesh's closedness — is_closed_surface of the whole mesh, closed or open, welded across
// split seams or not — and each holds the whole mesh's vertex normals at its corners.
#include <softgfx/distribute/mesh_share_closure.h>

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <string>

#include <softgfx/distribute/thread_world.h>
#include <softgfx/geometry/closed_surface.h>
#include <softgfx/geometry/mesh_primitives.h>
#include <softgfx/geometry/obj_io.h>

namespace softgfx::distribute {
namespace {

// A torus of n × m quads whose seam vertices are repeated (column n equals column 0, row m row
// 0, the same values): closed only once equal positions are welded.
Mesh split_seam_torus(int n, int m) {
  Mesh t;
  auto angle = [](int i, int count) { return 2 * std::numbers::pi * (i % count) / count; };
  for (int j = 0; j <= m; ++j)
    for (int i = 0; i <= n; ++i) {
      const double u = angle(i, n), v = angle(j, m);
      t.add_vertex({(2 + 0.5 * std::cos(v)) * std::cos(u), 0.5 * std::sin(v), -(2 + 0.5 * std::cos(v)) * std::sin(u)});
    }
  auto at = [&](int i, int j) { return static_cast<std::uint32_t>(j * (n + 1) + i); };
  for (int j = 0; j < m; ++j)
    for (int i = 0; i < n; ++i) t.add_face({at(i, j), at(i + 1, j), at(i + 1, j + 1), at(i, j + 1)});
  return t;
}

Mesh without_face(const Mesh& m, std::size_t skip, bool reverse_instead) {
  Mesh out;
  out.positions = m.positions;
  for (std::size_t f = 0; f < m.face_count(); ++f) {
    std::vector<std::uint32_t> face(m.face(f).begin(), m.face(f).end());
    if (f == skip && !reverse_instead) continue;
    if (f == skip) std::reverse(face.begin(), face.end());
    out.add_face(face);
  }
  return out;
}

// Every K: each rank's share agrees on is_closed_surface(whole) and has corner_normals(whole).
void check_agreement(const Mesh& mesh, const VertexNormalOptions& options) {
  const std::string text = format_obj(mesh);
  const Mesh whole = parse_obj(text, "m.obj");
  const bool expected = is_closed_surface(whole);
  const CornerNormals cn = corner_normals(whole, options);
  const std::size_t t = triangle_count(whole);
  for (int k = 1; k <= 5; ++k) {
    run_ranks(k, [&](Communicator& c) {
      const auto r = static_cast<std::size_t>(c.rank()), kk = static_cast<std::size_t>(k);
      const MeshShare s = parse_obj_share(text, "m.obj", t * r / kk, t * (r + 1) / kk, options);
      EXPECT_TRUE(s.whole.streamed);
      EXPECT_EQ(agree_closed(c, s.closure), expected) << "K = " << k << ", rank " << r;
      for (std::size_t i = 0; i < s.mesh.face_count(); ++i)
        for (std::uint32_t j = 0; j < s.mesh.face_size(i); ++j) {
          const std::uint32_t wc = whole.face_begin(s.first_face + i) + j;
          EXPECT_EQ(s.mesh.normals[s.mesh.normal_indices[s.mesh.face_begin(i) + j]], cn.normals[cn.index(whole, wc)]);
        }
    });
  }
}

TEST(MeshShareClosure, RanksAgreeThatAWeldedTorusIsClosedWithItsNormals) {
  const Mesh torus = split_seam_torus(12, 8);
  ASSERT_TRUE(is_closed_surface(torus));
  check_agreement(torus, {NormalWeighting::Area, 180.0});
  check_agreement(torus, {NormalWeighting::Area, 20.0});
}

TEST(MeshShareClosure, RanksAgreeThatAHoleOrAFlippedFaceOpensIt) {
  const Mesh torus = split_seam_torus(12, 8);
  for (const std::size_t f : {std::size_t{0}, std::size_t{50}, std::size_t{95}}) {
    const Mesh holed = without_face(torus, f, false), flipped = without_face(torus, f, true);
    ASSERT_FALSE(is_closed_surface(holed));
    ASSERT_FALSE(is_closed_surface(flipped));
    check_agreement(holed, {NormalWeighting::Area, 180.0});
    check_agreement(flipped, {NormalWeighting::Area, 180.0});
  }
}

TEST(MeshShareClosure, RanksAgreeOnABoxInsideOut) {
  const Mesh box = make_box({0, 0, 0}, {1, 2, 3});
  ASSERT_TRUE(is_closed_surface(box));
  check_agreement(box, {NormalWeighting::Angle, 180.0});
  Mesh inside_out = box;
  for (std::size_t f = 0; f < box.face_count(); ++f) inside_out = without_face(inside_out, f, true);
  ASSERT_FALSE(is_closed_surface(inside_out));  // paired edges, a negative volume
  check_agreement(inside_out, {NormalWeighting::Angle, 180.0});
}

}  // namespace
}  // namespace softgfx::distribute
