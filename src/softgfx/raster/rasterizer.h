// Triangle rasterization with edge functions (Pineda 1988), the service every raster client
// shares: the z-buffer renderer, shadow maps, hemicubes.  Vertices are snapped to a grid of
// 1/256 pixel; on that grid the edge functions E_k(P) = (X_b − X_a)(P_y − Y_a) − (Y_b − Y_a)(P_x − X_a)
// are integers, evaluated exactly (doubles below 2^53), so coverage is decided without rounding:
// a pixel is drawn iff its centre (i + ½, j + ½) is inside all three edges, and a centre lying
// exactly on an edge belongs to the triangle only if that edge is a top or a left edge in image
// coordinates (the top-left rule of OpenGL and Direct3D).  Triangles that share an edge therefore
// never both draw a pixel and leave no crack between them.
//
// This header holds the triangle setup; the walk over the pixels, eight at a time in the SIMD
// registers of the build's -march, is the raster stage's internal raster/detail/rasterize.h.
#pragma once

#include <algorithm>
#include <cstdint>

#include <softgfx/math/vec.h>

namespace softgfx {

// Sub-pixel precision of the snapped vertex positions (bits): the grid llvmpipe and Direct3D use.
inline constexpr int kSubpixelBits = 8;
inline constexpr int kSubpixels = 1 << kSubpixelBits;
// Continuous raster coordinates must stay within ±kMaxRasterCoordinate pixels (the geometry
// stage's guard band guarantees it) so that every edge value stays an exact double.
inline constexpr double kMaxRasterCoordinate = 65536.0;

// The pixels [x0, x1) × [y0, y1) of an image (rows top down; raster2d's LatticeRect is closed, y up).
struct ScreenRect {
  int x0 = 0, y0 = 0, x1 = 0, y1 = 0;
  constexpr bool empty() const { return x0 >= x1 || y0 >= y1; }
  constexpr int width() const { return x1 - x0; }
  constexpr int height() const { return y1 - y0; }
  constexpr ScreenRect intersect(const ScreenRect& o) const {
    return {std::max(x0, o.x0), std::max(y0, o.y0), std::min(x1, o.x1), std::min(y1, o.y1)};
  }
};

// A quantity varying linearly over the triangle (depth key, an attribute times 1/w): its value at
// the centre of pixel (i, j) is c + dx·(i − bounds.x0) + dy·(j − bounds.y0).  Relative to the
// triangle's own corner so that float precision does not depend on where it lies on screen.
struct ScreenPlane {
  float c = 0, dx = 0, dy = 0;
  float at(int u, int v) const { return c + dx * static_cast<float>(u) + dy * static_cast<float>(v); }
};

// What rasterize() needs of a triangle (compact: it is copied into every tile bin the triangle
// touches).  Edge k runs between the vertices other than k; E_k at the centre of pixel
// (bounds.x0 + u, bounds.y0 + v) is e0[k] − dy[k]·256·u + dx[k]·256·v (exact integers).
struct RasterEdges {
  ScreenRect bounds;       // pixels whose centres may be covered, clipped to the viewport
  std::int64_t e0[3]{};   // E_k at the centre of pixel (bounds.x0, bounds.y0), top-left bias included
  std::int32_t dx[3]{};   // X_b − X_a of edge k (sub-pixel units)
  std::int32_t dy[3]{};   // Y_b − Y_a
  ScreenPlane depth;      // the depth key (see zbuffer.h)

  // E_k's step from a pixel centre to the next one on the right, and to the one below.
  std::int64_t step_x(int k) const { return -std::int64_t{dy[k]} * kSubpixels; }
  std::int64_t step_y(int k) const { return std::int64_t{dx[k]} * kSubpixels; }
};

// A triangle ready for rasterization, with what setup needs to build more planes.  Vertex k is
// opposite edge k; E_k / area2 at a pixel centre is vertex k's barycentric weight λ_k (with the
// snapped positions).
struct RasterTriangle : RasterEdges {
  double inv_area2 = 0;  // 1 / (twice the snapped area), in 1/subpixel² units
  unsigned bias = 0;     // bit k: 1 was subtracted from E_k (edge k is neither top nor left)
  bool swapped = false;  // vertices 1 and 2 were exchanged to orient the triangle

  // The plane through values v[k] at the (snapped) vertices given in the caller's order.
  ScreenPlane plane(float v0, float v1, float v2) const {
    ScreenPlane p;
    planes(&v0, &v1, &v2, 1, &p);
    return p;
  }
  // n planes at once: through a[i], b[i], c[i] at vertices 0, 1, 2 (the caller's order).
  void planes(const float* a, const float* b, const float* c, int n, ScreenPlane* out) const;
};

// Snaps p[0..2] (continuous raster coordinates: x right, y down, pixel centres at i + ½) to the
// sub-pixel grid, orients the triangle, and computes its edge functions, bounds (within
// `viewport`) and depth plane through depth[0..2].  Returns false when it covers no pixel centre
// of the viewport for certain (zero snapped area, or bounds outside); a true result may still
// cover none.  Either winding is accepted: facing is decided before, by the culling stage.
bool setup_triangle(const Vec2f p[3], const float depth[3], const ScreenRect& viewport, RasterTriangle& tri);

// Is the edge a → b a top or a left edge?  For the orientation setup_triangle produces (E_2(v_2) > 0
// with y down, clockwise on screen) a top edge runs exactly horizontally to the right (dy = 0,
// dx > 0) and a left edge runs upward (dy < 0).  Coordinates on the sub-pixel grid.
constexpr bool is_top_left_edge(std::int64_t dx, std::int64_t dy) { return dy < 0 || (dy == 0 && dx > 0); }

}  // namespace softgfx
