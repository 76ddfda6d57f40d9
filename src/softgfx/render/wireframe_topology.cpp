#include <softgfx/render/wireframe_topology.h>

#include <softgfx/geometry/half_edge.h>

namespace softgfx {

void draw_mesh_topology(WireframeRenderer& r, const Mesh& mesh, Rgba boundary, Rgba non_manifold) {
  const HalfEdgeMesh he(mesh);
  const TopologyReport t = analyse_topology(he);
  const auto draw = [&](std::uint32_t e, Rgba c) {
    const auto [a, b] = he.edge_vertices(e);
    r.draw_segment(mesh.positions[a], mesh.positions[b], c);
  };
  for (std::uint32_t e : t.boundary_edge_ids) draw(e, boundary);
  for (std::uint32_t e : t.non_manifold_edge_ids) draw(e, non_manifold);
}

}  // namespace softgfx
