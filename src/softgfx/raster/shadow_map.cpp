#include <softgfx/raster/shadow_map.h>

#include <algorithm>
#include <cmath>

#include <softgfx/math/angle.h>
#include <softgfx/math/camera.h>
#include <softgfx/math/portable_tan.h>
#include <softgfx/raster/detail/depth_lanes.h>
#include <softgfx/raster/detail/rasterize.h>
#include <softgfx/raster/detail/tile_binner.h>
#include <softgfx/util/error.h>
#include <softgfx/util/parallel.h>

namespace softgfx {
namespace {

// Spots up to this cutoff get one perspective map; wider ones a cube.
constexpr double kMaxSpotCutoffDeg = 60.0;

Vec3 up_for(Vec3 dir) { return std::fabs(dir.y) > 0.99 ? Vec3{0, 0, 1} : Vec3{0, 1, 0}; }

ShadowFace make_face(const Camera& camera, int resolution, float texel_size) {
  ShadowFace f;
  f.view = view_transform(camera, resolution, resolution);
  const Mat4 m = f.view.view_to_clip * f.view.world_to_view;
  for (std::size_t i = 0; i < 4; ++i)
    for (std::size_t j = 0; j < 4; ++j) f.world_to_clip[i][j] = static_cast<float>(m.m[i][j]);
  f.texel_size = texel_size;
  return f;
}

// The farthest a point of `bounds` can be from p.
double max_distance(const MeshBounds& b, Vec3 p) {
  double d = 0;
  for (int k = 0; k < 8; ++k) {
    const Vec3 c{(k & 1) ? b.hi.x : b.lo.x, (k & 2) ? b.hi.y : b.lo.y, (k & 4) ? b.hi.z : b.lo.z};
    d = std::max(d, length(c - p));
  }
  return d;
}

Vec4f apply(const float (&m)[4][4], Vec3f p) {
  return {m[0][0] * p.x + m[0][1] * p.y + m[0][2] * p.z + m[0][3], m[1][0] * p.x + m[1][1] * p.y + m[1][2] * p.z + m[1][3],
          m[2][0] * p.x + m[2][1] * p.y + m[2][2] * p.z + m[2][3], m[3][0] * p.x + m[3][1] * p.y + m[3][2] * p.z + m[3][3]};
}

bool is_cube(const Light& light) {
  if (light.type == LightType::Directional) return false;
  return !(light.type == LightType::Spot && light.cutoff_deg <= kMaxSpotCutoffDeg);
}

}  // namespace

int shadow_face_count(const Light& light) { return is_cube(light) ? 6 : 1; }

int budget_shadow_resolution(int requested, int image_width, int image_height, std::size_t faces) {
  if (requested < 1) fail("shadow resolution must be positive");
  if (faces == 0) return requested;
  const long long side = std::max({image_width, image_height, 1});
  const long long image_cap = std::max<long long>(kMinImageShadowResolution, kShadowTexelsPerPixel * side);
  long long r = std::min<long long>(requested, image_cap);
  // The largest r with faces · r² ≤ budget (isqrt by floating point, then corrected).
  const double per_face = static_cast<double>(kShadowTexelBudget) / static_cast<double>(faces);
  long long fit = static_cast<long long>(std::sqrt(per_face));
  while (fit > 0 && static_cast<double>(fit) * static_cast<double>(fit) > per_face) --fit;
  while (static_cast<double>(fit + 1) * static_cast<double>(fit + 1) <= per_face) ++fit;
  r = std::min(r, fit);
  if (r < std::min(requested, kMinShadowResolution))
    fail("shadow maps: " + std::to_string(faces) + " map faces of at least " + std::to_string(kMinShadowResolution) +
         "x" + std::to_string(kMinShadowResolution) + " texels exceed the shadow-map budget of " +
         std::to_string(kShadowTexelBudget) + " texels (use fewer shadow-casting lights or turn shadows off)");
  return static_cast<int>(r);
}

ShadowMap::ShadowMap(const Light& light, const MeshBounds& bounds_in, int resolution, double bias_texels)
    : resolution_(resolution), bias_(static_cast<float>(bias_texels)) {
  MeshBounds bounds = bounds_in;
  if (bounds.empty()) bounds.add({0, 0, 0});
  const float res = static_cast<float>(resolution);
  if (light.type == LightType::Directional) {
    // An orthographic view along the light's direction whose window holds the scene's bounding sphere.
    const Vec3 dir = normalize(light.direction);
    const Vec3 c = bounds.center();
    const double r = std::max(length(bounds.extent()) / 2, 1e-6);
    const CameraPose pose{c - dir * (2 * r), c, up_for(dir), 0};
    faces_.push_back(make_face(Camera::orthographic(pose, 2 * r, 1.0, 0.5 * r, 3.5 * r), resolution,
                               static_cast<float>(2 * r) / res));
    return;
  }
  const Vec3 pos = light.type == LightType::Area ? light.area_center() : light.position;
  light_position_ = to_float(pos);
  const double far = std::max(max_distance(bounds, pos) * 1.01, 1e-3);
  const double near = far * 1e-3;
  if (!is_cube(light)) {
    const Vec3 axis = normalize(light.direction);
    const double fov = 2 * light.cutoff_deg + 2;
    const CameraPose pose{pos, pos + axis, up_for(axis), 0};
    faces_.push_back(make_face(Camera::perspective_fov(pose, fov, 1.0, near, far), resolution,
                               static_cast<float>(2 * portable_tan(radians(fov) / 2)) / res));
    return;
  }
  // A cube of six 90° faces around the light: +x, −x, +y, −y, +z, −z.
  cube_ = true;
  const Vec3 dirs[6] = {{1, 0, 0}, {-1, 0, 0}, {0, 1, 0}, {0, -1, 0}, {0, 0, 1}, {0, 0, -1}};
  for (const Vec3& d : dirs) {
    const CameraPose pose{pos, pos + d, up_for(d), 0};
    faces_.push_back(make_face(Camera::perspective_fov(pose, 90.0, 1.0, near, far), resolution, 2.0f / res));
  }
}

void ShadowMap::render(std::span<const GeometryMesh> meshes, ThreadPool& pool) {
  // Both sides of every surface cast shadows.
  std::vector<GeometryMesh> two_sided(meshes.begin(), meshes.end());
  for (GeometryMesh& m : two_sided) m.cull_back_faces = false;
  for (ShadowFace& f : faces_) {
    f.depth.reset({0, 0, resolution_, resolution_});
    render_depth(two_sided, f.view, pool, f.depth);
  }
}

const ShadowFace& ShadowMap::face_for(Vec3f p) const {
  if (!cube_) return faces_[0];
  // The cube face of the major axis of the direction from the light: its 90° frustum holds p.
  const Vec3f d = p - light_position_;
  const float ax = std::fabs(d.x), ay = std::fabs(d.y), az = std::fabs(d.z);
  if (ax >= ay && ax >= az) return faces_[d.x >= 0 ? 0 : 1];
  if (ay >= az) return faces_[d.y >= 0 ? 2 : 3];
  return faces_[d.z >= 0 ? 4 : 5];
}

float ShadowMap::visibility(Vec3f p, Vec3f n) const {
  const ShadowFace& f = face_for(p);
  const bool persp = f.view.perspective;
  Vec4f c = apply(f.world_to_clip, p);
  if (persp && c.w <= 0) return 1.0f;  // behind the light: outside its map (and its cone)
  // One texel's world size at p, then the normal offset.
  const float texel = persp ? f.texel_size * c.w : f.texel_size;
  const float offset = bias_ * texel;
  c = apply(f.world_to_clip, p + n * offset);
  if (persp && c.w <= 0) return 1.0f;
  const float inv_w = 1.0f / c.w;
  const float res = static_cast<float>(resolution_);
  const float x = (c.x * inv_w + 1.0f) * 0.5f * res, y = (1.0f - c.y * inv_w) * 0.5f * res;
  // The point's depth along the light's axis, minus the tolerance, as a depth key: a texel hides
  // the point when its key is larger (nearer the light); keys fall as depth grows.
  const double z = (persp ? static_cast<double>(c.w) : f.view.near + (f.view.far - f.view.near) * c.z) - offset;
  const float point_key = f.view.depth_key().from_view_z(std::max(z, 1e-30));
  // 2 × 2 percentage-closer filter: bilinear weights of the four texel centres around (x, y).
  const float s = x - 0.5f, t = y - 0.5f;
  const float fs = std::floor(s), ft = std::floor(t);
  const int i0 = static_cast<int>(fs), j0 = static_cast<int>(ft);
  const float a = s - fs, b = t - ft;
  float lit = 0;
  for (int dj = 0; dj < 2; ++dj)
    for (int di = 0; di < 2; ++di) {
      const float w = (di ? a : 1 - a) * (dj ? b : 1 - b);
      const int i = i0 + di, j = j0 + dj;
      bool texel_lit = true;
      if (cube_) {
        // A cube face's border texels stand in for its neighbour's (no light leaks along the seams).
        texel_lit = f.depth.key(std::clamp(i, 0, resolution_ - 1), std::clamp(j, 0, resolution_ - 1)) <= point_key;
      } else if (i >= 0 && j >= 0 && i < resolution_ && j < resolution_) {
        texel_lit = f.depth.key(i, j) <= point_key;  // outside the map nothing is known to occlude
      }
      if (texel_lit) lit += w;
    }
  return lit;
}

void render_depth(std::span<const GeometryMesh> meshes, const ViewTransform& view, ThreadPool& pool, ZBuffer& depth) {
  ScreenPolygonList list;
  run_geometry_stage(meshes, view, GeometryOptions{}, {}, pool, list);
  const ScreenRect viewport{0, 0, view.width, view.height};
  const TileGrid grid(viewport);
  TileBins<RasterEdges> bins;
  bins.reset(grid, list.parts.size());
  pool.parallel_for(list.parts.size(), [&](std::size_t p, int) {
    const ScreenPolygonList::Part& part = list.parts[p];
    for (const ScreenPolygon& poly : part.polygons)
      for_each_fan_triangle(list, part, poly, viewport, [&](const RasterTriangle& t, const std::uint32_t*) {
        bins.add(p, t.bounds, static_cast<const RasterEdges&>(t));
      });
  });
  pool.parallel_for(static_cast<std::size_t>(grid.count()), [&](std::size_t tile, int) {
    const ScreenRect rect = grid.tile(static_cast<int>(tile));
    for (std::size_t p = 0; p < bins.parts(); ++p)
      for (const RasterEdges& e : bins.get(p, static_cast<int>(tile)))
        rasterize(e, rect, [&](int x, int y, unsigned mask, simd::F8 z) {
          depth.test_and_write(x, y, mask, z, DepthTest::Less);
        });
  });
}

}  // namespace softgfx
