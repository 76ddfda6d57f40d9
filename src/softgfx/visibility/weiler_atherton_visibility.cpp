// Weiler–Atherton hidden-surface removal (weiler_atherton_visibility.h): the clipping loop with its
// recursive subdivision, and the id buffer of the resulting pieces.
#include <softgfx/visibility/weiler_atherton_visibility.h>

#include <algorithm>
#include <bit>
#include <cmath>
#include <limits>
#include <numeric>
#include <string>

#include <softgfx/raster/detail/rasterize.h>
#include <softgfx/raster2d/clip_polygon.h>
#include <softgfx/raster2d/convex_hull.h>
#include <softgfx/raster2d/orient2d.h>
#include <softgfx/raster2d/polygon2d.h>
#include <softgfx/util/error.h>

namespace softgfx {
namespace {

// The depth key of a polygon's plane over the screen: ζ(x, y) = a·x + b·y + c (ζ is affine in
// screen space, visibility.h).
struct DepthPlane {
  double a = 0, b = 0, c = 0;
  double at(Vec2 p) const { return a * p.x + b * p.y + c; }
};

// Newell's normal of the polygon (x, y, ζ) gives the plane n·(p − centroid) = 0, robust for
// polygons with nearly collinear vertices; n_ζ = 0 (seen edge-on) has no plane over the screen.
bool depth_plane(std::span<const Vec3> p, const std::vector<Vec2>& snapped, DepthPlane& out) {
  Vec3 n{0, 0, 0}, c{0, 0, 0};
  const std::size_t m = p.size();
  for (std::size_t i = 0; i < m; ++i) {
    const Vec3 u{snapped[i].x, snapped[i].y, p[i].z};
    const std::size_t j = (i + 1) % m;
    const Vec3 v{snapped[j].x, snapped[j].y, p[j].z};
    n.x += (u.y - v.y) * (u.z + v.z);
    n.y += (u.z - v.z) * (u.x + v.x);
    n.z += (u.x - v.x) * (u.y + v.y);
    c = c + u;
  }
  c = c * (1.0 / static_cast<double>(m));
  if (!(std::fabs(n.z) > 0) || !std::isfinite(n.x) || !std::isfinite(n.y)) return false;
  out.a = -n.x / n.z;
  out.b = -n.y / n.z;
  out.c = c.z - out.a * c.x - out.b * c.y;
  return std::isfinite(out.a) && std::isfinite(out.b) && std::isfinite(out.c);
}

struct Box {
  double x0, y0, x1, y1;
  bool overlaps(const Box& o) const { return x0 < o.x1 && o.x0 < x1 && y0 < o.y1 && o.y0 < y1; }
};
Box box_of(const std::vector<Vec2>& p) {
  Box b{INFINITY, INFINITY, -INFINITY, -INFINITY};
  for (Vec2 v : p) b = {std::min(b.x0, v.x), std::min(b.y0, v.y), std::max(b.x1, v.x), std::max(b.y1, v.y)};
  return b;
}

// Below this area (pixels²) a piece is rounding noise of a cut, not a surface.
constexpr double kMinPieceArea = 1e-9;

struct Piece {
  std::uint32_t id = 0;
  std::vector<Vec2> poly;  // convex, counterclockwise in its coordinates
  Box box{};
  double nearest = 0;      // the largest ζ over the piece
};

// The part of a convex polygon where f(v) = s0 + s·v ≥ 0 (Sutherland–Hodgman against one line),
// f given at the vertices.
std::vector<Vec2> keep_side(const std::vector<Vec2>& p, const std::vector<double>& f) {
  std::vector<Vec2> out;
  const std::size_t n = p.size();
  for (std::size_t i = 0; i < n; ++i) {
    const std::size_t j = (i + 1) % n;
    if (f[i] >= 0) out.push_back(p[i]);
    if ((f[i] > 0 && f[j] < 0) || (f[i] < 0 && f[j] > 0)) {
      const double t = f[i] / (f[i] - f[j]);
      out.push_back(p[i] + (p[j] - p[i]) * t);
    }
  }
  return out;
}

// One level's list of pieces in its order, with a uniform grid over their bounding boxes, so
// that a clip polygon's round visits only the pieces whose boxes may meet its own instead of the
// whole list (a scan of the list per round made the pair tests O(n²)).  The list is a linked
// chain in its order; a clipped piece is replaced in its place by its outside pieces, as when the
// list was rebuilt each round, and every piece carries an order label increasing along the chain
// (new labels are spaced between two neighbours' labels, all relabelled when a gap is used up),
// so the pieces a round visits are put in list order by comparing labels.
class OrderedPieceGrid {
 public:
  explicit OrderedPieceGrid(std::vector<Piece> list) {
    Box all{INFINITY, INFINITY, -INFINITY, -INFINITY};
    for (const Piece& p : list) all = {std::min(all.x0, p.box.x0), std::min(all.y0, p.box.y0), std::max(all.x1, p.box.x1), std::max(all.y1, p.box.y1)};
    origin_ = {all.x0, all.y0};
    // About one cell per piece (at most 512 × 512), square cells.
    const double w = std::max(all.x1 - all.x0, 1e-9), h = std::max(all.y1 - all.y0, 1e-9);
    cell_ = std::max(std::sqrt(w * h / static_cast<double>(std::max<std::size_t>(list.size(), 1))), std::max(w, h) / 512);
    nx_ = std::clamp(static_cast<int>(std::ceil(w / cell_)), 1, 512);
    ny_ = std::clamp(static_cast<int>(std::ceil(h / cell_)), 1, 512);
    cells_.resize(static_cast<std::size_t>(nx_) * static_cast<std::size_t>(ny_));
    std::uint32_t prev = kEnd;
    for (std::size_t i = 0; i < list.size(); ++i) prev = insert_after(prev, std::move(list[i]), static_cast<std::uint64_t>(i + 1) << kLabelShift);
  }

