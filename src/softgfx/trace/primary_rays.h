// The ray tracer's primary rays, generated incrementally: from the camera's affine ray basis
// (Camera::ray_basis), the ray through the raster point (x, y) costs a multiply-add per component
// and a normalisation instead of ray_through's window map and 4×4 product; a row of a tile is
// made four rays at a time with AVX2 where the build has it.  The result is ray_through's ray
// rounded to float and clipped to near ≤ z_v ≤ far (the reference below, the scalar twin) BIT FOR
// BIT: every float of the fast ray (origin, direction, tmin, tmax) is computed in double with a
// bound E on its distance from the reference's double; when v − E and v + E round to the same
// float, the reference's value, which lies between them, rounds to it too (rounding is
// monotonic).  Otherwise (about one ray in a thousand) the ray is the reference's.
// Invariant: at(x, y) == reference(x, y) and row(...)[k] == reference(x0 + k + 0.5, j + 0.5), all
// eight floats, for every camera and point.
#pragma once

#include <cstdint>

#include <softgfx/math/camera.h>
#include <softgfx/trace/aabb.h>
#include <softgfx/trace/ray.h>

namespace softgfx::trace {

class PrimaryRays {
 public:
  PrimaryRays() = default;
  PrimaryRays(const Camera& camera, int width, int height);

  // The scalar twin: Camera::ray_through(x, y), rounded to float, with [tmin, tmax] the part of
  // the ray between the near and the far plane (tmax < tmin for a ray that never runs along +z_v).
  Ray reference(double x, double y) const;
  // The same ray from the affine basis (equal to reference(x, y) bit for bit).
  Ray at(double x, double y) const;
  // The rays of the pixel centres (x0 + k + 0.5, j + 0.5), k in [0, count), into out[0..count).
  void row(int j, int x0, int count, Ray* out) const;
  // The same for the rows j0 .. j0 + rows − 1 in the renderer's packets of 4 × 2 pixels: each
  // pair of rows (the last one maybe a single row) in 2·count rays, its blocks of four columns
  // (the last maybe narrower, cols wide) one after the other, in a block the ray of column k and
  // row r of the pair at r·cols + k.  out holds 2·count·⌈rows / 2⌉ rays.
  void packets(int j0, int rows, int x0, int count, Ray* out) const;

  // The affine basis alone, without the comparison against the reference: returns whether every
  // float of *out is then certainly the reference's (tests; at() falls back when it is not).
  bool incremental(double x, double y, Ray& out) const;

  // The cone from the eye that the rays of the pixel centres (i + 0.5, j + 0.5), i in [x0, x1),
  // j in [y0, y1), lie in: misses(box) says whether no such ray can meet the box.
  struct TileCone {
    Vec3 eye;
    Vec3 normal[4];  // unit normals of the side planes through the eye, pointing inwards
    int planes = 0;  // 0: no cone (a parallel camera, an empty tile), nothing is missed
    // Whether the box lies, by a margin of 10⁻⁵ of its distance from the origin (far above the
    // rays' float rounding and a hit test's), outside one of the side planes.  Conservative:
    // false where it cannot tell (the eye inside or near the box, a box across the sides).
    bool misses(const Aabb& box) const;
  };
  TileCone tile_cone(int x0, int x1, int y0, int y1) const;
  bool tile_misses(const Aabb& box, int x0, int x1, int y0, int y1) const { return tile_cone(x0, x1, y0, y1).misses(box); }

  // The view depth z_v of the point at parameter t of one of these rays.
  double view_depth(const Ray& ray, float t) const;

 private:
  Ray clip(Vec3 origin, Vec3 direction) const;
  void make_rows(int j0, int rows, int x0, int count, Ray* out, bool packets) const;

  Camera camera_ = Camera::perspective_fov({}, 45, 1, 0.1, 100);
  int width_ = 1, height_ = 1;
  bool perspective_ = true;
  RasterRayBasis basis_;
  Vec3 eye_, z_axis_;
  double near_ = 0, far_ = 0;
  Vec3 parallel_direction_;  // parallel: ray_through's (constant) direction, exactly
  // Error bounds (see primary_rays.cpp): E = e0 + |x|·ex + |y|·ey for the unit direction
  // (perspective) or the origin (parallel).
  double e0_ = 0, ex_ = 0, ey_ = 0;
};

}  // namespace softgfx::trace
