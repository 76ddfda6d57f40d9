#include <softgfx/render/wireframe_normals.h>

#include <softgfx/geometry/normals.h>

namespace softgfx {

std::vector<NormalSegment> face_normal_segments(const Mesh& mesh, double length) {
  std::vector<NormalSegment> out;
  std::vector<Vec3> scratch;
  const std::vector<Vec3> normals = face_normals(mesh);
  for (std::size_t f = 0; f < mesh.face_count(); ++f) {
    if (normals[f] == Vec3{0, 0, 0}) continue;
    const std::span<const Vec3> corners = face_positions(mesh, f, scratch);
    Vec3 centroid{0, 0, 0};
    for (const Vec3& p : corners) centroid += p;
    centroid = centroid / static_cast<double>(corners.size());
    out.push_back({f, centroid, centroid + normals[f] * length});
  }
  return out;
}

void draw_normal_segments(WireframeRenderer& r, std::span<const NormalSegment> segments, Rgba color) {
  for (const NormalSegment& s : segments) r.draw_segment(s.from, s.to, color);
}

}  // namespace softgfx