  std::size_t size() const { return alive_; }

  // Removes the first piece of the list and returns it.
  Piece pop_front() {
    while (!alive_flags_[head_]) head_ = entries_[head_].next;
    Entry& e = entries_[head_];
    alive_flags_[head_] = 0;
    --alive_;
    head_ = e.next;
    return std::move(e.piece);
  }

  // The pieces whose boxes may meet `b` (a superset), in list order.
  std::vector<std::uint32_t> near(const Box& b) {
    found_.clear();
    ++round_;
    int x0, y0, x1, y1;
    cell_range(b, x0, y0, x1, y1);
    for (int y = y0; y <= y1; ++y)
      for (int x = x0; x <= x1; ++x) {
        // Dead entries leave the cell as it is scanned.
        std::vector<std::uint32_t>& cell = cells_[static_cast<std::size_t>(y) * static_cast<std::size_t>(nx_) + static_cast<std::size_t>(x)];
        std::size_t kept = 0;
        for (std::uint32_t i : cell) {
          if (!alive_flags_[i]) continue;
          cell[kept++] = i;
          if (seen_[i] == round_) continue;
          seen_[i] = round_;
          found_.push_back({entries_[i].label, i});
        }
        cell.resize(kept);
      }
    std::sort(found_.begin(), found_.end());
    std::vector<std::uint32_t> out(found_.size());
    for (std::size_t k = 0; k < found_.size(); ++k) out[k] = found_[k].second;
    return out;
  }

  const Piece& at(std::uint32_t i) const { return entries_[i].piece; }

  // Puts `parts` in the place of piece i, in their order.
  void replace(std::uint32_t i, std::vector<Piece>& parts) {
    alive_flags_[i] = 0;
    --alive_;
    if (parts.empty()) return;
    auto gap = [&] {
      const std::uint64_t lo = entries_[i].label, next = entries_[i].next;
      const std::uint64_t hi = next == kEnd ? lo + (std::uint64_t{1} << kLabelShift) : entries_[next].label;
      return (hi - lo) / (parts.size() + 1);
    };
    if (gap() == 0) relabel();
    const std::uint64_t step = gap();
    std::uint32_t at_ = i;
    for (std::size_t k = 0; k < parts.size(); ++k)
      at_ = insert_after(at_, std::move(parts[k]), entries_[i].label + step * (k + 1));
  }

 private:
  static constexpr std::uint32_t kEnd = 0xffffffffu;
  static constexpr int kLabelShift = 32;
  struct Entry {
    Piece piece;
    std::uint64_t label = 0;
    std::uint32_t next = kEnd;
  };

