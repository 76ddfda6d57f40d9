#include <softgfx/geometry/boundary_loops.h>

#include <map>

#include <softgfx/util/disjoint_sets.h>

namespace softgfx {

std::vector<std::vector<std::uint32_t>> boundary_loop_edges(const HalfEdgeMesh& he, const TopologyReport& report) {
  DisjointSets loops(he.vertex_count());
  for (std::uint32_t e : report.boundary_edge_ids) loops.unite(he.edge_vertices(e)[0], he.edge_vertices(e)[1]);
  // boundary_edge_ids is sorted, so each loop is first met at its smallest edge.
  std::map<std::size_t, std::size_t> loop_of_root;
  std::vector<std::vector<std::uint32_t>> out;
  for (std::uint32_t e : report.boundary_edge_ids) {
    const std::size_t root = loops.find(he.edge_vertices(e)[0]);
    const auto [it, added] = loop_of_root.emplace(root, out.size());
    if (added) out.emplace_back();
    out[it->second].push_back(e);
  }
  return out;
}

}  // namespace softgfx
