// read_scene_share: the objects counted (a counted mesh file by its summary, every other object by
// its tessellation's count), the share dealt, each counted file's share read, closedness agreed.
#include <softgfx/distribute/scene_share.h>

#include <memory>
#include <vector>

#include <softgfx/distribute/mesh_share_closure.h>
#include <softgfx/geometry/mesh_io.h>
#include <softgfx/geometry/mesh_share.h>
#include <softgfx/render/detail/raster_layout.h>
#include <softgfx/scene/tessellate.h>
#include <softgfx/scene/triangle_share.h>
#include <softgfx/util/error.h>

namespace softgfx::distribute {
namespace {

// A counted mesh file not read yet.
MeshShape* pending_share(SceneObject& object) {
  auto* shape = std::get_if<MeshShape>(&object.shape);
  return shape && shape->share && !shape->share->read ? shape : nullptr;
}

}  // namespace

void read_scene_share(Communicator& comm, Scene& scene, const RenderOptions& options) {
  const TessellationLevels levels = raster_detail::tessellation_levels(render_raster_options(options));
  const std::size_t n = scene.objects.size();
  std::vector<std::size_t> count(n);
  for (std::size_t i = 0; i < n; ++i) {
    SceneObject& o = scene.objects[i];
    if (MeshShape* s = pending_share(o); s && (comm.size() == 1 || needs_tangents(scene, o))) {
      // One rank's share is the whole mesh, which the whole reader reads in less memory; a vertex's
      // u tangent sums the whole tessellation's triangles around it: the whole mesh.
      s->mesh = std::make_shared<const Mesh>(load_mesh(s->share->path));
      s->share.reset();
    }
    const MeshShape* s = pending_share(o);
    count[i] = s ? s->share->object_triangles : tessellated_triangle_count(o, object_levels(scene, o, levels));
  }
  const SceneTriangleShare dealt = scene_triangle_share(count, comm.rank(), comm.size());
  for (std::size_t i = 0; i < n; ++i) {
    SceneObject& o = scene.objects[i];
    MeshShape* s = pending_share(o);
    if (!s) continue;
    MeshFileShare& share = *s->share;
    const TriangleWindow& w = dealt.windows[i];
    // The normals the whole mesh would get (tessellate.cpp: area-weighted within the crease angle).
    MeshShare read = read_mesh_share(share.path, w.begin, w.end, {NormalWeighting::Area, s->crease_angle_deg},
                                     TriangleCounting::Drawn, o.transform);
    if (read.whole.drawn_triangles != share.object_triangles)
      fail(o.name + ": " + share.path + " changed while the scene was read");
    share.first = read.first_triangle;
    share.world_bounds = read.whole.world_bounds;
    share.closed = agree_closed(comm, read.closure);
    share.read = true;
    s->mesh = std::make_shared<const Mesh>(std::move(read.mesh));
  }
}

std::size_t mesh_triangles_held(const Scene& scene) {
  std::size_t n = 0;
  for (const SceneObject& o : scene.objects)
    if (const auto* s = std::get_if<MeshShape>(&o.shape); s && s->mesh)
      for (std::size_t f = 0; f < s->mesh->face_count(); ++f) {
        const std::size_t corners = s->mesh->face(f).size();
        n += corners > 2 ? corners - 2 : 0;
      }
  return n;
}

}  // namespace softgfx::distribute
