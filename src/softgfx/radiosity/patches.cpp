// Scene → radiosity patches (see patches.h): grids on quads, subdivided triangles elsewhere,
// area lights as emitting grids of the same power, corners welded per surface.
#include <softgfx/radiosity/patches.h>

#include <algorithm>
#include <cmath>
#include <unordered_map>

#include <softgfx/scene/tessellate.h>
#include <softgfx/shading/materials.h>
#include <softgfx/util/error.h>
#include <softgfx/util/format.h>

namespace softgfx::radiosity {
namespace {

// Appends patches and welds their corners per surface.
class Builder {
 public:
  Builder(PatchSet& set, double size, std::size_t max_patches) : set_(set), size_(size), max_(max_patches) {}

  // A source polygon of surface `surface` (an object, or a light numbered after the objects).
  void polygon(std::vector<Vec3> poly, std::uint32_t surface, std::uint32_t object, Color rho, Color e) {
    // Drop repeated corners (the poles of a UV sphere, degenerate faces).
    std::vector<Vec3> clean;
    for (const Vec3& p : poly)
      if (clean.empty() || length(p - clean.back()) > 1e-12 * size_) clean.push_back(p);
    while (clean.size() > 1 && length(clean.front() - clean.back()) <= 1e-12 * size_) clean.pop_back();
    if (clean.size() < 3 || !(polygon_area(clean) > 0)) return;
    const Vec3 n = polygon_normal(clean);
    if (clean.size() == 4) {
      const Quad q{clean[0], clean[1], clean[2], clean[3]};
      try {
        check_quad(q, "patch");
        quad_grid(q, n, surface, object, rho, e);
        return;
      } catch (const Error&) {
        // A non-planar or non-convex quad: two triangles instead.
      }
    }
    for (std::size_t k = 1; k + 1 < clean.size(); ++k) triangle_grid(clean[0], clean[k], clean[k + 1], n, surface, object, rho, e);
  }

 private:
  std::uint32_t vertex(Vec3 p, Vec3 n, std::uint32_t surface) {
    // Corners weld within one surface and one plane orientation, so that vertex radiosities never
    // average across a crease (a floor and a wall meeting at a corner keep their own values).
    const double q = size_ * 1e-4;
    const Key k{std::llround(p.x / q), std::llround(p.y / q), std::llround(p.z / q), std::llround(n.x * 1e3),
                std::llround(n.y * 1e3), std::llround(n.z * 1e3), surface};
    auto [it, inserted] = vertex_of_.try_emplace(k, 0);
    if (inserted) {
      it->second = static_cast<std::uint32_t>(set_.vertices.size());
      set_.vertices.push_back(p);
      set_.vertex_object.push_back(surface);
    }
    return it->second;
  }

  void patch(std::span<const Vec3> poly, Vec3 n, std::uint32_t surface, std::uint32_t object, Color rho, Color e) {
    const double area = polygon_area(poly);
    if (!(area > 0)) return;
    if (set_.patches.size() >= max_)
      fail("radiosity: more than " + std::to_string(max_) + " patches at patch size " + format_number(size_) +
           " (choose a larger patch_size)");
    Patch p;
    p.polygon.count = static_cast<int>(poly.size());
    for (std::size_t k = 0; k < poly.size(); ++k) {
      p.polygon.v[k] = poly[k];
      p.corners[k] = vertex(poly[k], n, surface);
    }
    p.area = area;
    p.centre = polygon_centroid(poly);
    p.normal = polygon_normal(poly);
    p.tangent = normalize(poly[1] - poly[0]);
    p.reflectance = rho;
    p.emission = e;
    p.object = object;
    set_.patches.push_back(p);
  }

  int steps(double length_along) const { return std::max(1, static_cast<int>(std::ceil(length_along / size_ - 1e-9))); }

  void quad_grid(const Quad& q, Vec3 n, std::uint32_t surface, std::uint32_t object, Color rho, Color e) {
    const int nu = steps(std::max(length(q[1] - q[0]), length(q[2] - q[3])));
    const int nv = steps(std::max(length(q[3] - q[0]), length(q[2] - q[1])));
    auto at = [&](int i, int j) {
      const double u = static_cast<double>(i) / nu, v = static_cast<double>(j) / nv;
      return q[0] * ((1 - u) * (1 - v)) + q[1] * (u * (1 - v)) + q[2] * (u * v) + q[3] * ((1 - u) * v);
    };
    for (int j = 0; j < nv; ++j)
      for (int i = 0; i < nu; ++i) {
        const Vec3 cell[4] = {at(i, j), at(i + 1, j), at(i + 1, j + 1), at(i, j + 1)};
        patch(cell, n, surface, object, rho, e);
      }
  }

