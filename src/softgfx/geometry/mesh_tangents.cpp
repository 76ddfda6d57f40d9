// Lengyel's per-triangle ∂p/∂u, summed per vertex and orthogonalised (mesh_tangents.h); computed in
// double, stored in float like the rest of a triangle mesh.
#include <softgfx/geometry/mesh_tangents.h>

#include <cmath>

#include <softgfx/geometry/uv_tangent_terms.h>

namespace softgfx {

bool triangle_u_tangent(Vec3f p0f, Vec3f p1f, Vec3f p2f, Vec2f uv0, Vec2f uv1, Vec2f uv2, Vec3& out) {
  auto as_double = [](Vec3f p) { return Vec3(p.x, p.y, p.z); };
  const Vec3 p0 = as_double(p0f);
  const Vec3 e1 = as_double(p1f) - p0, e2 = as_double(p2f) - p0;
  const double du1 = double(uv1.x) - uv0.x, dv1 = double(uv1.y) - uv0.y;
  const double du2 = double(uv2.x) - uv0.x, dv2 = double(uv2.y) - uv0.y;
  const double det = du1 * dv2 - du2 * dv1;
  if (!(std::abs(det) > 1e-20) || !std::isfinite(det)) return false;  // no u direction: the uvs are collinear
  out = (e1 * dv2 - e2 * dv1) / det;
  return std::isfinite(length_squared(out));
}

Vec3f orthonormal_u_tangent(Vec3 sum, Vec3f normal) {
  const Vec3 n(normal.x, normal.y, normal.z);
  const Vec3 t = sum - n * dot(n, sum);  // Gram–Schmidt against the (unit) normal
  const double len = length(t);
  return len > 0 && len > 1e-9 * length(sum) ? to_float(t / len) : Vec3f{};
}

std::vector<Vec3f> uv_tangents(std::span<const Vec3f> positions, std::span<const Vec3f> normals,
                               std::span<const Vec2f> uvs, std::span<const std::array<std::uint32_t, 3>> triangles) {
  std::vector<Vec3> sum(positions.size());
  for (const auto& t : triangles) {
    Vec3 tangent{};
    if (!triangle_u_tangent(positions[t[0]], positions[t[1]], positions[t[2]], uvs[t[0]], uvs[t[1]], uvs[t[2]], tangent)) continue;
    for (std::uint32_t k : t) sum[k] += tangent;
  }
  std::vector<Vec3f> out(positions.size());
  for (std::size_t i = 0; i < positions.size(); ++i) out[i] = orthonormal_u_tangent(sum[i], i < normals.size() ? normals[i] : Vec3f{});
  return out;
}

}  // namespace softgfx