  void cell_range(const Box& b, int& x0, int& y0, int& x1, int& y1) const {
    auto cell = [&](double v, double o, int n) {
      const double c = std::floor((v - o) / cell_);
      return c < 0 ? 0 : c >= n - 1 ? n - 1 : static_cast<int>(c);
    };
    x0 = cell(b.x0, origin_.x, nx_), x1 = cell(b.x1, origin_.x, nx_);
    y0 = cell(b.y0, origin_.y, ny_), y1 = cell(b.y1, origin_.y, ny_);
  }

  // Links a new entry after `prev` (kEnd: at the head) and enters it in the grid.
  std::uint32_t insert_after(std::uint32_t prev, Piece p, std::uint64_t label) {
    const auto i = static_cast<std::uint32_t>(entries_.size());
    int x0, y0, x1, y1;
    cell_range(p.box, x0, y0, x1, y1);
    for (int y = y0; y <= y1; ++y)
      for (int x = x0; x <= x1; ++x)
        cells_[static_cast<std::size_t>(y) * static_cast<std::size_t>(nx_) + static_cast<std::size_t>(x)].push_back(i);
    Entry e;
    e.piece = std::move(p);
    e.label = label;
    if (prev == kEnd) {
      e.next = head_;
      head_ = i;
    } else {
      e.next = entries_[prev].next;
      entries_[prev].next = i;
    }
    entries_.push_back(std::move(e));
    alive_flags_.push_back(1);
    seen_.push_back(0);
    ++alive_;
    return i;
  }

  // Spreads the labels evenly again along the chain (dead entries too: they stay linked).
  void relabel() {
    std::uint64_t label = 0;
    for (std::uint32_t i = head_; i != kEnd; i = entries_[i].next) entries_[i].label = (label += std::uint64_t{1} << kLabelShift);
  }

  std::vector<Entry> entries_;
  std::vector<char> alive_flags_;      // per entry, apart: the grid scan reads only these
  std::vector<std::uint64_t> seen_;    // per entry: the last round that found it
  std::uint32_t head_ = kEnd;
  Vec2 origin_{};
  double cell_ = 1;
  int nx_ = 1, ny_ = 1;
  std::vector<std::vector<std::uint32_t>> cells_;
  std::vector<std::pair<std::uint64_t, std::uint32_t>> found_;
  std::uint64_t round_ = 0;
  std::size_t alive_ = 0;
};

class Resolver {
 public:
  Resolver(std::vector<DepthPlane> planes, double depth_tolerance, const WeilerAthertonLimits& limits, VisibilityStats& stats)
      : planes_(std::move(planes)), tol_(depth_tolerance), limits_(limits), stats_(stats) {}

  std::vector<Piece> output;  // front to back

  bool make(std::uint32_t id, std::vector<Vec2> poly, Piece& out) const {
    poly = convex_hull(std::move(poly));  // strictly convex and simple again, as the clipper requires
    if (poly.size() < 3 || 0.5 * signed_area(poly) < kMinPieceArea) return false;
    out.id = id;
    out.box = box_of(poly);
    out.nearest = -INFINITY;
    for (Vec2 v : poly) out.nearest = std::max(out.nearest, planes_[id].at(v));
    out.poly = std::move(poly);
    return true;
  }

