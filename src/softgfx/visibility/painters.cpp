#include <softgfx/visibility/painters.h>

#include <algorithm>
#include <bit>
#include <cmath>

#include <softgfx/geometry/normals.h>
#include <softgfx/raster/detail/rasterize.h>

namespace softgfx {
namespace {

// A polygon of the working list, in scaled screen space (x, y, Z = ζ·scale: larger is nearer).
struct Poly {
  std::vector<Vec3> v;
  std::uint32_t id = 0;
  Vec3 n;        // unit plane normal with n.z ≥ 0 (toward the observer)
  double d = 0;  // plane n·p + d = 0
  double x0 = 0, x1 = 0, y0 = 0, y1 = 0, z0 = 0, z1 = 0;  // extents (z0 the farthest)
  bool marked = false;
  // A piece is its input polygon ∩ the half-spaces of the planes that cut it: n·p + d ≥ 0 for a
  // front part, > 0 (plane negated) for a back part, so the pieces partition the polygon exactly.
  struct Cut {
    Vec3 n;
    double d;
    bool strict;
  };
  std::vector<Cut> cuts;
  Vec3 source_n;  // the input polygon's plane, for the depth of a pixel centre on it
  double source_d = 0;
};

void finish(Poly& p) {
  // Newell's plane: robust for any planar polygon.
  const PlaneEquation pl = plane_equation(p.v);
  p.n = pl.normal;
  p.d = pl.d;
  if (p.n.z < 0) p.n = -p.n, p.d = -p.d;
  p.x0 = p.y0 = p.z0 = INFINITY;
  p.x1 = p.y1 = p.z1 = -INFINITY;
  for (const Vec3& q : p.v) {
    p.x0 = std::min(p.x0, q.x), p.x1 = std::max(p.x1, q.x);
    p.y0 = std::min(p.y0, q.y), p.y1 = std::max(p.y1, q.y);
    p.z0 = std::min(p.z0, q.z), p.z1 = std::max(p.z1, q.z);
  }
}

struct Tests {
  double eps;     // distance tolerance (scaled pixels)
  double eps_nz;  // below this n.z a plane is seen edge-on: no side is the observer's

