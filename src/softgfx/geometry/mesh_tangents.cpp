// Lengyel's per-triangle ∂p/∂u, summed per vertex and orthogonalised (mesh_tangents.h); computed in
// double, stored in float like the rest of a triangle mesh.
#include <softgfx/geometry/mesh_tangents.h>

#include <cmath>

namespace softgfx {

std::vector<Vec3f> uv_tangents(std::span<const Vec3f> positions, std::span<const Vec3f> normals,
                               std::span<const Vec2f> uvs, std::span<const std::array<std::uint32_t, 3>> triangles) {
  std::vector<Vec3> sum(positions.size());
  auto as_double = [](Vec3f p) { return Vec3(p.x, p.y, p.z); };
  for (const auto& t : triangles) {
    const Vec3 p0 = as_double(positions[t[0]]);
    const Vec3 e1 = as_double(positions[t[1]]) - p0, e2 = as_double(positions[t[2]]) - p0;
    const double du1 = double(uvs[t[1]].x) - uvs[t[0]].x, dv1 = double(uvs[t[1]].y) - uvs[t[0]].y;
    const double du2 = double(uvs[t[2]].x) - uvs[t[0]].x, dv2 = double(uvs[t[2]].y) - uvs[t[0]].y;
    const double det = du1 * dv2 - du2 * dv1;
    if (!(std::abs(det) > 1e-20) || !std::isfinite(det)) continue;  // no u direction: the uvs are collinear
    const Vec3 tangent = (e1 * dv2 - e2 * dv1) / det;
    if (!std::isfinite(length_squared(tangent))) continue;
    for (std::uint32_t k : t) sum[k] += tangent;
  }
  std::vector<Vec3f> out(positions.size());
  for (std::size_t i = 0; i < positions.size(); ++i) {
    const Vec3 n = i < normals.size() ? as_double(normals[i]) : Vec3{};
    const Vec3 t = sum[i] - n * dot(n, sum[i]);  // Gram–Schmidt against the (unit) normal
    const double len = length(t);
    if (len > 0 && len > 1e-9 * length(sum[i])) out[i] = to_float(t / len);
  }
  return out;
}

}  // namespace softgfx
