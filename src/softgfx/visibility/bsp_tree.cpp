#include <softgfx/visibility/bsp_tree.h>

#include <algorithm>
#include <cmath>
#include <string>

#include <softgfx/geometry/normals.h>
#include <softgfx/util/error.h>

namespace softgfx {
namespace {

// The plane of a polygon by Newell's method (unit normal; zero for a degenerate polygon).
Vec4 plane_of(std::span<const Vec3> v) {
  const PlaneEquation pl = plane_equation(v);
  return {pl.normal.x, pl.normal.y, pl.normal.z, pl.d};
}

double side(const Vec4& p, const Vec3& v) { return p.x * v.x + p.y * v.y + p.z * v.z + p.w; }

enum class Side { Coplanar, Front, Back, Spanning };

Side classify(const Vec4& p, std::span<const Vec3> v, double eps) {
  bool front = false, back = false;
  for (const Vec3& q : v) {
    const double s = side(p, q);
    front |= s > eps;
    back |= s < -eps;
  }
  return front && back ? Side::Spanning : front ? Side::Front : back ? Side::Back : Side::Coplanar;
}

}  // namespace

void BspTree::build_from(const std::vector<Vec3>& vertices, const std::vector<std::uint32_t>& first, const BspConfig& config) {
  nodes_.clear();
  fragments_.clear();
  node_fragments_.clear();
  vertices_.clear();
  cuts_.clear();
  planes_.clear();
  splits_ = depth_ = 0;
  // The tolerance of "on the plane", relative to the size of the scene.
  double extent = 0;
  for (const Vec3& v : vertices) extent = std::max({extent, std::fabs(v.x), std::fabs(v.y), std::fabs(v.z)});
  const double eps = 1e-7 * std::max(extent, 1e-30);

  std::vector<Vec4>& planes = planes_;  // per fragment
  // A new fragment; `parent` (if any) passes on its cuts, and `cut` is added.
  auto add_fragment = [&](std::span<const Vec3> v, std::uint32_t source, const Vec4& plane, std::int64_t parent = -1,
                          const Cut& cut = {}) {
    if (fragments_.size() >= config.max_fragments)
      fail("bsp: more than " + std::to_string(config.max_fragments) + " fragments after splitting (the scene is too large or too intertwined for a BSP tree)");
    Fragment f;
    f.first = static_cast<std::uint32_t>(vertices_.size());
    f.count = static_cast<std::uint32_t>(v.size());
    f.source = source;
    f.first_cut = static_cast<std::uint32_t>(cuts_.size());
    if (parent >= 0) {
      const Fragment& pf = fragments_[static_cast<std::size_t>(parent)];
      for (std::uint32_t c = 0; c < pf.cut_count; ++c) cuts_.push_back(cuts_[pf.first_cut + c]);
      cuts_.push_back(cut);
      f.cut_count = pf.cut_count + 1;
    }
    vertices_.insert(vertices_.end(), v.begin(), v.end());
    fragments_.push_back(f);
    planes.push_back(plane);
    return static_cast<std::uint32_t>(fragments_.size() - 1);
  };
  std::vector<std::uint32_t> all;
  for (std::size_t i = 0; i + 1 < first.size(); ++i) {
    const std::span<const Vec3> v(vertices.data() + first[i], first[i + 1] - first[i]);
    if (v.size() < 3) continue;
    const Vec4 pl = plane_of(v);
    if (pl.x == 0 && pl.y == 0 && pl.z == 0) continue;
    all.push_back(add_fragment(v, static_cast<std::uint32_t>(i), pl));
  }

  // Work items: a set of fragments to partition into the node `node` at depth `level`.
  struct Item {
    std::vector<std::uint32_t> set;
    std::int32_t node;
    std::size_t level;
  };
  std::vector<Item> stack;
  if (all.empty()) return;
  nodes_.push_back({});
  stack.push_back({std::move(all), 0, 1});
  std::vector<Vec3> front_v, back_v;
  while (!stack.empty()) {
    Item item = std::move(stack.back());
    stack.pop_back();
    depth_ = std::max(depth_, item.level);
    std::vector<std::uint32_t>& set = item.set;
    // Choose the root: the candidate whose plane splits the fewest others (counted on a sample
    // of at most 256), with balance as the second criterion so that the tree stays shallow.
    std::uint32_t root = set[0];
    std::size_t best = SIZE_MAX;
    const std::size_t k = std::min<std::size_t>(set.size(), static_cast<std::size_t>(std::max(1, config.candidates)));
    const std::size_t sample = std::min<std::size_t>(set.size(), 256);
    for (std::size_t c = 0; c < k; ++c) {
      const std::uint32_t cand = set[c * set.size() / k];
      std::size_t cuts = 0, nf = 0, nb = 0;
      for (std::size_t i = 0; i < sample; ++i) {
        const std::uint32_t f = set[i * set.size() / sample];
        if (f == cand) continue;
        switch (classify(planes[cand], fragment(f), eps)) {
          case Side::Spanning: ++cuts; break;
          case Side::Front: ++nf; break;
          case Side::Back: ++nb; break;
          case Side::Coplanar: break;
        }
      }
      const std::size_t score = 8 * cuts + (nf > nb ? nf - nb : nb - nf);
      if (score < best) best = score, root = cand;
    }
    const Vec4 plane = planes[root];
    std::vector<std::uint32_t> coplanar, front, back;
    for (std::uint32_t f : set) {
      if (f == root) {
        coplanar.push_back(f);
        continue;
      }
      switch (classify(plane, fragment(f), eps)) {
        case Side::Coplanar: coplanar.push_back(f); break;
        case Side::Front: front.push_back(f); break;
        case Side::Back: back.push_back(f); break;
        case Side::Spanning: {
          // Split by the plane (Sutherland–Hodgman; points on the plane go to both parts).
          front_v.clear();
          back_v.clear();
          const std::span<const Vec3> v = fragment(f);
          for (std::size_t i = 0; i < v.size(); ++i) {
            const Vec3 a = v[i], b = v[(i + 1) % v.size()];
            const double sa = side(plane, a), sb = side(plane, b);
            if (sa >= -eps) front_v.push_back(a);
            if (sa <= eps) back_v.push_back(a);
            if ((sa > eps && sb < -eps) || (sa < -eps && sb > eps)) {
              const Vec3 m = a + (b - a) * (sa / (sa - sb));
              front_v.push_back(m);
              back_v.push_back(m);
            }
          }
          const std::uint32_t source = fragments_[f].source;
          const Vec4 pf = planes[f];
          ++splits_;
          const Cut front_cut{plane, false}, back_cut{{-plane.x, -plane.y, -plane.z, -plane.w}, true};
          if (front_v.size() >= 3) front.push_back(add_fragment(front_v, source, pf, f, front_cut));
          if (back_v.size() >= 3) back.push_back(add_fragment(back_v, source, pf, f, back_cut));
          break;
        }
      }
    }
    // Coplanar fragments are drawn in descending source order, so that where coplanar polygons
    // overlap the first in scene order is drawn last and wins, as under the z-buffer's `less`.
    std::sort(coplanar.begin(), coplanar.end(),
              [&](std::uint32_t a, std::uint32_t b) { return fragments_[a].source > fragments_[b].source; });
    Node& node = nodes_[static_cast<std::size_t>(item.node)];
    node.plane = plane;
    node.first = static_cast<std::uint32_t>(node_fragments_.size());
    node.count = static_cast<std::uint32_t>(coplanar.size());
    node_fragments_.insert(node_fragments_.end(), coplanar.begin(), coplanar.end());
    for (int s = 0; s < 2; ++s) {
      std::vector<std::uint32_t>& sub = s == 0 ? front : back;
      if (sub.empty()) continue;
      const auto child = static_cast<std::int32_t>(nodes_.size());
      if (s == 0)
        nodes_[static_cast<std::size_t>(item.node)].front = child;
      else
        nodes_[static_cast<std::size_t>(item.node)].back = child;
      nodes_.push_back({});
      stack.push_back({std::move(sub), child, item.level + 1});
    }
  }
}

void BspTree::back_to_front(const Vec3& eye, bool perspective, const Vec3& direction, std::vector<std::uint32_t>& order) const {
  order.clear();
  if (nodes_.empty()) return;
  // An explicit stack of (node, expanded): a node is expanded into far side, itself, near side.
  struct Entry {
    std::int32_t node;
    bool emit;  // true: output the node's fragments now
  };
  std::vector<Entry> stack{{0, false}};
  while (!stack.empty()) {
    const Entry e = stack.back();
    stack.pop_back();
    const Node& n = nodes_[static_cast<std::size_t>(e.node)];
    if (e.emit) {
      for (std::uint32_t i = 0; i < n.count; ++i) order.push_back(node_fragments_[n.first + i]);
      continue;
    }
    // Which side of the plane is the eye on?  (Parallel: the eye lies at infinity against the
    // projectors' direction.)
    const double s = perspective ? side(n.plane, eye) : -(n.plane.x * direction.x + n.plane.y * direction.y + n.plane.z * direction.z);
    const std::int32_t near = s >= 0 ? n.front : n.back;
    const std::int32_t far = s >= 0 ? n.back : n.front;
    // Pushed in reverse: far side first, then the node, then the near side.
    if (near >= 0) stack.push_back({near, false});
    stack.push_back({e.node, true});
    if (far >= 0) stack.push_back({far, false});
  }
}

bool BspTree::line_meets_fragment(std::size_t f, const Vec3& a, const Vec3& b) const {
  const std::span<const Cut> fragment_cuts = cuts(f);
  if (fragment_cuts.empty()) return true;
  const Vec4& pl = planes_[f];
  const Vec3 d = b - a;
  const double den = pl.x * d.x + pl.y * d.y + pl.z * d.z;
  if (den == 0) return true;
  const double t = -(pl.x * a.x + pl.y * a.y + pl.z * a.z + pl.w) / den;
  const Vec3 p = a + d * t;  // where the line meets the polygon's plane
  for (const Cut& c : fragment_cuts)
    if (!c.contains(p)) return false;
  return true;
}

}  // namespace softgfx
