// Tessellation: positions on the exact surfaces, exact normals, windings counterclockwise around
// the normals (also under mirroring transforms), the closed flag, triangle counts.
#include <softgfx/scene/tessellate.h>

#include <cmath>
#include <memory>

#include <gtest/gtest.h>

#include <softgfx/geometry/mesh_primitives.h>
#include <softgfx/math/transform3d.h>

namespace softgfx {
namespace {

SceneObject object_of(Shape shape, Mat4 transform = Mat4::identity()) {
  SceneObject o;
  o.shape = std::move(shape);
  o.transform = transform;
  return o;
}

Vec3 v3(Vec3f v) { return to_double(v); }

// Every triangle's geometric normal agrees with its vertex normals (counterclockwise around them).
void expect_windings_follow_normals(const TriangleMesh& m, const std::string& what) {
  for (std::size_t t = 0; t < m.triangles.size(); ++t) {
    const auto& tri = m.triangles[t];
    const Vec3 a = v3(m.positions[tri[0]]), b = v3(m.positions[tri[1]]), c = v3(m.positions[tri[2]]);
    const Vec3 g = cross(b - a, c - a);
    if (length(g) < 1e-12) continue;
    const Vec3 n = v3(m.normals[tri[0]]) + v3(m.normals[tri[1]]) + v3(m.normals[tri[2]]);
    EXPECT_GT(dot(g, n), 0) << what << ": triangle " << t;
  }
}

TEST(Tessellate, SphereVerticesAndNormalsAreExact) {
  const SphereShape s{{1, 2, 3}, 2};
  const TriangleMesh m = tessellate(object_of(s), {16, 8});
  // S segments, R = S/2 rings: S·(2R − 2) triangles (one per segment at each pole).
  EXPECT_EQ(m.triangles.size(), 16u * (2 * 8 - 2));
  EXPECT_TRUE(m.closed);
  ASSERT_EQ(m.uvs.size(), m.positions.size());
  for (std::size_t i = 0; i < m.positions.size(); ++i) {
    const Vec3 d = v3(m.positions[i]) - s.center;
    EXPECT_NEAR(length(d), 2, 1e-5) << "vertex " << i;
    const Vec3 n = v3(m.normals[i]);
    EXPECT_NEAR(length(n), 1, 1e-6) << "vertex " << i;
    EXPECT_NEAR(dot(n, d / 2), 1, 1e-5) << "normal (p − c)/r at vertex " << i;
  }
  expect_windings_follow_normals(m, "sphere");
}

TEST(Tessellate, EllipsoidNormalsFollowTheInverseTranspose) {
  // scale(2,1,1) of the unit sphere: the surface x²/4 + y² + z² = 1 with gradient (x/2, 2y, 2z)
  // ∝ (x/4, y, z).
  const TriangleMesh m = tessellate(object_of(SphereShape{{0, 0, 0}, 1}, scale3d(2, 1, 1)), {24, 12});
  for (std::size_t i = 0; i < m.positions.size(); ++i) {
    const Vec3 p = v3(m.positions[i]);
    EXPECT_NEAR(p.x * p.x / 4 + p.y * p.y + p.z * p.z, 1, 1e-5) << "vertex " << i;
    const Vec3 g = normalize(Vec3{p.x / 4, p.y, p.z});
    EXPECT_NEAR(dot(v3(m.normals[i]), g), 1, 1e-5) << "vertex " << i;
  }
  expect_windings_follow_normals(m, "ellipsoid");
}

TEST(Tessellate, MirroringKeepsFrontsFacingTheNormals) {
  const TriangleMesh m = tessellate(object_of(SphereShape{{0, 0, 0}, 1}, scale3d(-1, 1, 1)), {12, 6});
  expect_windings_follow_normals(m, "mirrored sphere");
  for (std::size_t i = 0; i < m.positions.size(); ++i)
    EXPECT_NEAR(dot(v3(m.normals[i]), v3(m.positions[i])), 1, 1e-5) << "outward at vertex " << i;
  const TriangleMesh q = tessellate(object_of(QuadShape{{0, 0, 0}, {1, 0, 0}, {0, 1, 0}}, reflect_xy()), {});
  expect_windings_follow_normals(q, "mirrored quad");
  EXPECT_NEAR(q.normals[0].z, -1, 1e-7) << "(x, y, z) → (x, y, −z) turns the +z face to −z";
}

TEST(Tessellate, QuadIsTwoTrianglesFacingEdge1CrossEdge2) {
  const QuadShape q{{1, 0, 1}, {2, 0, 0}, {0, 0, -3}};  // (2,0,0) × (0,0,−3) = (0, 6, 0)
  const TriangleMesh m = tessellate(object_of(q), {});
  ASSERT_EQ(m.triangles.size(), 2u);
  ASSERT_EQ(m.positions.size(), 4u);
  EXPECT_FALSE(m.closed);
  for (const Vec3f n : m.normals) EXPECT_EQ(n, (Vec3f{0, 1, 0}));
  EXPECT_EQ(m.positions[2], (Vec3f{3, 0, -2}));  // corner + edge1 + edge2
  EXPECT_EQ(m.uvs[2], (Vec2f{1, 1}));
  expect_windings_follow_normals(m, "quad");
}

TEST(Tessellate, BoxHasOneNormalPerFaceAndIsClosed) {
  const TriangleMesh m = tessellate(object_of(BoxShape{{-1, -2, -3}, {1, 2, 3}}), {});
  EXPECT_EQ(m.triangles.size(), 12u);
  EXPECT_EQ(m.positions.size(), 24u);
  EXPECT_TRUE(m.closed);
  for (std::size_t i = 0; i < m.positions.size(); ++i) {
    const Vec3 n = v3(m.normals[i]), p = v3(m.positions[i]);
    // An axis direction, pointing out of the box: the vertex lies on that face.
    EXPECT_NEAR(std::abs(n.x) + std::abs(n.y) + std::abs(n.z), 1, 1e-7) << "vertex " << i;
    EXPECT_NEAR(dot(n, p), std::abs(n.x) * 1 + std::abs(n.y) * 2 + std::abs(n.z) * 3, 1e-6) << "vertex " << i;
  }
  expect_windings_follow_normals(m, "box");
}

Mesh tetrahedron() {
  Mesh m;
  for (Vec3 p : {Vec3{0, 0, 0}, Vec3{1, 0, 0}, Vec3{0, 1, 0}, Vec3{0, 0, 1}}) m.add_vertex(p);
  m.add_face({0, 2, 1});
  m.add_face({0, 1, 3});
  m.add_face({0, 3, 2});
  m.add_face({1, 2, 3});
  return m;
}

TEST(Tessellate, MeshGetsAreaWeightedVertexNormals) {
  // At vertex 1 = (1,0,0) meet the faces z = 0 (normal −z, area 1/2), y = 0 (−y, area 1/2) and the
  // slanted face (normal (1,1,1)/√3, area √3/2).  Area-weighted: ½(0,0,−1) + ½(0,−1,0) + ½(1,1,1)
  // = (½, 0, 0) → (1, 0, 0).
  auto mesh = std::make_shared<const Mesh>(tetrahedron());
  const TriangleMesh m = tessellate(object_of(MeshShape{"", mesh}), {});
  ASSERT_EQ(m.positions.size(), 4u) << "smooth: one vertex per position";
  EXPECT_TRUE(m.closed);
  for (std::size_t i = 0; i < 4; ++i)
    if (m.positions[i] == Vec3f{1, 0, 0}) {
      EXPECT_NEAR(m.normals[i].x, 1, 1e-6);
      EXPECT_NEAR(m.normals[i].y, 0, 1e-6);
      EXPECT_NEAR(m.normals[i].z, 0, 1e-6);
    }
  expect_windings_follow_normals(m, "tetrahedron");
  // Crease angle 0: every face its own normal, 12 vertices.
  const TriangleMesh flat = tessellate(object_of(MeshShape{"", mesh, 0.0}), {});
  EXPECT_EQ(flat.positions.size(), 12u);
}

TEST(Tessellate, ClosedNeedsWatertightOutwardOrientation) {
  EXPECT_TRUE(is_closed_surface(tetrahedron()));
  // Inside out (every face reversed): closed and oriented, but the volume is negative.
  Mesh inside_out;
  inside_out.positions = tetrahedron().positions;
  for (auto f : {std::array<std::uint32_t, 3>{0, 1, 2}, {0, 3, 1}, {0, 2, 3}, {1, 3, 2}}) inside_out.add_face(f);
  EXPECT_FALSE(is_closed_surface(inside_out));
  // One face missing: open.
  Mesh open;
  open.positions = tetrahedron().positions;
  open.add_face({0, 2, 1});
  open.add_face({0, 1, 3});
  open.add_face({0, 3, 2});
  EXPECT_FALSE(is_closed_surface(open));
  // A cube whose faces do not share vertices (split along "texture seams") is still closed.
  const Mesh box = make_box({0, 0, 0}, {1, 1, 1});
  Mesh split;
  for (std::size_t f = 0; f < box.face_count(); ++f) {
    std::vector<std::uint32_t> face;
    for (std::uint32_t v : box.face(f)) face.push_back(split.add_vertex(box.positions[v]));
    split.add_face(face);
  }
  EXPECT_TRUE(is_closed_surface(split));
}

TEST(Tessellate, FileNormalsAreKept) {
  Mesh m;
  for (Vec3 p : {Vec3{0, 0, 0}, Vec3{1, 0, 0}, Vec3{0, 1, 0}}) m.add_vertex(p);
  m.normals = {normalize(Vec3{0, 1, 1}), Vec3{0, 0, 1}};
  const std::uint32_t pos[] = {0, 1, 2}, nrm[] = {0, 1, 1};
  m.add_face(pos, {}, nrm);
  const TriangleMesh t = tessellate(object_of(MeshShape{"", std::make_shared<const Mesh>(m)}, translate3d(0, 0, 5)), {});
  ASSERT_EQ(t.positions.size(), 3u);
  EXPECT_NEAR(t.normals[0].y, std::sqrt(0.5), 1e-6);
  EXPECT_NEAR(t.normals[1].z, 1, 1e-6);
  EXPECT_EQ(t.positions[1], (Vec3f{1, 0, 5}));
  EXPECT_FALSE(t.closed);
}

TEST(Tessellate, BilinearPatchIsItsQuad) {
  // Degree 1 × 1 with corners in the plane y = 1: P(u, v) = (v, 1, u); P_u × P_v = (0,0,1) × (1,0,0)
  // = (0, 1, 0).
  BezierShape s{{BezierPatch(1, 1, {{0, 1, 0}, {1, 1, 0}, {0, 1, 1}, {1, 1, 1}})}};
  SceneObject o = object_of(s);
  o.tessellation = 4;
  const TriangleMesh m = tessellate(o, {});
  EXPECT_EQ(m.triangles.size(), 2u * 4 * 4);
  for (std::size_t i = 0; i < m.positions.size(); ++i) {
    EXPECT_NEAR(m.positions[i].y, 1, 1e-7) << "vertex " << i;
    EXPECT_NEAR(m.normals[i].y, 1, 1e-6) << "vertex " << i;
  }
  expect_windings_follow_normals(m, "bilinear patch");
}

TEST(Tessellate, TeapotNormalsPointOutOfItsBody) {
  SceneObject o = object_of(TeapotShape{});
  o.tessellation = 6;
  const TriangleMesh m = tessellate(o, {});
  EXPECT_GT(m.triangles.size(), 32u * 6 * 6);
  expect_windings_follow_normals(m, "teapot");
  // On the body (well away from spout and handle, which lie along ±x) the normal points away from
  // the vertical axis: radially outward in xz.
  int checked = 0;
  for (std::size_t i = 0; i < m.positions.size(); ++i) {
    const Vec3 p = v3(m.positions[i]);
    if (std::abs(p.x) < 0.5 && p.y > 0.5 && p.y < 2.0 && std::abs(p.z) > 1.5) {
      EXPECT_GT(v3(m.normals[i]).z * p.z, 0) << "vertex " << i;
      ++checked;
    }
  }
  EXPECT_GT(checked, 4);
}

TEST(Tessellate, SceneTessellationKeepsObjectOrderAndMaterials) {
  Scene s;
  s.objects.push_back(object_of(SphereShape{}));
  s.objects.push_back(object_of(QuadShape{}));
  s.objects.back().material = 3;
  const std::vector<TriangleMesh> meshes = tessellate(s, {8, 4});
  ASSERT_EQ(meshes.size(), 2u);
  EXPECT_EQ(meshes[1].object, 1u);
  EXPECT_EQ(meshes[1].material, 3u);
  EXPECT_EQ(triangle_count(meshes), 8u * 6 + 2);
}

}  // namespace
}  // namespace softgfx