  // Resolves a list of pieces: their visible parts go to `output`.  `stack` lists the polygons
  // clipping at the outer levels: their parts lie behind the pieces of this list.
  void resolve(std::vector<Piece> list, std::vector<std::uint32_t>& stack) {
    stats_.depth = std::max(stats_.depth, stack.size());
    if (stack.size() > limits_.max_depth) over("levels of recursive subdivision", limits_.max_depth);
    // Nearest first; the list order (the scene's) on ties.
    std::stable_sort(list.begin(), list.end(), [](const Piece& u, const Piece& v) { return u.nearest > v.nearest; });
    OrderedPieceGrid grid(std::move(list));
    std::vector<Piece> outside;
    while (grid.size() > 0) {
      const Piece clip = grid.pop_front();
      std::vector<Piece> front;
      // Every other piece whose box meets the clip polygon's, in list order; the others stay
      // as they are (the outside list is the list with each clipped piece replaced, in its
      // place, by its outside pieces).
      const std::vector<std::uint32_t> candidates = grid.near(clip.box);
      for (std::uint32_t k : candidates) {
        const Piece& q = grid.at(k);
        if (++tests_ > limits_.max_tests) over("pair tests", limits_.max_tests);
        if (!q.box.overlaps(clip.box) || q.id == clip.id) continue;
        if (++stats_.clips > limits_.max_clips) over("clips", limits_.max_clips);
        const std::vector<Polygon2> inside = intersect(q.poly, clip.poly);
        if (inside.empty()) continue;
        const std::uint32_t qid = q.id;
        outside.clear();
        subtract(q, clip.poly, outside);
        for (const Polygon2& part : inside) classify(part, qid, clip.id, stack, front);
        grid.replace(k, outside);
        if (output.size() + grid.size() + front.size() > limits_.max_pieces) over("pieces", limits_.max_pieces);
      }
      if (front.empty()) {
        output.push_back(clip);
      } else {
        // Recursive subdivision: the pieces in front of the clip polygon are resolved among
        // themselves; the clip polygon keeps what none of them covers.
        std::vector<Piece> uncovered{clip};
        for (const Piece& f : front) {
          std::vector<Piece> next;
          for (Piece& u : uncovered)
            if (u.box.overlaps(f.box))
              subtract(u, f.poly, next);
            else
              next.push_back(std::move(u));
          uncovered = std::move(next);
        }
        stack.push_back(clip.id);
        resolve(std::move(front), stack);
        stack.pop_back();
        for (Piece& u : uncovered) output.push_back(std::move(u));
      }
    }
  }

 private:
  [[noreturn]] void over(const char* what, std::size_t limit) const {
    fail_field("visibility", "weiler-atherton: the scene needs more than " + std::to_string(limit) + " " + what +
                                 " (the method's limit)" + kWeilerAthertonLimitAdvice);
  }

  // Q ∩ C by the Weiler–Atherton clipper (for two convex pieces one convex polygon or none; its
  // decisions are exact orientation tests, so it agrees with Sutherland–Hodgman on convex pairs,
  // raster2d/clip_polygon_test.cpp).
  static std::vector<Polygon2> intersect(const std::vector<Vec2>& q, const std::vector<Vec2>& c) {
    return weiler_atherton(q, c);
  }

  // Q − C for convex Q and C (counterclockwise): the parts of Q outside each edge line of C in
  // turn, each then cut away, so the pieces are convex and do not overlap.
  void subtract(const Piece& q, const std::vector<Vec2>& c, std::vector<Piece>& out) {
    std::vector<Vec2> remaining = q.poly;
    std::vector<double> f;
    const std::size_t m = c.size();
    for (std::size_t e = 0; e < m && remaining.size() >= 3; ++e) {
      const Vec2 a = c[e], b = c[(e + 1) % m];
      f.resize(remaining.size());
      bool any_out = false, any_in = false;
      for (std::size_t i = 0; i < remaining.size(); ++i) {
        // Left of a→b (inside C) is positive: the exact sign, the approximate size for the cut.
        const int s = orient2d_sign(a, b, remaining[i]);
        const double d = orient2d_approx(a, b, remaining[i]);
        f[i] = s == 0 ? 0.0 : (s > 0 ? std::max(d, std::numeric_limits<double>::min()) : std::min(d, -std::numeric_limits<double>::min()));
        any_out |= s < 0;
        any_in |= s > 0;
      }
      if (!any_out) continue;
      std::vector<double> g(f.size());
      for (std::size_t i = 0; i < f.size(); ++i) g[i] = -f[i];
      Piece piece;
      if (make(q.id, keep_side(remaining, g), piece)) out.push_back(std::move(piece));
      if (!any_in) return;
      remaining = keep_side(remaining, f);
    }
  }

  // An inside piece (of polygon q, within the clip polygon c): hidden where it lies behind c's
  // plane, kept (cut along the line of equal depth) where it lies in front.
  void classify(const Polygon2& part, std::uint32_t q, std::uint32_t c, const std::vector<std::uint32_t>& stack,
                std::vector<Piece>& front) {
    if (std::find(stack.begin(), stack.end(), q) != stack.end()) return;  // behind an outer clip polygon
    std::vector<double> d(part.size());
    double lo = INFINITY, hi = -INFINITY;
    for (std::size_t i = 0; i < part.size(); ++i) {
      d[i] = planes_[q].at(part[i]) - planes_[c].at(part[i]);
      lo = std::min(lo, d[i]);
      hi = std::max(hi, d[i]);
    }
    Piece piece;
    if (hi <= tol_ && lo >= -tol_) {
      // Coplanar within rounding: the polygon first in the list wins, as the z-buffer's less test.
      if (q < c && make(q, part, piece)) front.push_back(std::move(piece));
      return;
    }
    if (hi <= tol_) return;  // behind
    if (lo >= -tol_) {
      if (make(q, part, piece)) front.push_back(std::move(piece));
      return;
    }
    // Interpenetrating: the part where q is nearer (d > 0).
    if (make(q, keep_side(part, d), piece)) front.push_back(std::move(piece));
  }