  void triangle_grid(Vec3 a, Vec3 b, Vec3 c, Vec3 n, std::uint32_t surface, std::uint32_t object, Color rho, Color e) {
    const int k = steps(std::max({length(b - a), length(c - b), length(a - c)}));
    auto at = [&](int i, int j) { return a + (b - a) * (static_cast<double>(i) / k) + (c - a) * (static_cast<double>(j) / k); };
    // k² triangles with the orientation of (a, b, c): k(k+1)/2 upright, k(k−1)/2 inverted.
    for (int j = 0; j < k; ++j)
      for (int i = 0; i + j < k; ++i) {
        const Vec3 up[3] = {at(i, j), at(i + 1, j), at(i, j + 1)};
        patch(up, n, surface, object, rho, e);
        if (i + j + 1 < k) {
          const Vec3 down[3] = {at(i + 1, j), at(i + 1, j + 1), at(i, j + 1)};
          patch(down, n, surface, object, rho, e);
        }
      }
  }

  struct Key {
    long long x, y, z, nx, ny, nz;
    std::uint32_t surface;
    bool operator==(const Key&) const = default;
  };
  struct KeyHash {
    std::size_t operator()(const Key& k) const {
      std::size_t h = k.surface;
      for (long long v : {k.x, k.y, k.z, k.nx, k.ny, k.nz}) h = (h ^ static_cast<std::size_t>(v)) * 0x9E3779B97F4A7C15ull;
      return h;
    }
  };
  PatchSet& set_;
  double size_;
  std::size_t max_;
  std::unordered_map<Key, std::uint32_t, KeyHash> vertex_of_;
};

}  // namespace

double automatic_patch_size(const Scene& scene) {
  const MeshBounds b = world_bounds(scene);
  if (b.empty()) return 1;
  const Vec3 e = b.extent();
  const double longest = std::max({e.x, e.y, e.z});
  return longest > 0 ? longest / 24 : 1;
}

PatchSet make_patches(const Scene& scene, const PatchOptions& options) {
  PatchSet set;
  set.patch_size = options.patch_size > 0 ? options.patch_size : automatic_patch_size(scene);
  if (!(set.patch_size > 0) || !std::isfinite(set.patch_size)) fail("radiosity: the patch size must be a positive number");
  check_material_indices(scene);  // the one rule of every renderer (shading/materials.h)
  Builder builder(set, set.patch_size, options.max_patches);
  for (std::size_t o = 0; o < scene.objects.size(); ++o) {
    const SceneObject& object = scene.objects[o];
    const Material& m = scene.materials.at(object.material);
    const Color rho = clamp(diffuse_albedo(m), 0.0, 0.999);  // the BRDF's diffuse lobe (shading/brdf.h)
    const Mesh mesh = world_polygons(object);  // every renderer's polygons (scene/tessellate.h)
    std::vector<Vec3> poly;
    for (std::size_t f = 0; f < mesh.face_count(); ++f) {
      poly.clear();
      for (std::uint32_t v : mesh.face(f)) poly.push_back(mesh.positions[v]);
      builder.polygon(poly, static_cast<std::uint32_t>(o), static_cast<std::uint32_t>(o), rho, Color{});
    }
  }
  for (std::size_t l = 0; l < scene.lights.size(); ++l) {
    const Light& light = scene.lights[l];
    if (light.type != LightType::Area) continue;
    const double area = length(cross(light.edge1, light.edge2));
    if (!(area > 0)) continue;
    // The same total power: E · area = color per channel.
    const Color e = light.color / area;
    builder.polygon({light.corner, light.corner + light.edge1, light.corner + light.edge1 + light.edge2,
                     light.corner + light.edge2},
                    static_cast<std::uint32_t>(scene.objects.size() + l), kLightPatch, Color{}, e);
  }
  return set;
}

}  // namespace softgfx::radiosity
