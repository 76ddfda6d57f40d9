// keep_triangle_share: a contiguous range of the scene's triangles, each mesh compacted to the
// vertices its kept triangles use (old index → new index in first-use order).
#include <softgfx/render/detail/draw_share.h>

#include <algorithm>
#include <cstdint>
#include <limits>

#include <softgfx/scene/scene.h>
#include <softgfx/util/error.h>
#include <softgfx/scene/tessellate.h>
#include <softgfx/scene/triangle_share.h>
#include <softgfx/util/parallel.h>

namespace softgfx::raster_detail {
namespace {

template <typename T>
void keep_indexed(std::vector<T>& values, const std::vector<std::uint32_t>& kept) {
  if (values.empty()) return;
  std::vector<T> out;
  out.reserve(kept.size());
  for (std::uint32_t v : kept) out.push_back(values[v]);
  values = std::move(out);
}

template <typename T>
void keep_range(std::vector<T>& values, std::size_t begin, std::size_t end) {
  if (values.empty()) return;
  values = std::vector<T>(values.begin() + static_cast<std::ptrdiff_t>(begin), values.begin() + static_cast<std::ptrdiff_t>(end));
}

}  // namespace

void keep_triangle_share(std::vector<MeshData>& meshes, std::size_t first, std::size_t end) {
  std::size_t base = 0;  // the first triangle of mesh m in the whole list
  constexpr std::uint32_t kUnused = std::numeric_limits<std::uint32_t>::max();
  for (MeshData& md : meshes) {
    const std::size_t n = md.triangles.size();
    const std::size_t b = std::clamp(first, base, base + n) - base, e = std::clamp(end, base, base + n) - base;
    base += n;
    if (b == 0 && e == n) continue;
    keep_range(md.triangles, b, e);
    keep_range(md.face_normals, b, e);
    keep_range(md.curved, b, e);
    std::vector<std::uint32_t> new_index(md.positions.size(), kUnused), kept;
    for (auto& tri : md.triangles)
      for (std::uint32_t& v : tri) {
        if (new_index[v] == kUnused) {
          new_index[v] = static_cast<std::uint32_t>(kept.size());
          kept.push_back(v);
        }
        v = new_index[v];
      }
    keep_indexed(md.positions, kept);
    keep_indexed(md.normals, kept);
    keep_indexed(md.uvs, kept);
    keep_indexed(md.colors, kept);
  }
}

std::vector<MeshData> prepare_mesh_share(const Scene& scene, const RasterOptions& options, ThreadPool& pool, int share,
                                         int shares, std::size_t& total) {
  const TessellationLevels levels = tessellation_levels(options);
  const std::size_t n = scene.objects.size();
  std::vector<std::size_t> count(n);
  pool.parallel_for(n, [&](std::size_t i, int) { count[i] = tessellated_triangle_count(scene.objects[i], levels); });
  const SceneTriangleShare dealt = scene_triangle_share(count, share, shares);
  total = dealt.total;
  const std::optional<float> cos_crease = crease_cosine(options);
  std::vector<MeshData> meshes(n);
  pool.parallel_for(n, [&](std::size_t i, int) {
    // The object's part of the share (empty for the objects outside it, which keep their material
    // and closedness: the attribute layout depends on every mesh's).
    const TriangleWindow& window = dealt.windows[i];
    std::size_t made = 0;
    meshes[i] = mesh_data(tessellate_window(scene.objects[i], object_levels(scene, scene.objects[i], levels), window, &made), cos_crease,
                          wants_uv_tangents(scene, scene.objects[i].material));
    if (made != count[i]) fail("an object's triangles were counted twice differently");
  });
  return meshes;
}

std::size_t mesh_bytes(const std::vector<MeshData>& meshes) {
  std::size_t bytes = 0;
  for (const MeshData& md : meshes)
    bytes += md.positions.size() * sizeof(Vec3f) + md.normals.size() * sizeof(Vec3f) + md.uvs.size() * sizeof(Vec2f) +
             md.colors.size() * sizeof(Vec3f) + md.triangles.size() * sizeof(md.triangles[0]) +
             md.face_normals.size() * sizeof(Vec3f) + md.curved.size();
  return bytes;
}

}  // namespace softgfx::raster_detail
