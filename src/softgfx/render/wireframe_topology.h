// The topological defects of a mesh drawn over its wireframe: the boundary edges (one face) and
// the non-manifold edges (more than two faces) of analyse_topology, each in its own colour.
// Invariant: exactly the edges that `mesh info` counts as boundary or non-manifold are drawn.
#pragma once

#include <softgfx/geometry/mesh.h>
#include <softgfx/render/wireframe.h>

namespace softgfx {

void draw_mesh_topology(WireframeRenderer& r, const Mesh& mesh, Rgba boundary, Rgba non_manifold);

}  // namespace softgfx
