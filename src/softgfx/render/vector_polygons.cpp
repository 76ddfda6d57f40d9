// RasterRenderer::vector_polygons: the last frame's visible polygons with their faces' flat-shaded
// colours, for the vector drawing (render/vector_drawing.h).  Weiler–Atherton gives the exact
// visible pieces; the other methods give the whole polygons in the order of their farthest depth.
#include <softgfx/render/detail/raster_impl.h>

#include <algorithm>
#include <numeric>

#include <softgfx/shading/reflection.h>

namespace softgfx {

std::vector<VectorPolygon> RasterRenderer::vector_polygons() const {
  const Impl& m = *impl_;
  // Polygon id → (part, index in the part), as the frame numbered them (parts in order).
  auto locate = [&](std::uint32_t id) {
    const std::size_t p = static_cast<std::size_t>(std::upper_bound(m.poly_base.begin(), m.poly_base.end(), id) - m.poly_base.begin()) - 1;
    return std::pair{p, static_cast<std::size_t>(id - m.poly_base[p])};
  };
  // The flat colour of a polygon's face: the model once, at its source triangle's centroid with
  // the face normal (turned toward the eye for a back face), as the flat program's constant colour.
  auto flat_color = [&](std::uint32_t id) {
    const auto [p, i] = locate(id);
    const ScreenPolygon& poly = m.list.parts[p].polygons[i];
    const raster_detail::MeshData& md = m.meshes[poly.mesh];
    const auto& t = md.triangles[poly.triangle];
    const Vec3f centroid = (md.positions[t[0]] + md.positions[t[1]] + md.positions[t[2]]) * (1.0f / 3.0f);
    const bool back = poly.flags & ScreenPolygon::kBackFacing;
    const Vec3f n = back ? -md.face_normals[poly.triangle] : md.face_normals[poly.triangle];
    Vec3f c{};
    with_reflection_model(m.shading->model(md.material), [&](auto model) {
      constexpr ReflectionModel M = decltype(model)::value;
      const Vec3f tangent = md.tangents.empty() ? Vec3f{} : md.tangents[t[0]] + md.tangents[t[1]] + md.tangents[t[2]];
      c = m.shading->color<M>(md.material, centroid, n, tangent);
    });
    return Rgba{c.x, c.y, c.z, 1};
  };
  std::vector<VectorPolygon> out;
  if (m.options.visibility == Visibility::WeilerAtherton) {
    out.reserve(m.pieces.size());
    for (const VisiblePiece& piece : m.pieces) out.push_back({piece.outline, flat_color(piece.id), piece.id});
    return out;
  }
  struct Entry {
    std::uint32_t id;
    float farthest;
  };
  std::vector<Entry> order;
  for (std::size_t p = 0; p < m.list.parts.size(); ++p) {
    const ScreenPolygonList::Part& part = m.list.parts[p];
    for (std::size_t i = 0; i < part.polygons.size(); ++i) {
      const ScreenPolygon& poly = part.polygons[i];
      float z = INFINITY;
      for (int k = 0; k < poly.count; ++k) z = std::min(z, m.list.vertex(part, part.corners[poly.first + static_cast<std::uint32_t>(k)]).depth);
      order.push_back({m.poly_base[p] + static_cast<std::uint32_t>(i), z});
    }
  }
  // Farthest first (the depth key ζ grows toward the eye); scene order on ties.
  std::stable_sort(order.begin(), order.end(), [](const Entry& a, const Entry& b) { return a.farthest < b.farthest; });
  out.reserve(order.size());
  for (const Entry& e : order) {
    const auto [p, i] = locate(e.id);
    const ScreenPolygonList::Part& part = m.list.parts[p];
    const ScreenPolygon& poly = part.polygons[i];
    VectorPolygon v{{}, flat_color(e.id), e.id};
    for (int k = 0; k < poly.count; ++k) {
      const ScreenVertex& sv = m.list.vertex(part, part.corners[poly.first + static_cast<std::uint32_t>(k)]);
      v.outline.push_back({sv.x, sv.y});
    }
    out.push_back(std::move(v));
  }
  return out;
}

}  // namespace softgfx
