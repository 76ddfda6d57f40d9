// The hemicube (Cohen & Greenberg, "The Hemi-Cube", SIGGRAPH 1985; the notes' "semicubul"): the
// form factors from a differential area to everything it sees, found by projecting the scene's
// polygons onto the five faces of a half cube over the area — a top face of N × N cells over
// [−1, 1]² at height 1 and four side faces of N × ⌈N/2⌉ cells over [−1, 1] × [0, 1] — with a
// z-buffer keeping the nearest polygon per cell (an item buffer of polygon ids).  Each cell carries
// its delta form factor ΔF; F to a polygon is the sum of ΔF over the cells it wins.  The polygons are
// drawn by the raster service (raster/rasterizer.h: exact edge functions and the top-left rule, so
// polygons sharing an edge split the cells between them without gaps or overlaps).
// Invariants: ΔF of a cell is the exact form factor of that cell's square (the contour formula),
// so the ΔF of all cells sum to 1 to rounding and a closed enclosure's factors sum to 1; polygons
// whose backs face the point, or that lie behind its tangent plane, get nothing.
#pragma once

#include <array>
#include <cstdint>
#include <span>
#include <vector>

#include <softgfx/math/vec.h>
#include <softgfx/radiosity/form_factor.h>
#include <softgfx/util/trace_table.h>

namespace softgfx::radiosity {

// A convex polygon of three or four vertices, counterclockwise seen from its front.
struct PatchPolygon {
  std::array<Vec3, 4> v{};
  int count = 0;
  Vec3 normal{};  // unit front normal; zero: computed from the vertices when needed
  std::span<const Vec3> vertices() const { return {v.data(), static_cast<std::size_t>(count)}; }
};

// What one face of the hemicube contributed: the cells won by a polygon and the sum of their ΔF.
// Faces in the order top, +a, −a, +b, −b of the frame (a, b, n) = (tangent, n × tangent, normal).
struct HemicubeFaceSum {
  long long cells = 0;
  double factor = 0;
};
using HemicubeFaces = std::array<HemicubeFaceSum, 5>;
inline constexpr const char* kHemicubeFaceNames[5] = {"top", "+a", "-a", "+b", "-b"};

class Hemicube {
 public:
  // resolution N: cells per side of the top face (2 to 4096).
  explicit Hemicube(int resolution);

  int resolution() const { return n_; }
  int side_rows() const { return m_; }
  // ΔF of cell (i, j) of the top face and of a side face (the four sides share one table).
  double top_delta(int i, int j) const { return top_delta_[static_cast<std::size_t>(j) * static_cast<std::size_t>(n_) + static_cast<std::size_t>(i)]; }
  double side_delta(int i, int j) const { return side_delta_[static_cast<std::size_t>(j) * static_cast<std::size_t>(n_) + static_cast<std::size_t>(i)]; }

  // Projects `polygons` onto the hemicube at x (unit normal n; `tangent` a unit vector in the
  // tangent plane orienting the cube about n) and adds to factors[k] the form factor from the
  // differential area at x to polygons[k] with the others as occluders.  factors.size() must be
  // polygons.size().  Polygon `skip` (the source patch itself, or −1) is not drawn.
  // With `faces`, also adds there per face the cells any polygon won and their ΔF (a trace: the
  // five sums add up to what `factors` gained).
  void gather(Vec3 x, Vec3 n, Vec3 tangent, std::span<const PatchPolygon> polygons, std::span<double> factors,
              std::int64_t skip = -1, HemicubeFaces* faces = nullptr);

 private:
  struct Face {
    int width = 0, height = 0;
    std::vector<float> depth;         // 1/distance along the face's axis; larger is nearer; 0 = empty
    std::vector<std::int32_t> id;     // the polygon seen in each cell, −1 = none
    int x0 = 0, y0 = 0, x1 = 0, y1 = 0;  // the cells written since the last clear
  };
  void draw(Face& face, bool top, std::span<const Vec3> local, std::int32_t id);

  int n_ = 0, m_ = 0;
  std::vector<double> top_delta_, side_delta_;
  std::array<Face, 5> faces_;
};

// F from quad `from` to quad `to` by hemicubes of resolution N at samples × samples points spread
// over `from` (cell centres of its bilinear grid), averaged with the cells' areas as weights;
// with `point`, from the one hemicube at the centroid of `from`.
// With `faces`: per face, the cells covered summed over the sample points, and the face's part of
// F averaged with the same weights (so the five parts sum to F to rounding).
double hemicube_form_factor(const Quad& from, const Quad& to, int resolution, int samples, bool point,
                            HemicubeFaces* faces = nullptr);

// The per-face trace of hemicube_form_factor: rows face, cells (the face's size), covered, F;
// results F (the total) and points (the hemicubes averaged).
TraceTable hemicube_face_table(const HemicubeFaces& faces, int resolution, int points, double total);

}  // namespace softgfx::radiosity
