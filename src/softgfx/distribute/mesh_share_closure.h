// The whole mesh's closedness when each rank has read only its share of the mesh file
// (geometry/mesh_share.h): every rank's ShareClosure goes to rank 0, which combines them in rank
// order (closed_from_shares) and sends the verdict back, so every rank decides back-face culling
// as one process does with the whole mesh.
// Invariant: every rank gets the same answer, is_closed_surface of the whole mesh when the ranks'
// shares are the K shares of its triangles in rank order.
#pragma once

#include <softgfx/distribute/communicator.h>
#include <softgfx/geometry/mesh_share.h>

namespace softgfx::distribute {

// Every rank calls it with its share's closure facts; all get the whole mesh's closedness.
bool agree_closed(Communicator& comm, const ShareClosure& mine);

}  // namespace softgfx::distribute
