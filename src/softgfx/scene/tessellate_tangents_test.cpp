// The tessellation's u directions (TriangleMesh::tangents) of every object kind against their
// parametrisations, derived by hand: a quad's edge1, a box face's u axis, a sphere's longitude,
// a patch's ∂P/∂u, all carried by the object's transform; made only where asked (anisotropic
// materials without a tangent of their own).
#include <softgfx/scene/tessellate.h>

#include <cmath>
#include <memory>
#include <numbers>

#include <gtest/gtest.h>

#include <softgfx/geometry/mesh_primitives.h>
#include <softgfx/math/transform3d.h>

namespace softgfx {
namespace {

SceneObject tangent_test_object(Shape shape, Mat4 transform = Mat4::identity()) {
  SceneObject o;
  o.shape = std::move(shape);
  o.transform = transform;
  return o;
}

TessellationLevels with_tangents(int steps = 0) {
  TessellationLevels l;
  if (steps > 0) l.patch_steps = l.sphere_segments = steps;
  l.tangents = true;
  return l;
}

void expect_vec_near(Vec3f a, Vec3 b, double tol, const std::string& what) {
  EXPECT_NEAR(a.x, b.x, tol) << what;
  EXPECT_NEAR(a.y, b.y, tol) << what;
  EXPECT_NEAR(a.z, b.z, tol) << what;
}

TEST(TessellateTangents, QuadTakesEdge1UnderItsTransform) {
  // A parallelogram in y = 0 whose edges are not perpendicular: u runs along edge1 = (2, 0, 0).
  const QuadShape q{{0, 0, 0}, {2, 0, 0}, {1, 0, -3}};
  const TriangleMesh m = tessellate(tangent_test_object(q), with_tangents());
  ASSERT_EQ(m.tangents.size(), m.positions.size());
  for (const Vec3f t : m.tangents) expect_vec_near(t, {1, 0, 0}, 1e-7, "quad");
  // Rotated 90° about z: x̂ → ŷ; mirrored in x: edge1 → −x̂ (the windings flip, u does not).
  for (const Vec3f t : tessellate(tangent_test_object(q, rotate_z(90)), with_tangents()).tangents)
    expect_vec_near(t, {0, 1, 0}, 1e-7, "rotated quad");
  for (const Vec3f t : tessellate(tangent_test_object(q, scale3d(-1, 1, 1)), with_tangents()).tangents)
    expect_vec_near(t, {-1, 0, 0}, 1e-7, "mirrored quad");
}

// The box's faces by their normals: u to the right seen from outside, +x on top and bottom.
Vec3 box_u_by_hand(Vec3 n) {
  if (n.z > 0.5) return {1, 0, 0};
  if (n.z < -0.5) return {-1, 0, 0};
  if (n.x > 0.5) return {0, 0, -1};
  if (n.x < -0.5) return {0, 0, 1};
  return {1, 0, 0};  // ±y
}

TEST(TessellateTangents, BoxFacesTakeTheirUAxes) {
  const BoxShape b{{0, 0, 0}, {1, 2, 3}};
  const TriangleMesh m = tessellate(tangent_test_object(b), with_tangents());
  ASSERT_EQ(m.tangents.size(), m.positions.size());
  ASSERT_EQ(m.positions.size(), 24u);  // 4 per face: one normal per face
  for (std::size_t i = 0; i < m.positions.size(); ++i)
    expect_vec_near(m.tangents[i], box_u_by_hand(to_double(m.normals[i])), 1e-7, "box vertex " + std::to_string(i));
  // Rotated 90° about y (x → −z, z → x): the face now facing +x was the +z face, u = R·x̂ = −ẑ.
  const Mat4 r = rotate_y(90);
  const TriangleMesh turned = tessellate(tangent_test_object(b, r), with_tangents());
  for (std::size_t i = 0; i < turned.positions.size(); ++i) {
    const Vec3 n = to_double(turned.normals[i]);
    const Vec3 object_n = apply_direction(inverse(r), n);
    expect_vec_near(turned.tangents[i], apply_direction(r, box_u_by_hand(object_n)), 1e-7, "turned box");
    if (n.x > 0.5) expect_vec_near(turned.tangents[i], {0, 0, -1}, 1e-7, "turned box, +x face");
  }
}

TEST(TessellateTangents, SphereTakesItsLongitude) {
  const SphereShape s{{1, 2, 3}, 2};
  const TriangleMesh m = tessellate(tangent_test_object(s), with_tangents(16));
  ASSERT_EQ(m.tangents.size(), m.positions.size());
  for (std::size_t i = 0; i < m.positions.size(); ++i) {
    const Vec3 n = to_double(m.normals[i]);
    // ∂p/∂φ ∝ (−sin φ, 0, −cos φ) with φ = 2πu; away from the poles that is ŷ × n.
    const double phi = 2 * std::numbers::pi * m.uvs[i].x;
    expect_vec_near(m.tangents[i], {-std::sin(phi), 0, -std::cos(phi)}, 1e-6, "sphere vertex " + std::to_string(i));
    if (std::fabs(n.y) < 0.99) expect_vec_near(m.tangents[i], normalize(cross(Vec3{0, 1, 0}, n)), 1e-6, "ŷ × n");
  }
  // Turned on its side (rotate 90° about x: y → z), the longitude turns with it: ẑ × n.
  const TriangleMesh side = tessellate(tangent_test_object(s, rotate_x(90)), with_tangents(16));
  for (std::size_t i = 0; i < side.positions.size(); ++i) {
    const Vec3 n = to_double(side.normals[i]);
    if (std::fabs(n.z) < 0.99) expect_vec_near(side.tangents[i], normalize(cross(Vec3{0, 0, 1}, n)), 1e-6, "turned sphere");
  }
}

TEST(TessellateTangents, BezierPatchTakesItsDerivativeAlongU) {
  // P(u, v) = (u², v, u) (controls along u: x 0, 0, 1; z 0, 0.5, 1): ∂P/∂u = (2u, 0, 1).
  std::vector<Vec3> cp;
  const double x[3] = {0, 0, 1}, z[3] = {0, 0.5, 1};
  for (int i = 0; i <= 2; ++i)
    for (int j = 0; j <= 1; ++j) cp.push_back({x[i], double(j), z[i]});
  const BezierShape b{{BezierPatch(2, 1, std::move(cp))}};
  const TriangleMesh m = tessellate(tangent_test_object(b, translate3d(5, 0, 0)), with_tangents(4));
  ASSERT_EQ(m.tangents.size(), m.positions.size());
  for (std::size_t i = 0; i < m.positions.size(); ++i) {
    const double u = m.uvs[i].x;
    expect_vec_near(m.tangents[i], normalize(Vec3{2 * u, 0, 1}), 1e-6, "patch vertex " + std::to_string(i));
    EXPECT_NEAR(m.positions[i].x, 5 + u * u, 1e-6);  // the vertex is P(u, v) moved by the transform
  }
}

TEST(TessellateTangents, TeapotTangentsAreUnitAndOrthogonalToTheNormals) {
  SceneObject teapot = tangent_test_object(TeapotShape{}, rotate_y(30));
  teapot.tessellation = 6;
  const TriangleMesh m = tessellate(teapot, with_tangents());
  ASSERT_EQ(m.tangents.size(), m.positions.size());
  for (std::size_t i = 0; i < m.positions.size(); ++i) {
    EXPECT_NEAR(length(to_double(m.tangents[i])), 1, 1e-6) << i;
    EXPECT_NEAR(dot(to_double(m.tangents[i]), to_double(m.normals[i])), 0, 1e-6) << i;
  }
}

TEST(TessellateTangents, OnlyAnisotropicMaterialsWithoutATangentGetThem) {
  Scene scene;
  Material phong, ward, ward_named, as;
  phong.name = "phong";
  ward.name = "ward";
  ward.model = ReflectionModel::Ward;
  ward_named = ward;
  ward_named.name = "ward-named";
  ward_named.tangent = {1, 0, 0};
  as.name = "as";
  as.model = ReflectionModel::AshikhminShirley;
  scene.materials = {phong, ward, ward_named, as};
  auto mapped = std::make_shared<Mesh>(make_box({0, 0, 0}, {1, 1, 1}));
  for (std::size_t i = 0; i < mapped->positions.size(); ++i) mapped->texcoords.push_back({mapped->positions[i].x, mapped->positions[i].y});
  mapped->texcoord_indices = mapped->position_indices;
  const Shape shapes[] = {SphereShape{{0, 0, 0}, 1}, QuadShape{{0, 0, 0}, {1, 0, 0}, {0, 1, 0}},
                          BoxShape{{0, 0, 0}, {1, 1, 1}}, MeshShape{"", mapped}};
  for (std::uint32_t mat = 0; mat < 4; ++mat)
    for (const Shape& sh : shapes) {
      SceneObject o = tangent_test_object(sh);
      o.material = mat;
      scene.objects.push_back(o);
    }
  const PreparedScene p = prepare_scene(scene, TessellationLevels{8, 4});
  for (std::size_t i = 0; i < p.meshes.size(); ++i) {
    const bool wanted = p.meshes[i].material == 1 || p.meshes[i].material == 3;
    EXPECT_EQ(needs_tangents(scene, scene.objects[i]), wanted) << i;
    EXPECT_EQ(p.meshes[i].tangents.size(), wanted ? p.meshes[i].positions.size() : 0u) << "object " << i;
  }
  // Without a scene nothing asks for them.
  EXPECT_TRUE(tessellate(scene.objects[4]).tangents.empty());
}

}  // namespace
}  // namespace softgfx
