// The boundary loops of a mesh as lists of edges: the connected components of the boundary
// edges (edges with one face), joined through shared vertices, as analyse_topology counts them.
// Invariant: every boundary edge is in exactly one loop; loops are ordered by their smallest edge
// id and list their edge ids in increasing order.
#pragma once

#include <cstdint>
#include <vector>

#include <softgfx/geometry/half_edge.h>

namespace softgfx {

std::vector<std::vector<std::uint32_t>> boundary_loop_edges(const HalfEdgeMesh& he, const TopologyReport& report);

}  // namespace softgfx
