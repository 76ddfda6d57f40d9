// The hemicube (see hemicube.h): exact delta form factors per cell, patches clipped to each face's
// frustum and drawn into an item buffer by the raster service.
#include <softgfx/radiosity/hemicube.h>

#include <algorithm>
#include <cmath>

#include <softgfx/raster/detail/rasterize.h>
#include <softgfx/raster/detail/simd.h>
#include <softgfx/raster/rasterizer.h>
#include <softgfx/util/error.h>

namespace softgfx::radiosity {
namespace {

// The exact form factor from the origin (normal +z) to the rectangle with corners p0..p3, turned
// toward the origin whichever order they come in.
double cell_factor(Vec3 p0, Vec3 p1, Vec3 p2, Vec3 p3) {
  std::array<Vec3, 4> q{p0, p1, p2, p3};
  if (dot(polygon_normal(q), -p0) < 0) std::swap(q[1], q[3]);
  return point_polygon_form_factor({0, 0, 0}, {0, 0, 1}, q);
}

// The hemisphere's point in a face's own coordinates (sx, sy, f): f along the face's axis.
Vec3 to_face(int face, Vec3 p) {
  switch (face) {
    case 0: return p;                    // top: (a, b, c)
    case 1: return {p.y, p.z, p.x};      // +a side
    case 2: return {-p.y, p.z, -p.x};    // −a side
    case 3: return {-p.x, p.z, p.y};     // +b side
    default: return {p.x, p.z, -p.y};    // −b side
  }
}

// A polygon of at most 16 corners on the stack: a quad clipped by the hemisphere and the five
// planes of a face's frustum has at most ten.
struct SmallPolygon {
  static constexpr std::size_t kCapacity = 16;
  std::array<Vec3, kCapacity> v;
  int n = 0;
};

// Sutherland–Hodgman against the half-space normal·p ≥ offset; new corners computed from the
// inside end of each crossing edge.
void clip_polygon(const SmallPolygon& in, Vec3 normal, double offset, SmallPolygon& out) {
  out.n = 0;
  for (int i = 0; i < in.n; ++i) {
    const Vec3 a = in.v[static_cast<std::size_t>(i)], b = in.v[static_cast<std::size_t>((i + 1) % in.n)];
    const double da = dot(a, normal) - offset, db = dot(b, normal) - offset;
    if (da >= 0 && out.n < static_cast<int>(SmallPolygon::kCapacity)) out.v[static_cast<std::size_t>(out.n++)] = a;
    if ((da >= 0) != (db >= 0) && out.n < static_cast<int>(SmallPolygon::kCapacity))
      out.v[static_cast<std::size_t>(out.n++)] = da >= 0 ? a + (b - a) * (da / (da - db)) : b + (a - b) * (db / (db - da));
  }
}

}  // namespace

Hemicube::Hemicube(int resolution) : n_(resolution), m_((resolution + 1) / 2) {
  if (resolution < 2 || resolution > 4096) fail("hemicube resolution " + std::to_string(resolution) + " is outside 2..4096");
  const double cell = 2.0 / n_;
  top_delta_.resize(static_cast<std::size_t>(n_) * static_cast<std::size_t>(n_));
  side_delta_.resize(static_cast<std::size_t>(n_) * static_cast<std::size_t>(m_));
  for (int j = 0; j < n_; ++j)
    for (int i = 0; i < n_; ++i) {
      const double x0 = -1 + cell * i, x1 = -1 + cell * (i + 1), y0 = -1 + cell * j, y1 = -1 + cell * (j + 1);
      top_delta_[static_cast<std::size_t>(j) * static_cast<std::size_t>(n_) + static_cast<std::size_t>(i)] =
          cell_factor({x0, y0, 1}, {x1, y0, 1}, {x1, y1, 1}, {x0, y1, 1});
    }
  // The +a side face: the plane a = 1, cells over b ∈ [−1, 1] and height c ∈ [0, 1].
  for (int j = 0; j < m_; ++j)
    for (int i = 0; i < n_; ++i) {
      const double b0 = -1 + cell * i, b1 = -1 + cell * (i + 1);
      const double c0 = static_cast<double>(j) / m_, c1 = static_cast<double>(j + 1) / m_;
      side_delta_[static_cast<std::size_t>(j) * static_cast<std::size_t>(n_) + static_cast<std::size_t>(i)] =
          cell_factor({1, b0, c0}, {1, b1, c0}, {1, b1, c1}, {1, b0, c1});
    }
  for (int f = 0; f < 5; ++f) {
    Face& face = faces_[static_cast<std::size_t>(f)];
    face.width = n_;
    face.height = f == 0 ? n_ : m_;
    const std::size_t cells = static_cast<std::size_t>(face.width) * static_cast<std::size_t>(face.height);
    face.depth.assign(cells, 0.0f);
    face.id.assign(cells, -1);
    face.x0 = face.y0 = 0;
    face.x1 = face.y1 = 0;
  }
}

void Hemicube::draw(Face& face, bool top, std::span<const Vec3> poly, std::int32_t id) {
  // Clip to the face's frustum with a guard band of 2 (|sx|, |sy| ≤ 2f, so the raster coordinates
  // stay small; the viewport scissors the rest) and to a near plane just in front of the eye.
  // Planes as (normal, offset): n·p ≥ offset inside.
  double extent = 0;
  for (const Vec3& p : poly) extent = std::max({extent, std::fabs(p.x), std::fabs(p.y), std::fabs(p.z)});
  const std::array<std::pair<Vec3, double>, 5> planes{{{{0, 0, 1}, 1e-9 * extent},
                                                      {{1, 0, 2}, 0},
                                                      {{-1, 0, 2}, 0},
                                                      {{0, 1, 2}, 0},
                                                      {{0, -1, 2}, 0}}};
  // Trivial reject (all corners outside one plane) and trivial accept, as Cohen–Sutherland's outcodes.
  unsigned all_out = 0x1f, any_out = 0;
  for (const Vec3& p : poly) {
    unsigned code = 0;
    for (std::size_t k = 0; k < planes.size(); ++k)
      if (dot(planes[k].first, p) < planes[k].second) code |= 1u << k;
    all_out &= code;
    any_out |= code;
  }
  if (all_out) return;
  SmallPolygon a, scratch;
  a.n = 0;
  for (const Vec3& p : poly) a.v[static_cast<std::size_t>(a.n++)] = p;
  for (std::size_t k = 0; k < planes.size(); ++k) {
    if (!(any_out & (1u << k))) continue;
    clip_polygon(a, planes[k].first, planes[k].second, scratch);
    std::swap(a, scratch);
    if (a.n < 3) return;
  }
  const SmallPolygon& clipped = a;

  // Face coordinates → cell coordinates (continuous; cell (i, j) has its centre at (i + ½, j + ½)).
  const float half_n = 0.5f * static_cast<float>(n_);
  const float rows = static_cast<float>(m_);
  std::array<Vec2f, SmallPolygon::kCapacity> screen;
  std::array<float, SmallPolygon::kCapacity> key;
  const auto count = static_cast<std::size_t>(clipped.n);
  for (std::size_t k = 0; k < count; ++k) {
    const Vec3 p = clipped.v[k];
    const double inv = 1.0 / p.z;
    screen[k] = {static_cast<float>(p.x * inv + 1) * half_n,
                 top ? static_cast<float>(p.y * inv + 1) * half_n : static_cast<float>(p.y * inv) * rows};
    key[k] = static_cast<float>(inv);  // 1/f is linear in screen space: the depth key
  }
  const ScreenRect viewport{0, 0, face.width, face.height};
  const int w = face.width;
  for (std::size_t k = 1; k + 1 < count; ++k) {
    const Vec2f p[3] = {screen[0], screen[k], screen[k + 1]};
    const float z[3] = {key[0], key[k], key[k + 1]};
    RasterTriangle tri;
    if (!setup_triangle(p, z, viewport, tri)) continue;
    const ScreenRect b = tri.bounds.intersect(viewport);
    if (b.empty()) continue;
    if (face.x1 <= face.x0) {
      face.x0 = b.x0, face.y0 = b.y0, face.x1 = b.x1, face.y1 = b.y1;
    } else {
      face.x0 = std::min(face.x0, b.x0), face.y0 = std::min(face.y0, b.y0);
      face.x1 = std::max(face.x1, b.x1), face.y1 = std::max(face.y1, b.y1);
    }
    // The item buffer's z-buffer test: keep the nearest polygon (largest 1/f) per cell.
    rasterize(tri, viewport, [&](int x, int y, unsigned mask, simd::F8 zs) {
      float lanes[8];
      simd::store(lanes, zs);
      const std::size_t row = static_cast<std::size_t>(y) * static_cast<std::size_t>(w);
      for (int i = 0; i < 8; ++i) {
        if (!(mask & (1u << i))) continue;
        const std::size_t c = row + static_cast<std::size_t>(x + i);
        if (lanes[i] > face.depth[c]) {
          face.depth[c] = lanes[i];
          face.id[c] = id;
        }
      }
    });
  }
}

void Hemicube::gather(Vec3 x, Vec3 n, Vec3 tangent, std::span<const PatchPolygon> polygons, std::span<double> factors,
                      std::int64_t skip, HemicubeFaces* faces) {
  if (factors.size() != polygons.size()) fail("hemicube: one factor per polygon expected");
  const Vec3 bitangent = cross(n, tangent);
  for (std::size_t k = 0; k < polygons.size(); ++k) {
    if (static_cast<std::int64_t>(k) == skip) continue;
    const std::span<const Vec3> poly = polygons[k].vertices();
    if (poly.size() < 3) continue;
    // Back faces see nothing of x; so do polygons wholly behind x's tangent plane.
    const Vec3 nk = length_squared(polygons[k].normal) > 0 ? polygons[k].normal : polygon_normal(poly);
    if (!(dot(x - poly[0], nk) > 0)) continue;
    // The polygon in the hemicube's frame (a, b, c) = (tangent, bitangent, normal), clipped to the
    // hemisphere c ≥ 0.
    SmallPolygon local, above;
    local.n = 0;
    bool any_above = false, any_below = false;
    for (const Vec3& p : poly) {
      const Vec3 d = p - x;
      const Vec3 l{dot(d, tangent), dot(d, bitangent), dot(d, n)};
      any_above |= l.z > 0;
      any_below |= l.z < 0;
      local.v[static_cast<std::size_t>(local.n++)] = l;
    }
    if (!any_above) continue;
    if (any_below) {
      clip_polygon(local, {0, 0, 1}, 0, above);
      if (above.n < 3) continue;
    } else {
      above = local;
    }
    std::array<Vec3, SmallPolygon::kCapacity> on_face;
    const auto m = static_cast<std::size_t>(above.n);
    for (int f = 0; f < 5; ++f) {
      for (std::size_t i = 0; i < m; ++i) on_face[i] = to_face(f, above.v[i]);
      draw(faces_[static_cast<std::size_t>(f)], f == 0, {on_face.data(), m}, static_cast<std::int32_t>(k));
    }
  }
  // Sum the delta form factors of the cells each polygon won, and clear what was written.
  for (int f = 0; f < 5; ++f) {
    Face& face = faces_[static_cast<std::size_t>(f)];
    const std::vector<double>& delta = f == 0 ? top_delta_ : side_delta_;
    if (faces) {
      HemicubeFaceSum& sum = (*faces)[static_cast<std::size_t>(f)];
      for (int y = face.y0; y < face.y1; ++y)
        for (int xx = face.x0; xx < face.x1; ++xx) {
          const std::size_t c = static_cast<std::size_t>(y) * static_cast<std::size_t>(face.width) + static_cast<std::size_t>(xx);
          if (face.id[c] >= 0) ++sum.cells, sum.factor += delta[c];
        }
    }
    for (int y = face.y0; y < face.y1; ++y)
      for (int xx = face.x0; xx < face.x1; ++xx) {
        const std::size_t c = static_cast<std::size_t>(y) * static_cast<std::size_t>(face.width) + static_cast<std::size_t>(xx);
        if (face.id[c] >= 0) {
          factors[static_cast<std::size_t>(face.id[c])] += delta[c];
          face.id[c] = -1;
          face.depth[c] = 0.0f;
        }
      }
    face.x0 = face.y0 = face.x1 = face.y1 = 0;
  }
}

double hemicube_form_factor(const Quad& from, const Quad& to, int resolution, int samples, bool point,
                            HemicubeFaces* faces) {
  Hemicube cube(resolution);
  const Vec3 n = polygon_normal(from);
  const Vec3 t = normalize(from[1] - from[0]);
  PatchPolygon target;
  target.v = to;
  target.count = 4;
  const std::span<const PatchPolygon> targets(&target, 1);
  double f = 0;
  if (faces) *faces = {};
  if (point) {
    cube.gather(polygon_centroid(from), n, t, targets, {&f, 1}, -1, faces);
    return f;
  }
  double sum = 0, weights = 0;
  HemicubeFaces at_point;
  for (const SamplePoint& s : quad_sample_points(from, samples)) {
    double fk = 0;
    at_point = {};
    cube.gather(s.position, n, t, targets, {&fk, 1}, -1, faces ? &at_point : nullptr);
    sum += s.weight * fk;
    weights += s.weight;
    if (faces)
      for (std::size_t k = 0; k < at_point.size(); ++k) {
        (*faces)[k].cells += at_point[k].cells;
        (*faces)[k].factor += s.weight * at_point[k].factor;
      }
  }
  if (faces)
    for (HemicubeFaceSum& face : *faces) face.factor = weights > 0 ? face.factor / weights : 0.0;
  return weights > 0 ? sum / weights : 0.0;
}

TraceTable hemicube_face_table(const HemicubeFaces& faces, int resolution, int points, double total) {
  TraceTable t;
  t.algorithm = "hemicube";
  t.columns = {{"face", "top, or the side facing +a, -a, +b, -b (a: the tangent along --from's first edge, b = n x a)"},
               {"cells", "the face's cells: N x N on top, N x ceil(N/2) on a side"},
               {"covered", "the cells --to won on this face, summed over the sample points"},
               {"F", "the sum of the delta form factors of those cells (averaged over the points as F is)"}};
  const long long n = resolution, m = (resolution + 1) / 2;
  for (std::size_t k = 0; k < faces.size(); ++k)
    t.rows.push_back({std::string(kHemicubeFaceNames[k]), k == 0 ? n * n : n * m, faces[k].cells, faces[k].factor});
  t.results = {{"F", total}, {"points", static_cast<long long>(points)}};
  return t;
}

}  // namespace softgfx::radiosity