  std::vector<DepthPlane> planes_;
  double tol_;
  WeilerAthertonLimits limits_;
  VisibilityStats& stats_;
  std::size_t tests_ = 0;
};

double snap(float v) { return std::nearbyint(static_cast<double>(v) * kSubpixels) / kSubpixels; }

}  // namespace

double piece_area(const std::vector<Vec2>& outline) { return std::fabs(signed_area(outline)); }

bool polygon_depth_plane(const VisibilityInput& in, std::size_t id, double abc[3]) {
  const std::span<const Vec3> p = in.polygon(id);
  std::vector<Vec2> snapped;
  for (const Vec3& v : p) snapped.push_back({snap(static_cast<float>(v.x)), snap(static_cast<float>(v.y))});
  DepthPlane d;
  if (p.size() < 3 || !depth_plane(p, snapped, d)) return false;
  abc[0] = d.a, abc[1] = d.b, abc[2] = d.c;
  return true;
}

std::vector<VisiblePiece> weiler_atherton_pieces(const VisibilityInput& in, VisibilityStats& stats,
                                                 const WeilerAthertonLimits& limits) {
  const std::size_t n = in.polygon_count();
  stats.polygons = n;
  if (n >= 0xffffffffu) fail("weiler-atherton: too many polygons");
  std::vector<DepthPlane> planes(n);
  std::vector<std::vector<Vec2>> snapped(n);
  std::vector<char> usable(n, 0);
  double zmax = 0;
  for (std::size_t i = 0; i < n; ++i) {
    const std::span<const Vec3> p = in.polygon(i);
    for (const Vec3& v : p) {
      snapped[i].push_back({snap(static_cast<float>(v.x)), snap(static_cast<float>(v.y))});
      zmax = std::max(zmax, std::fabs(v.z));
    }
    usable[i] = p.size() >= 3 && depth_plane(p, snapped[i], planes[i]);
  }
  // Depths within this of each other are equal: the float depth keys' rounding, with a margin.
  const double tol = 1e-6 * (zmax > 0 ? zmax : 1.0);
  Resolver r(planes, tol, limits, stats);
  std::vector<Piece> list;
  list.reserve(n);
  for (std::size_t i = 0; i < n; ++i) {
    if (!usable[i]) continue;
    Piece p;
    if (r.make(static_cast<std::uint32_t>(i), snapped[i], p)) list.push_back(std::move(p));
  }
  std::vector<std::uint32_t> stack;
  r.resolve(std::move(list), stack);
  std::vector<VisiblePiece> out;
  out.reserve(r.output.size());
  for (auto it = r.output.rbegin(); it != r.output.rend(); ++it) out.push_back({it->id, std::move(it->poly)});
  stats.pieces = out.size();
  return out;
}

void weiler_atherton_ids(const VisibilityInput& in, const std::vector<VisiblePiece>& pieces, std::vector<std::uint32_t>& ids,
                         VisibilityStats& stats) {
  const int w = in.width, h = in.height;
  const std::size_t stride = static_cast<std::size_t>(w), count = stride * static_cast<std::size_t>(h);
  constexpr std::uint32_t kConflict = kNoPolygon - 1;
  std::vector<std::uint32_t> by_piece(count, kNoPolygon);
  // 1. Each piece's pixel centres, those farther than the margin from its boundary: per row, the
  //    even-odd spans between the edges' crossings, less the x range of every edge within the
  //    margin of the row (a superset of the centres near that edge).
  std::vector<double> cross;
  std::vector<std::pair<double, double>> near;
  for (const VisiblePiece& piece : pieces) {
    const std::vector<Vec2>& p = piece.outline;
    const Box b = box_of(p);
    const int y0 = std::max(0, static_cast<int>(std::floor(b.y0 - 0.5))), y1 = std::min(h - 1, static_cast<int>(std::ceil(b.y1 - 0.5)));
    for (int y = y0; y <= y1; ++y) {
      const double yc = y + 0.5;
      cross.clear();
      near.clear();
      for (std::size_t i = 0; i < p.size(); ++i) {
        const Vec2 u = p[i], v = p[(i + 1) % p.size()];
        if ((u.y <= yc) != (v.y <= yc)) cross.push_back(u.x + (yc - u.y) * (v.x - u.x) / (v.y - u.y));
        const double lo_y = std::min(u.y, v.y) - kPieceEdgeMargin, hi_y = std::max(u.y, v.y) + kPieceEdgeMargin;
        if (yc < lo_y || yc > hi_y) continue;
        // The edge's x range over the band |y − yc| ≤ margin, widened by the margin.
        double xa = std::min(u.x, v.x), xb = std::max(u.x, v.x);
        if (v.y != u.y) {
          const double t0 = std::clamp((yc - kPieceEdgeMargin - u.y) / (v.y - u.y), 0.0, 1.0);
          const double t1 = std::clamp((yc + kPieceEdgeMargin - u.y) / (v.y - u.y), 0.0, 1.0);
          const double x0 = u.x + (v.x - u.x) * t0, x1 = u.x + (v.x - u.x) * t1;
          xa = std::min(x0, x1), xb = std::max(x0, x1);
        }
        near.push_back({xa - kPieceEdgeMargin, xb + kPieceEdgeMargin});
      }
      std::sort(cross.begin(), cross.end());
      std::uint32_t* row = by_piece.data() + static_cast<std::size_t>(y) * stride;
      for (std::size_t k = 0; k + 1 < cross.size(); k += 2) {
        const int xs = std::max(0, static_cast<int>(std::ceil(cross[k] - 0.5))), xe = std::min(w - 1, static_cast<int>(std::floor(cross[k + 1] - 0.5)));
        for (int x = xs; x <= xe; ++x) {
          const double xc = x + 0.5;
          bool clear = xc > cross[k] && xc < cross[k + 1];
          for (const auto& [a, bb] : near) clear = clear && !(xc >= a && xc <= bb);
          if (!clear) continue;
          row[x] = row[x] == kNoPolygon ? piece.id : kConflict;  // two pieces: rounding overlap, by depth
        }
      }
    }
  }
  // 2. The rasterizer's coverage and, per pixel, the nearest covering polygon (first on ties):
  //    the piece's polygon is taken where it covers the centre, the nearest one elsewhere.
  std::vector<float> best(count, -std::numeric_limits<float>::infinity());
  ids.assign(count, kNoPolygon);
  std::vector<char> named(count, 0);
  const ScreenRect viewport{0, 0, w, h};
  for (std::size_t k = 0; k < in.triangles.size(); ++k) {
    const RasterTriangle& t = in.triangles[k];
    const std::uint32_t id = in.owner[k];
    rasterize(t, viewport, [&](int x, int y, unsigned mask, simd::F8) {
      for (unsigned m = mask; m; m &= m - 1) {
        const int px = x + std::countr_zero(m);
        const std::size_t at = static_cast<std::size_t>(y) * stride + static_cast<std::size_t>(px);
        const float z = depth_at(t, px, y);
        if (ids[at] == kNoPolygon || z > best[at]) best[at] = z, ids[at] = id;
        if (by_piece[at] == id) named[at] = 1;
      }
    });
  }
  std::size_t edge = 0;
  for (std::size_t i = 0; i < count; ++i) {
    if (ids[i] == kNoPolygon) continue;
    if (named[i])
      ids[i] = by_piece[i];
    else
      ++edge;
  }
  stats.edge_pixels = edge;
}

void weiler_atherton_visibility(const VisibilityInput& in, std::vector<std::uint32_t>& ids, VisibilityStats& stats,
                                std::vector<VisiblePiece>* pieces, const WeilerAthertonLimits& limits) {
  std::vector<VisiblePiece> own = weiler_atherton_pieces(in, stats, limits);
  weiler_atherton_ids(in, own, ids, stats);
  if (pieces) *pieces = std::move(own);
}

}  // namespace softgfx
