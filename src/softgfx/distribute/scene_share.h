// Sort-last rendering's share of a scene read from its mesh files: each rank reads only the faces
// of its share of every counted mesh file (load_scene_for_shares, scene/scene_json.h), with the
// streaming share reader (geometry/mesh_share.h), so its memory falls as the ranks grow.
// Invariant: the shares are dealt from the objects' counts exactly as the raster renderer deals
// them (scene_triangle_share), and each share carries the whole mesh's closedness (agree_closed)
// and bounds, so the ranks' images composite to the one-process image bit for bit.
#pragma once

#include <cstddef>

#include <softgfx/distribute/communicator.h>
#include <softgfx/pipeline/render_scene.h>

namespace softgfx::distribute {

// Every rank calls it with the same scene and options, before rendering its depth share: each
// counted mesh file's share is read into its MeshShape (read whole instead by one rank, or where
// the object needs the whole tessellation's u tangents), then the ranks agree on each one's
// closedness (collective, in object order).  Objects already read are left as they are.
void read_scene_share(Communicator& comm, Scene& scene, const RenderOptions& options);

// The triangles (Σ max(n_f − 2, 0)) of the mesh files' faces this rank holds, each object's mesh
// counted once per object: the whole meshes', or the shares read.
std::size_t mesh_triangles_held(const Scene& scene);

}  // namespace softgfx::distribute