  double side(const Poly& plane, const Vec3& p) const { return dot(plane.n, p) + plane.d; }
  // 2.3: P lies wholly on the far side of Q's plane (opposite the observer, who is at Z = +∞).
  bool behind(const Poly& p, const Poly& q) const {
    if (q.n.z <= eps_nz) return false;
    for (const Vec3& v : p.v)
      if (side(q, v) > eps) return false;
    return true;
  }
  // 2.4: Q lies wholly on the observer's side of P's plane.
  bool in_front(const Poly& q, const Poly& p) const {
    if (p.n.z <= eps_nz) return false;
    for (const Vec3& v : q.v)
      if (side(p, v) < -eps) return false;
    return true;
  }
  // 2.5 negated: do the projections on the screen overlap?  Separating axes of two convex polygons
  // (touching counts as apart: neighbouring mesh faces share edges).
  bool projections_overlap(const Poly& a, const Poly& b) const {
    for (const Poly* p : {&a, &b}) {
      const std::size_t k = p->v.size();
      for (std::size_t i = 0; i < k; ++i) {
        const Vec3& s = p->v[i];
        const Vec3& t = p->v[(i + 1) % k];
        const double ax = -(t.y - s.y), ay = t.x - s.x;  // the edge's normal
        if (ax == 0 && ay == 0) continue;
        double amin = INFINITY, amax = -INFINITY, bmin = INFINITY, bmax = -INFINITY;
        for (const Vec3& v : a.v) {
          const double w = ax * v.x + ay * v.y;
          amin = std::min(amin, w), amax = std::max(amax, w);
        }
        for (const Vec3& v : b.v) {
          const double w = ax * v.x + ay * v.y;
          bmin = std::min(bmin, w), bmax = std::max(bmax, w);
        }
        const double tol = eps * std::sqrt(ax * ax + ay * ay);
        if (amax <= bmin + tol || bmax <= amin + tol) return false;
      }
    }
    return true;
  }
  // Does the plane of `by` cut `p` (vertices strictly on both sides)?
  bool cuts(const Poly& by, const Poly& p) const {
    if (by.n.x == 0 && by.n.y == 0 && by.n.z == 0) return false;
    bool pos = false, neg = false;
    for (const Vec3& v : p.v) {
      const double s = side(by, v);
      pos |= s > eps;
      neg |= s < -eps;
    }
    return pos && neg;
  }
};

// Sutherland–Hodgman against one plane: the parts of `p` on either side (vertices within eps of
// the plane go to both).
void split(const Poly& p, const Poly& by, const Tests& t, Poly& front, Poly& back) {
  front.v.clear();
  back.v.clear();
  front.id = back.id = p.id;
  front.cuts = back.cuts = p.cuts;
  front.cuts.push_back({by.n, by.d, false});
  back.cuts.push_back({-by.n, -by.d, true});
  front.source_n = back.source_n = p.source_n;
  front.source_d = back.source_d = p.source_d;
  const std::size_t k = p.v.size();
  for (std::size_t i = 0; i < k; ++i) {
    const Vec3& a = p.v[i];
    const Vec3& b = p.v[(i + 1) % k];
    const double sa = t.side(by, a), sb = t.side(by, b);
    if (sa >= -t.eps) front.v.push_back(a);
    if (sa <= t.eps) back.v.push_back(a);
    if ((sa > t.eps && sb < -t.eps) || (sa < -t.eps && sb > t.eps)) {
      const Vec3 m = a + (b - a) * (sa / (sa - sb));
      front.v.push_back(m);
      back.v.push_back(m);
    }
  }
  finish(front);
  finish(back);
}

}  // namespace

void painters_visibility(const VisibilityInput& in, std::vector<std::uint32_t>& ids, VisibilityStats& stats,
                         const PainterLimits& limits, PainterTrace* trace) {
  const std::size_t n = in.polygon_count();
  ids.assign(static_cast<std::size_t>(in.width) * static_cast<std::size_t>(in.height), kNoPolygon);
  if (trace) {
    trace->order.clear();
    trace->pixel_piece.assign(ids.size(), kNoPolygon);
  }
  stats.polygons = n;
  if (n == 0) return;

  // Depth to the scale of the pixels, so that one tolerance serves every coordinate.
  double zmin = INFINITY, zmax = -INFINITY;
  for (const Vec3& p : in.points) zmin = std::min(zmin, p.z), zmax = std::max(zmax, p.z);
  const double extent = std::max(in.width, in.height);
  const double scale = zmax > zmin ? extent / (zmax - zmin) : 1.0;
  const Tests t{1e-7 * extent, 1e-9};

  std::vector<Poly> polys;  // storage; `list` orders indices into it
  polys.reserve(n);
  for (std::size_t i = 0; i < n; ++i) {
    Poly p;
    for (const Vec3& v : in.polygon(i)) p.v.push_back({v.x, v.y, (v.z - zmin) * scale});
    p.id = static_cast<std::uint32_t>(i);
    finish(p);
    p.source_n = p.n;
    p.source_d = p.d;
    polys.push_back(std::move(p));
  }
  // ① The list sorted by each polygon's farthest point, farthest first (ties: input order).
  // Painting a piece: the pixels its input polygon covers (the rasterizer's fan triangles, exactly
  // the z-buffer's coverage) whose centres, on the polygon's plane, lie in the piece's half-spaces.
  std::vector<std::uint32_t> first_triangle(n + 1, 0);
  for (std::uint32_t o : in.owner) ++first_triangle[o + 1];
  for (std::size_t i = 0; i < n; ++i) first_triangle[i + 1] += first_triangle[i];
  const ScreenRect viewport{0, 0, in.width, in.height};
  const std::size_t stride = static_cast<std::size_t>(in.width);
  auto paint = [&](const Poly& P) {
    const auto rank = static_cast<std::uint32_t>(trace ? trace->order.size() : 0);
    if (trace) trace->order.push_back({P.id, !P.cuts.empty()});
    for (std::uint32_t k = first_triangle[P.id]; k < first_triangle[P.id + 1]; ++k)
      rasterize(in.triangles[k], viewport, [&](int x, int y, unsigned mask, simd::F8) {
        std::uint32_t* row = ids.data() + static_cast<std::size_t>(y) * stride;
        for (unsigned m = mask; m; m &= m - 1) {
          const int px = x + std::countr_zero(m);
          bool inside = true;
          if (!P.cuts.empty() && P.source_n.z > 0) {
            const Vec3 c{px + 0.5, y + 0.5, 0};
            const Vec3 q{c.x, c.y, -(P.source_n.x * c.x + P.source_n.y * c.y + P.source_d) / P.source_n.z};
            for (const Poly::Cut& cut : P.cuts) {
              const double sd = dot(cut.n, q) + cut.d;
              if (cut.strict ? !(sd > 0) : !(sd >= 0)) {
                inside = false;
                break;
              }
            }
          }
          if (inside) {
            row[px] = P.id;
            if (trace) trace->pixel_piece[static_cast<std::size_t>(y) * stride + static_cast<std::size_t>(px)] = rank;
          }
        }
      });
  };

  std::vector<std::uint32_t> list(n);
  for (std::size_t i = 0; i < n; ++i) list[i] = static_cast<std::uint32_t>(i);
  auto farther = [&](std::uint32_t a, std::uint32_t b) {
    return polys[a].z0 < polys[b].z0 || (polys[a].z0 == polys[b].z0 && a < b);
  };
  std::stable_sort(list.begin(), list.end(), farther);

  const std::size_t budget = limits.work_base + limits.work_per_polygon * n;
  std::size_t work = 0, tests = 0;
  std::size_t pos = 0;
  // list[sorted_from ..] stays sorted by z0; before it lie the polygons moved to the far end (the
  // sort is only the search order: the tests decide, so every unsorted entry is tested).
  std::size_t sorted_from = 0;
  auto overlapping = [&](const Poly& P, const Poly& Q) {
    return P.x1 > Q.x0 && Q.x1 > P.x0 &&                  // 2.1
           P.y1 > Q.y0 && Q.y1 > P.y0 &&                  // 2.2
           !t.behind(P, Q) &&                             // 2.3
           !t.in_front(Q, P) &&                           // 2.4
           t.projections_overlap(P, Q);                   // 2.5
  };
  Poly front, back;
  while (pos < list.size()) {
    sorted_from = std::max(sorted_from, pos + 1);
    bool restart = false;
    // ② P against every Q whose depth extent overlaps P's (Q's farthest point nearer than P's nearest).
    for (std::size_t j = pos + 1; j < list.size() && work < budget && tests < limits.max_tests; ++j, ++tests) {
      const std::uint32_t pi = list[pos], qi = list[j];
      const Poly& P = polys[pi];
      const Poly& Q = polys[qi];
      if (Q.z0 >= P.z1) {
        if (j >= sorted_from) break;  // so is every later one
        continue;
      }
      if (!overlapping(P, Q)) continue;
      // P may hide part of Q.  2.3', 2.4': may Q be painted before P?
      const bool q_first = t.behind(Q, P) || t.in_front(P, Q);
      ++work;
      if (q_first && !Q.marked) {
        // Q goes to the far end of the list, marked so that a cycle is noticed.
        polys[qi].marked = true;
        list.erase(list.begin() + static_cast<std::ptrdiff_t>(j));
        list.insert(list.begin() + static_cast<std::ptrdiff_t>(pos), qi);
        if (j >= sorted_from) ++sorted_from;
        ++stats.reorders;
        restart = true;
        break;
      }
      // A cycle (Q already moved once) or an interpenetration: split one by the other's plane.
      std::uint32_t cut = kNoPolygon, by = kNoPolygon;
      std::size_t at = 0;
      if (t.cuts(P, Q))
        cut = qi, by = pi, at = j;
      else if (t.cuts(Q, P))
        cut = pi, by = qi, at = pos;
      if (cut == kNoPolygon) continue;  // no plane cuts either: keep the order
      split(polys[cut], polys[by], t, front, back);
      if (front.v.size() < 3 || back.v.size() < 3) continue;
      ++stats.splits;
      // The original leaves the list; its pieces are inserted where their farthest points sort.
      list.erase(list.begin() + static_cast<std::ptrdiff_t>(at));
      if (at < sorted_from) --sorted_from;
      polys[cut] = front;
      polys.push_back(back);
      const auto added = static_cast<std::uint32_t>(polys.size() - 1);
      for (std::uint32_t piece : {cut, added}) {
        const auto it = std::upper_bound(list.begin() + static_cast<std::ptrdiff_t>(std::max(sorted_from, pos)), list.end(),
                                         piece, farther);
        list.insert(it, piece);
      }
      restart = true;
      break;
    }
    if (restart) continue;
    const Poly& P = polys[list[pos]];
    if (tests >= limits.max_tests) {
      // Out of time: the rest in list order (sorted by depth, moved polygons first).
      ++stats.unresolved;
      for (; pos < list.size(); ++pos, ++stats.pieces) paint(polys[list[pos]]);
      break;
    }
    if (work >= budget) {
      // Out of work: the overlaps left are counted and the list painted in its order.
      for (std::size_t j = pos + 1; j < list.size() && tests < limits.max_tests; ++j, ++tests)
        if (polys[list[j]].z0 < P.z1 && overlapping(P, polys[list[j]])) {
          ++stats.unresolved;
          break;
        }
    }
    // ③ P is painted.
    paint(P);
    ++stats.pieces;
    ++pos;
  }
}

}  // namespace softgfx
