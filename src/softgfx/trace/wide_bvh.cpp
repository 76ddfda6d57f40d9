// Collapsing the binary BVH into 4-wide nodes, and the 4-box slab test (Kay & Kajiya) of one
// node: AVX2 computes (b − o)·(1/d) for the four lower and four upper corners of an axis in one
// register; the scalar twin does the same operations one lane at a time.  Both give the binary
// slab_entry's floats: the same subtraction and product per corner, then only min and max (exact).
#include <softgfx/trace/wide_bvh.h>

#include <algorithm>

#include <softgfx/util/huge_pages.h>

namespace softgfx::trace {

WideBvh::WideBvh(const Bvh& binary) {
  if (binary.nodes.empty()) return;
  empty_ = false;
  const BvhNode& root = binary.nodes[0];
  root_bounds = root.bounds;
  if (root.is_leaf()) {
    root_leaf_first = root.index;
    root_leaf_count = root.count;
    return;
  }
  // Depth first, so that a subtree's wide nodes lie together.  work: (binary inner node, wide
  // node slot it fills).
  struct Work {
    std::uint32_t binary, wide;
  };
  reserve_huge_pages(nodes, binary.nodes.size() / 3 + 1);
  nodes.push_back({});
  std::vector<Work> stack{{0, 0}};
  while (!stack.empty()) {
    const Work w = stack.back();
    stack.pop_back();
    const BvhNode& n = binary.nodes[w.binary];
    // The four lanes: the grandchildren of n, or a leaf child twice.
    std::uint32_t lanes[4];
    for (int half = 0; half < 2; ++half) {
      const std::uint32_t c = n.index + static_cast<std::uint32_t>(half);
      const BvhNode& child = binary.nodes[c];
      lanes[2 * half] = child.is_leaf() ? c : child.index;
      lanes[2 * half + 1] = child.is_leaf() ? c : child.index + 1;
    }
    WideBvhNode out{};
    Work inner[4];  // the lanes that are inner nodes (no allocation per node)
    int inner_count = 0;
    for (int l = 0; l < 4; ++l) {
      const BvhNode& b = binary.nodes[lanes[l]];
      for (int a = 0; a < 3; ++a) {
        out.bounds[a][l] = b.bounds.lo[static_cast<std::size_t>(a)];
        out.bounds[a][4 + l] = b.bounds.hi[static_cast<std::size_t>(a)];
      }
      if (b.is_leaf()) {
        out.ref[l] = b.index;
        out.count[l] = b.count;
      } else {
        out.ref[l] = static_cast<std::uint32_t>(nodes.size());
        out.count[l] = 0;
        nodes.push_back({});
        inner[inner_count++] = {lanes[l], out.ref[l]};
      }
    }
    nodes[w.wide] = out;
    for (int k = inner_count - 1; k >= 0; --k) stack.push_back(inner[k]);
  }
}

void WideBvh::slabs_scalar(const WideBvhNode& n, Vec3f org, Vec3f inv, float tmin, WideSlabs& out) {
  float entry[3][4], exit[3][4];
  for (std::size_t a = 0; a < 3; ++a)
    for (int l = 0; l < 4; ++l) {
      const float t0 = (n.bounds[a][l] - org[a]) * inv[a];
      const float t1 = (n.bounds[a][4 + l] - org[a]) * inv[a];
      entry[a][l] = std::min(t0, t1);
      exit[a][l] = std::max(t0, t1);
    }
  for (int l = 0; l < 4; ++l) {
    out.lane_near[l] = std::max(std::max(entry[0][l], entry[1][l]), std::max(entry[2][l], tmin));
    out.lane_far[l] = std::min(std::min(exit[0][l], exit[1][l]), exit[2][l]);
  }
  // A half's box is the union of its two lanes' boxes: per axis the smaller entry, the larger exit.
  for (int h = 0; h < 4; ++h) {
    const int l = 2 * (h & 1);
    float en[3], ex[3];
    for (int a = 0; a < 3; ++a) {
      en[a] = std::min(entry[a][l], entry[a][l + 1]);
      ex[a] = std::max(exit[a][l], exit[a][l + 1]);
    }
    out.half_near[h] = std::max(std::max(en[0], en[1]), std::max(en[2], tmin));
    out.half_far[h] = std::min(std::min(ex[0], ex[1]), ex[2]);
  }
}


}  // namespace softgfx::trace
