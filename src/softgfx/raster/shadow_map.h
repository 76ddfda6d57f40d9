// Shadow maps (Williams 1978, "Casting curved shadows on curved surfaces"): the notes decide
// whether a point P is in shadow by asking whether anything lies between P and the light; a shadow
// map answers that for a whole frame at once by rendering the scene's depth from the light with the
// same geometry stage and rasterizer (the rasterizer as a service).  P is lit when its own depth
// from the light is not larger than the map's at P's position.
//   directional light: one orthographic map along the light's direction, covering the scene;
//   spot light: one perspective map along its axis (cutoff ≤ 60°), else a cube;
//   point light (and an area light, at its centre): a cube of six 90° perspective maps.
// Against shadow acne (a surface shadowing itself because the map samples it at other points and
// rounds its depth) the lookup point is moved along the surface normal by `bias` texels of the map
// (normal offset) and compared with a tolerance of `bias` texels (in depth units along the light's
// axis).  Visibility is filtered over the 2 × 2 nearest texels (percentage-closer filtering,
// Reeves et al. 1987), so it lies in [0, 1].
#pragma once

#include <cstddef>
#include <span>
#include <vector>

#include <softgfx/geometry/mesh.h>
#include <softgfx/raster/geometry_stage.h>
#include <softgfx/raster/zbuffer.h>
#include <softgfx/scene/scene.h>

namespace softgfx {

class ThreadPool;

// The shadow-map budget: all the maps of one renderer together hold at most this many texels
// (one float depth key each: 256 MiB), whatever the light count and --shadow-resolution ask for.
inline constexpr std::size_t kShadowTexelBudget = std::size_t{1} << 26;
// A map is never finer than this many texels per image pixel along the image's longer side: a
// 90° cube face at that density resolves a shadow edge to a pixel even where the light is a few
// times nearer the surface than the eye, and finer maps only cost memory and time (a 16 × 12
// image does not need 2048² texels per face).
inline constexpr int kShadowTexelsPerPixel = 4;
inline constexpr int kMinImageShadowResolution = 64;  // the image's cap never goes below this
inline constexpr int kMinShadowResolution = 16;

// The faces a light's map has: 1 (directional, spot up to 60°) or 6 (a cube).
int shadow_face_count(const Light& light);

// The texels per side every map gets: `requested`, lowered to kShadowTexelsPerPixel × the
// image's longer side (but not below 64) and then to the largest r with
// faces · r² ≤ kShadowTexelBudget.  An Error naming the budget when even kMinShadowResolution
// does not fit (more than 262 144 faces: about 43 690 point lights).
int budget_shadow_resolution(int requested, int image_width, int image_height, std::size_t faces);

struct ShadowFace {
  ViewTransform view;  // from the light, resolution × resolution
  ZBuffer depth;       // depth keys (zbuffer.h), nearer = larger
  float world_to_clip[4][4]{};
  // The world size of one texel: under a parallel projection a constant, under a perspective one
  // per unit of depth z_v (multiply by z_v).
  float texel_size = 0;
};

class ShadowMap {
 public:
  // The faces a light needs to cover `bounds` (the scene's world bounds), not yet rendered.
  ShadowMap(const Light& light, const MeshBounds& bounds, int resolution, double bias_texels);

  std::span<ShadowFace> faces() { return faces_; }
  std::span<const ShadowFace> faces() const { return faces_; }
  int resolution() const { return resolution_; }

  // Renders every face: the depth of `meshes` (both sides of every triangle) seen from the light.
  void render(std::span<const GeometryMesh> meshes, ThreadPool& pool);

  // 1 where p (world) is lit by the light, 0 where it is in shadow, in between on a shadow's edge;
  // n is the unit normal of the side being shaded (for the normal offset).
  float visibility(Vec3f p, Vec3f n) const;

 private:
  const ShadowFace& face_for(Vec3f p) const;
  std::vector<ShadowFace> faces_;
  bool cube_ = false;
  Vec3f light_position_;
  int resolution_ = 0;
  float bias_ = 1.5f;
};

// Renders the depth of `meshes` seen by `view` into `depth` (which must cover view's viewport),
// tiled and in parallel: the depth-only client of the rasterizer.
void render_depth(std::span<const GeometryMesh> meshes, const ViewTransform& view, ThreadPool& pool, ZBuffer& depth);

}  // namespace softgfx