namespace softgfx {
namespace {

// A mesh split by material (one part per usemtl) draws each part from MeshParts, prepared once
// for the whole mesh: the triangles, normals, texture coordinates and closed flag must be exactly
// those of filtering the whole mesh per part (the former way, kept for parts without it), and
// the prepared data must be shared by every part and hold each face once.

// tessellate_window against the whole tessellation: for K = 1 … 5 windows of ⌊kT/K⌋ … ⌊(k+1)T/K⌋
// the triangles, in order, have the whole list's corner values bit for bit, and the count is T.
// With tangents asked for (an anisotropic material's), a window's are the whole's too.
void expect_windows_cut_the_whole(const SceneObject& o, const std::string& what) {
  TessellationLevels levels;
  levels.tangents = true;
  const TriangleMesh whole = tessellate(o, levels);
  const std::size_t t = whole.triangles.size();
  EXPECT_EQ(tessellated_triangle_count(o, levels), t) << what;
  EXPECT_EQ(tessellate(o).triangles, whole.triangles) << what << ": the same triangles without tangents";
  for (std::size_t k = 1; k <= 5; ++k) {
    std::size_t next = 0;
    for (std::size_t s = 0; s < k; ++s) {
      std::size_t total = 0;
      const TriangleMesh part = tessellate_window(o, levels, {t * s / k, t * (s + 1) / k}, &total);
      if (!whole.tangents.empty()) {
        ASSERT_EQ(part.tangents.size(), part.positions.size()) << what;
      }
      EXPECT_EQ(total, t) << what;
      ASSERT_EQ(part.triangles.size(), t * (s + 1) / k - t * s / k) << what << ", share " << s << " of " << k;
      EXPECT_LE(part.positions.size(), 3 * part.triangles.size()) << what << ": only the share's vertices";
      EXPECT_EQ(part.closed, whole.closed) << what;
      for (const auto& tri : part.triangles) {
        const auto& w = whole.triangles[next++];
        for (std::size_t c = 0; c < 3; ++c) {
          EXPECT_EQ(part.positions[tri[c]], whole.positions[w[c]]) << what;
          EXPECT_EQ(part.normals[tri[c]], whole.normals[w[c]]) << what;
          if (!whole.uvs.empty()) {
            EXPECT_EQ(part.uvs[tri[c]], whole.uvs[w[c]]) << what;
          }
          if (!whole.tangents.empty()) {
            EXPECT_EQ(part.tangents[tri[c]], whole.tangents[w[c]]) << what;
          }
        }
      }
    }
    EXPECT_EQ(next, t) << what;
  }
}

TEST(Tessellate, WindowsCutTheWholeTessellationBitForBit) {
  auto tetra = std::make_shared<const Mesh>(tetrahedron());
  expect_windows_cut_the_whole(object_of(MeshShape{"", tetra}), "smooth tetrahedron");
  expect_windows_cut_the_whole(object_of(MeshShape{"", tetra, 0.0}, scale3d(1, -1, 1)), "creased, mirrored tetrahedron");
  // Quads (triangulated), a face repeating a position (its degenerate triangle is dropped) and a
  // crease angle between 0 and 180: computed normals in the general path.
  Mesh grid;
  for (int j = 0; j < 4; ++j)
    for (int i = 0; i < 4; ++i) grid.positions.push_back({double(i), 0.3 * double((i * j) % 3), double(j)});
  for (std::uint32_t j = 0; j < 3; ++j)
    for (std::uint32_t i = 0; i < 3; ++i) {
      const std::uint32_t a = 4 * j + i;
      grid.add_face({a, a + 4, a + 5, a + 1});
    }
  grid.add_face({0, 0, 5});
  expect_windows_cut_the_whole(object_of(MeshShape{"", std::make_shared<const Mesh>(grid), 25.0}), "grid, crease 25");
  expect_windows_cut_the_whole(object_of(MeshShape{"", std::make_shared<const Mesh>(grid)}), "grid, smooth");
  // A face of no area whose third vertex has no other face: that vertex's sum is zero, so the
  // whole mesh's smooth normals take the general loop; a window's own computation must agree.
  Mesh flat_face = grid;
  flat_face.positions.push_back({4, 0, 0});
  flat_face.add_face({0, 1, 16});
  expect_windows_cut_the_whole(object_of(MeshShape{"", std::make_shared<const Mesh>(flat_face)}),
                               "grid with a face of no area");
  // Texture coordinates: the tangents (u directions) of a window's vertices are the whole mesh's,
  // although the window lacks some of the triangles around them.
  Mesh mapped = grid;
  for (const Vec3& q : grid.positions) mapped.texcoords.push_back({q.x * 0.5 + q.z * 0.25, q.z});
  mapped.texcoord_indices = mapped.position_indices;
  const SceneObject uv_grid = object_of(MeshShape{"", std::make_shared<const Mesh>(mapped)});
  TessellationLevels uv_levels;
  uv_levels.tangents = true;
  ASSERT_FALSE(tessellate(uv_grid, uv_levels).tangents.empty());
  EXPECT_TRUE(tessellate(uv_grid).tangents.empty());  // not made unless asked for
  expect_windows_cut_the_whole(uv_grid, "grid with uvs");
  // A window's own tangents under a mirroring transform (the windings reversed), with creased
  // computed normals, and with per-corner texture coordinates that split vertices along a seam.
  expect_windows_cut_the_whole(object_of(MeshShape{"", std::make_shared<const Mesh>(mapped), 25.0}, scale3d(-1, 2, 1)),
                               "mirrored, creased grid with uvs");
  Mesh seamed = mapped;
  seamed.texcoords.push_back({9, 9});
  for (std::size_t c = 0; c < seamed.texcoord_indices.size(); c += 5)
    seamed.texcoord_indices[c] = static_cast<std::uint32_t>(seamed.texcoords.size() - 1);
  expect_windows_cut_the_whole(object_of(MeshShape{"", std::make_shared<const Mesh>(seamed)}, rotate_x(30)),
                               "turned grid with a uv seam");
  Mesh box = make_box({0, 0, 0}, {1, 2, 3});  // the file's normals, one per face
  expect_windows_cut_the_whole(object_of(MeshShape{"", std::make_shared<const Mesh>(box)}), "box with normals");
  expect_windows_cut_the_whole(object_of(SphereShape{{0, 0, 0}, 1}), "sphere");
  SceneObject teapot = object_of(TeapotShape{});
  teapot.tessellation = 4;
  expect_windows_cut_the_whole(teapot, "teapot");
  // The generated shapes' tangents (their parametrisations' u directions), under transforms.
  expect_windows_cut_the_whole(object_of(SphereShape{{1, 0, 0}, 2}, rotate_x(30)), "turned sphere");
  expect_windows_cut_the_whole(object_of(QuadShape{{0, 0, 0}, {2, 0, 0}, {1, 0, -3}}, scale3d(-1, 1, 2)), "mirrored quad");
  expect_windows_cut_the_whole(object_of(BoxShape{{0, 0, 0}, {1, 2, 3}}, rotate_y(20)), "turned box");
  teapot.transform = rotate_z(10);
  expect_windows_cut_the_whole(teapot, "turned teapot");
}

TEST(Tessellate, SplitMeshPartsMatchFilteringTheWholeMesh) {
  // A closed cube of quads, no normals in the file (so they are computed), one material per face
  // except face 4, which has none, and face 5 which shares material 0.
  Mesh cube = make_box({0, 0, 0}, {1, 2, 3});
  cube.normals.clear();
  cube.normal_indices.clear();
  for (const char* n : {"a", "b", "c", "d"}) {
    MeshMaterial m;
    m.name = n;
    cube.materials.push_back(m);
  }
  cube.face_materials = {1, 3, 2, kNoIndex, 0, 0};
  auto mesh = std::make_shared<const Mesh>(cube);
  Scene scene;
  scene.materials.push_back(Material{});
  SceneObject whole = object_of(MeshShape{"cube.obj", mesh, 30.0}, translate3d(1, 2, 3));
  const std::vector<SceneObject> parts = split_by_mesh_materials(scene, whole, "");
  ASSERT_EQ(parts.size(), 5u);  // no material, a, b, c, d
  const auto& first = std::get<MeshShape>(parts[0].shape);
  ASSERT_TRUE(first.parts);
  EXPECT_EQ(first.parts->faces.size(), 6u);
  EXPECT_EQ(first.parts->face_start, (std::vector<std::uint32_t>{0, 2, 3, 4, 5, 6}));
  EXPECT_EQ(first.parts->faces, (std::vector<std::uint32_t>{4, 5, 0, 2, 1, 3}));
  EXPECT_TRUE(first.parts->closed);
  std::size_t triangles = 0;
  for (const SceneObject& p : parts) {
    const auto& shape = std::get<MeshShape>(p.shape);
    EXPECT_EQ(shape.parts, first.parts) << p.name;
    SceneObject filtered = p;
    std::get<MeshShape>(filtered.shape).parts = nullptr;
    const TriangleMesh fast = tessellate(p), slow = tessellate(filtered);
    expect_windows_cut_the_whole(p, p.name + " (a part)");
    expect_windows_cut_the_whole(filtered, p.name + " (filtered)");
    EXPECT_EQ(fast.positions, slow.positions) << p.name;
    EXPECT_EQ(fast.normals, slow.normals) << p.name;
    EXPECT_EQ(fast.uvs, slow.uvs) << p.name;
    EXPECT_EQ(fast.triangles, slow.triangles) << p.name;
    EXPECT_EQ(fast.closed, slow.closed) << p.name;
    EXPECT_TRUE(fast.closed);
    triangles += fast.triangles.size();
    // The polygons: only the part's faces, over only the positions they use.
    const Mesh polys = object_mesh(p);
    const Mesh polys_slow = object_mesh(filtered);
    EXPECT_EQ(polys.face_count(), polys_slow.face_count()) << p.name;
    EXPECT_EQ(polys.positions.size(), 4 * polys.face_count()) << p.name;
    for (std::size_t f = 0; f < polys.face_count(); ++f)
      for (std::size_t k = 0; k < 4; ++k)
        EXPECT_EQ(polys.positions[polys.face(f)[k]], polys_slow.positions[polys_slow.face(f)[k]]) << p.name;
  }
  EXPECT_EQ(triangles, 12u);
  // The scene materials were added once each, named FILE:NAME, found again by name.
  EXPECT_EQ(scene.materials.size(), 5u);
  EXPECT_EQ(scene.materials[parts[1].material].name, "cube.obj:a");
  EXPECT_EQ(split_by_mesh_materials(scene, whole, "").size(), 5u);
  EXPECT_EQ(scene.materials.size(), 5u);
}

}  // namespace
}  // namespace softgfx
