// The raster renderer's prepared scene: tessellation into float meshes and the per-vertex
// attributes (colour, lighting terms, normals, position, uv) the shading mode interpolates.
// Invariants: every vertex index of a mesh is in range; face normals are computed in double.
#include <softgfx/render/detail/raster_layout.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <optional>

#include <softgfx/math/angle.h>
#include <softgfx/math/detail/unit_vectors4.h>
#include <softgfx/math/portable_trig.h>
#include <softgfx/raster/clip.h>
#include <softgfx/shading/shading.h>
#include <softgfx/scene/scene.h>
#include <softgfx/scene/tessellate.h>
#include <softgfx/util/error.h>
#include <softgfx/util/parallel.h>

namespace softgfx::raster_detail {

Layout attribute_layout(const LayoutNeeds& needs, int groups) {
  const bool gouraud = needs.mode == ShadingMode::Gouraud || needs.mode == ShadingMode::Hybrid;
  const bool phong = needs.mode == ShadingMode::Phong || needs.mode == ShadingMode::Hybrid;
  Layout l;
  const bool shadows = groups > 1;
  if (gouraud) {
    if (needs.any_texture || shadows)
      l.terms = l.add(6 * groups);  // Gouraud must interpolate (D, S) per light group
    else
      l.color = l.add(3);
  }
  if (phong) l.normal = l.add(3);
  if (needs.two_sided && l.count > 0) l.back = l.add(l.count);
  if (phong || shadows) l.position = l.add(3);
  if (needs.any_texture) l.uv = l.add(2);
  if (phong && needs.uv_tangents) l.tangent = l.add(3);
  return l;
}

bool layout_fits(const LayoutNeeds& needs, int groups) {
  const int flat_planes = 6 * groups + (groups > 1 ? 3 : 0) + (needs.any_texture ? 2 : 0);
  return attribute_layout(needs, groups).count <= kMaxClipStride - 4 &&
         (needs.mode != ShadingMode::Flat || flat_planes <= kMaxClipStride - 4);
}

bool wants_uv_tangents(const Scene& scene, std::uint32_t material) {
  const Material& mat = scene.materials[material < scene.materials.size() ? material : 0];
  return is_anisotropic(mat.model) && mat.tangent == Vec3{};
}

MeshData mesh_data(TriangleMesh&& tess, std::optional<float> cos_crease, bool uv_tangents) {
  MeshData md;
  md.material = tess.material;
  md.closed = tess.closed;
  md.positions = std::move(tess.positions);
  md.normals = std::move(tess.normals);
  md.uvs = std::move(tess.uvs);
  md.colors = std::move(tess.colors);
  if (uv_tangents) md.tangents = std::move(tess.tangents);
  md.triangles = std::move(tess.triangles);
  const std::size_t nv = md.positions.size();
  if (!md.tangents.empty()) md.tangents.resize(nv);
  md.normals.resize(nv);  // (the tessellation gives one per position; be safe)
  if (!md.uvs.empty()) md.uvs.resize(nv);
  if (!md.colors.empty()) md.colors.resize(nv);
  // Written in place (sized once, no capacity test per triangle).
  const std::size_t nt = md.triangles.size();
  md.face_normals.resize(nt);
  md.curved.resize(nt);  // zero (Gouraud) unless hybrid shading asks
  const std::array<std::uint32_t, 3>* const triangles = md.triangles.data();
  const Vec3f* const positions = md.positions.data();
  const Vec3f* const normals = md.normals.data();
  Vec3f* const face_normals = md.face_normals.data();
  std::uint8_t* const curved = md.curved.data();
  // The face normal in double (thin triangles lose it in float): normalize(outward_normal), four
  // triangles at a time (detail/unit_vectors4.h: the scalar normalize's bits).
  auto face_vector = [&](std::size_t i) {
    const auto& tri = triangles[i];
    if (std::max({tri[0], tri[1], tri[2]}) >= nv) fail("tessellation produced a vertex index out of range");
    return outward_normal(to_double(positions[tri[0]]), to_double(positions[tri[1]]), to_double(positions[tri[2]]));
  };
  detail::Vec3Lanes4 lanes{};
  std::size_t i = 0;
  for (; i + 4 <= nt; i += 4) {
    for (std::size_t k = 0; k < 4; ++k) {
      const Vec3 n = face_vector(i + k);
      lanes.x[k] = n.x, lanes.y[k] = n.y, lanes.z[k] = n.z;
    }
    detail::make_unit4<detail::NotUnit::Kept>(lanes);
    for (std::size_t k = 0; k < 4; ++k) face_normals[i + k] = to_float(Vec3{lanes.x[k], lanes.y[k], lanes.z[k]});
  }
  for (; i < nt; ++i) face_normals[i] = to_float(normalize(face_vector(i)));
  if (cos_crease)
    for (std::size_t t = 0; t < nt; ++t) {
      const auto& tri = triangles[t];
      curved[t] = is_curved(face_normals[t], normals[tri[0]], normals[tri[1]], normals[tri[2]], *cos_crease) ? 1 : 0;
    }
  return md;
}

TessellationLevels tessellation_levels(const RasterOptions& options) {
  TessellationLevels levels;
  if (options.sphere_segments > 0) levels.sphere_segments = options.sphere_segments;
  if (options.patch_steps > 0) levels.patch_steps = options.patch_steps;
  return levels;
}

std::optional<float> crease_cosine(const RasterOptions& options) {
  if (options.shading != ShadingMode::Hybrid) return std::nullopt;
  return static_cast<float>(portable_cos(radians(options.hybrid_crease_deg)));
}

std::vector<MeshData> prepare_meshes(const Scene& scene, const RasterOptions& options, ThreadPool& pool) {
  std::vector<TriangleMesh> tess = tessellate(scene, tessellation_levels(options));
  const std::optional<float> cos_crease = crease_cosine(options);
  std::vector<MeshData> meshes(tess.size());
  pool.parallel_for(tess.size(), [&](std::size_t i, int) {
    const bool uv_tangents = wants_uv_tangents(scene, tess[i].material);
    meshes[i] = mesh_data(std::move(tess[i]), cos_crease, uv_tangents);
  });
  return meshes;
}

void vertex_attributes(const MeshData& md, const Layout& layout, bool both_sides, const ShadingContext& shading,
                       std::size_t first, std::size_t count, float* out) {
  const std::size_t k = static_cast<std::size_t>(layout.count);
  const Vec3f* pos = md.positions.data() + first;
  const Vec3f* nrm = md.normals.data() + first;
  auto tangent_of = [&](std::size_t i) { return md.tangents.empty() ? Vec3f{} : md.tangents[first + i]; };
  auto put3 = [&](int at, auto value_of) {
    if (at < 0) return;
    for (std::size_t i = 0; i < count; ++i) {
      const Vec3f v = value_of(i);
      float* a = out + i * k + at;
      a[0] = v.x, a[1] = v.y, a[2] = v.z;
    }
  };
  // The side-dependent attributes for the front (normal n) and, where the mesh is seen from both
  // sides, for the back (−n).
  const int sides = both_sides ? 2 : 1;
  for (int side = 0; side < sides; ++side) {
    const float sign = side == 0 ? 1.0f : -1.0f;
    const int shift = side == 0 ? 0 : layout.back;
    with_reflection_model(shading.model(md.material), [&](auto model) {
      constexpr ReflectionModel M = decltype(model)::value;
      if (layout.color >= 0 && !md.colors.empty())
        put3(layout.color + shift, [&](std::size_t i) { return md.colors[first + i]; });
      else if (layout.color >= 0)
        put3(layout.color + shift,
             [&](std::size_t i) { return shading.color<M>(md.material, pos[i], nrm[i] * sign, tangent_of(i)); });
      if (layout.terms >= 0)
        for (std::size_t i = 0; i < count; ++i)
          shading.terms<M>(md.material, pos[i], nrm[i] * sign, out + i * k + static_cast<std::size_t>(layout.terms + shift),
                           tangent_of(i));
    });
    if (layout.normal >= 0) put3(layout.normal + shift, [&](std::size_t i) { return nrm[i] * sign; });
  }
  put3(layout.position, [&](std::size_t i) { return pos[i]; });
  if (layout.uv >= 0)
    for (std::size_t i = 0; i < count; ++i) {
      const Vec2f uv = md.uvs.empty() ? Vec2f{} : md.uvs[first + i];
      out[i * k + static_cast<std::size_t>(layout.uv)] = uv.x;
      out[i * k + static_cast<std::size_t>(layout.uv) + 1] = uv.y;
    }
  put3(layout.tangent, tangent_of);
}

}  // namespace softgfx::raster_detail
