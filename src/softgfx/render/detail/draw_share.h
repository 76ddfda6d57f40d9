// Sort-last's share of a scene: of the prepared meshes (in scene order) only the triangles
// [first, end) of the whole list are kept, and of each mesh only the vertices they use — either
// cut from the whole prepared scene, or prepared alone (prepare_mesh_share).
// Invariant: every kept triangle keeps its vertices' values and its per-triangle data, and the
// triangles keep their order, so each draws the same fragments as in the whole scene.
#pragma once

#include <cstddef>
#include <vector>

#include <softgfx/render/detail/raster_layout.h>

namespace softgfx::raster_detail {

// Keeps triangles [first, end) of the meshes' triangles counted across meshes in order (end is
// clamped to the total); meshes outside the range keep no triangles and no vertices (they stay in
// the list, so that mesh indices and the attribute layout do not change).
void keep_triangle_share(std::vector<MeshData>& meshes, std::size_t first, std::size_t end);

// The share [⌊share·T/shares⌋, ⌊(share+1)·T/shares⌋) of the scene's T tessellated triangles,
// prepared without preparing the others (tessellate_window: the scene is counted first, then
// each object that reaches the share is tessellated for its part of it): the same meshes as
// prepare_meshes followed by keep_triangle_share.  `total` gets T.
std::vector<MeshData> prepare_mesh_share(const Scene& scene, const RasterOptions& options, ThreadPool& pool, int share,
                                         int shares, std::size_t& total);

// The bytes of the meshes' arrays (their sizes, not capacities).
std::size_t mesh_bytes(const std::vector<MeshData>& meshes);

}  // namespace softgfx::raster_detail
