// The generated shapes' polygon meshes in object space: the UV sphere and the parallelogram, with
// exact normals and texture coordinates at every corner (see shape_meshes.h).
#include <softgfx/scene/shape_meshes.h>

#include <algorithm>
#include <initializer_list>
#include <numbers>
#include <span>

#include <softgfx/geometry/shape_u_directions.h>
#include <softgfx/math/portable_trig.h>

namespace softgfx {
namespace {

// A face whose corners use the same index for position, normal and texture coordinate.
void add_attributed_face(Mesh& m, std::initializer_list<std::uint32_t> v) {
  const std::span<const std::uint32_t> idx(v.begin(), v.size());
  m.add_face(idx, idx, idx);
}

}  // namespace

// The UV sphere's (sphere_mesh's) u direction at each of its texture coordinates, in their order.
std::vector<Vec3> sphere_u_directions(int segments) {
  const int S = std::max(segments, 3), R = std::max(S / 2, 2);
  std::vector<Vec3> out;
  out.reserve(static_cast<std::size_t>((R + 1) * (S + 1)));
  for (int i = 0; i <= R; ++i)
    for (int j = 0; j <= S; ++j) out.push_back(sphere_u_direction(2 * std::numbers::pi * (j == S ? 0 : j) / S));
  return out;
}

// UV sphere: vertex (i, j) at polar angle θ = π·i/R from +y and azimuth φ = 2π·j/S, normal
// (p − c)/r exact; the seam column j = S repeats j = 0 with u = 1.  The band quads (i, j),
// (i+1, j), (i+1, j+1), (i, j+1) are counterclockwise seen from outside; at the poles they are
// triangles.
Mesh sphere_mesh(const SphereShape& s, int segments) {
  const int S = std::max(segments, 3), R = std::max(S / 2, 2);
  Mesh m;
  m.reserve(static_cast<std::size_t>((R + 1) * (S + 1)), static_cast<std::size_t>(R * S), static_cast<std::size_t>(4 * R * S));
  for (int i = 0; i <= R; ++i) {
    const double theta = std::numbers::pi * i / R;
    // (portable_sin/cos: the same vertices natively and in the playground, whose C library
    // rounds sin and cos differently for about one angle in thirty.)
    const double st = portable_sin(theta), ct = portable_cos(theta);
    for (int j = 0; j <= S; ++j) {
      const double phi = 2 * std::numbers::pi * (j == S ? 0 : j) / S;
      const Vec3 dir{st * portable_cos(phi), ct, -st * portable_sin(phi)};
      m.add_vertex(s.center + dir * s.radius);
      m.normals.push_back(dir);
      m.texcoords.push_back({double(j) / S, 1.0 - double(i) / R});
    }
  }
  auto at = [&](int i, int j) { return static_cast<std::uint32_t>(i * (S + 1) + j); };
  for (int i = 0; i < R; ++i)
    for (int j = 0; j < S; ++j) {
      const std::uint32_t p00 = at(i, j), p01 = at(i, j + 1), p10 = at(i + 1, j), p11 = at(i + 1, j + 1);
      if (i == 0) add_attributed_face(m, {p00, p10, p11});
      else if (i == R - 1) add_attributed_face(m, {p00, p11, p01});
      else add_attributed_face(m, {p00, p10, p11, p01});
    }
  return m;
}

// The parallelogram with its normal edge1 × edge2 and (u, v) from (0, 0) at the corner.
Mesh quad_mesh(const QuadShape& q) {
  Mesh m;
  for (Vec3 p : {q.corner, q.corner + q.edge1, q.corner + q.edge1 + q.edge2, q.corner + q.edge2}) m.add_vertex(p);
  const Vec3 n = normalize(cross(q.edge1, q.edge2));
  m.normals.assign(4, n);
  m.texcoords = {{0, 0}, {1, 0}, {1, 1}, {0, 1}};
  add_attributed_face(m, {0, 1, 2, 3});
  return m;
}

}  // namespace softgfx
