// Binary space partitioning tree (Fuchs, Kedem & Naylor 1980; "arbori BSP" in the notes): built
// once from the scene's world-space polygons, independent of the viewpoint.  A polygon p_k is
// chosen as the root; its plane a·x + b·y + c·z + d = 0 splits space into S_k (> 0, its front) and
// S_k' (< 0); the other polygons go to one side or, crossing the plane, are split in two; both
// sides are partitioned the same way until every set holds one plane's polygons.  Displaying for
// an eye: first the side of the root's plane the eye is not on, then p_k, then the eye's side.
// Invariants: the fragments partition the input polygons (every fragment is a convex piece of one,
// carries its source index and the half-spaces of the planes that cut it, so a point of the
// polygon belongs to exactly one fragment); the traversal lists every fragment once, a fragment after every
// fragment that may lie behind it as seen from the eye; the tree is flat (nodes in an array,
// children by index) and built and traversed without recursion, so its depth is not limited by
// the call stack.
#pragma once

#include <cstddef>
#include <cstdint>
#include <span>
#include <vector>

#include <softgfx/math/vec.h>

namespace softgfx {

struct BspConfig {
  // The root of each subtree is the candidate (of up to this many, spread evenly over the set)
  // whose plane splits the fewest other polygons: few splits keep the tree small.
  int candidates = 8;
  // At most this many fragments (splitting can grow n polygons to O(n²)); beyond it the build
  // fails with an Error naming the limit.
  std::size_t max_fragments = std::size_t{1} << 22;
};

class BspTree {
 public:
  struct Fragment {
    std::uint32_t first = 0, count = 0;  // vertices in vertices()
    std::uint32_t source = 0;            // the input polygon it is a piece of
    std::uint32_t first_cut = 0, cut_count = 0;  // its half-spaces in cuts()
  };
  // A fragment is its source polygon ∩ the half-spaces of the planes that split it on the way
  // down: a·x + b·y + c·z + d ≥ 0 (the front part), or > 0 with the plane negated (the back
  // part), so that the parts of a polygon partition it exactly, points on the plane included.
  struct Cut {
    Vec4 plane;
    bool strict = false;
    bool contains(const Vec3& p) const {
      const double s = plane.x * p.x + plane.y * p.y + plane.z * p.z + plane.w;
      return strict ? s > 0 : s >= 0;
    }
  };
  struct Node {
    Vec4 plane;                    // unit normal (a, b, c) and d
    std::int32_t front = -1, back = -1;  // child nodes (−1: empty)
    std::uint32_t first = 0, count = 0;  // its coplanar fragments: fragment_order()[first .. first + count)
  };

  BspTree() = default;
  // Builds the tree of the polygons polygon(i) (i < count, each convex, vertices in order);
  // degenerate polygons (no plane) are left out.
  template <typename PolygonAt>
  void build(std::size_t count, PolygonAt&& polygon, const BspConfig& config = {}) {
    std::vector<Vec3> vertices;
    std::vector<std::uint32_t> first{0};
    for (std::size_t i = 0; i < count; ++i) {
      for (const Vec3& v : polygon(i)) vertices.push_back(v);
      first.push_back(static_cast<std::uint32_t>(vertices.size()));
    }
    build_from(vertices, first, config);
  }

  // Fragment indices back to front as seen from `eye` (a perspective view) or, with perspective
  // false, looking along `direction` (a parallel projection: the eye at infinity behind).
  void back_to_front(const Vec3& eye, bool perspective, const Vec3& direction, std::vector<std::uint32_t>& order) const;

  std::span<const Node> nodes() const { return nodes_; }
  std::span<const Fragment> fragments() const { return fragments_; }
  std::span<const Vec3> vertices() const { return vertices_; }
  std::span<const Vec3> fragment(std::size_t f) const {
    return {vertices_.data() + fragments_[f].first, fragments_[f].count};
  }
  std::span<const Cut> cuts(std::size_t f) const { return {cuts_.data() + fragments_[f].first_cut, fragments_[f].cut_count}; }
  const Vec4& plane(std::size_t f) const { return planes_[f]; }  // its source polygon's plane
  // Does the line through a and b (a pixel's ray) meet the plane of fragment f's source polygon
  // at a point of the fragment, inside all its cuts?  True for a fragment that was never cut and
  // for a line parallel to the plane: the caller has already found the pixel on the polygon.
  bool line_meets_fragment(std::size_t f, const Vec3& a, const Vec3& b) const;
  // The fragments the tree draws (a split fragment is replaced by its two parts).
  std::span<const std::uint32_t> drawn_fragments() const { return node_fragments_; }
  std::size_t splits() const { return splits_; }
  std::size_t depth() const { return depth_; }

 private:
  void build_from(const std::vector<Vec3>& vertices, const std::vector<std::uint32_t>& first, const BspConfig& config);
  std::vector<Node> nodes_;
  std::vector<Fragment> fragments_;
  std::vector<std::uint32_t> node_fragments_;  // per node, its coplanar fragments
  std::vector<Vec3> vertices_;
  std::vector<Cut> cuts_;
  std::vector<Vec4> planes_;
  std::size_t splits_ = 0, depth_ = 0;
};

}  // namespace softgfx
