// Collapsing the binary BVH into 4-wide nodes, and the 4-box slab test (Kay & Kajiya) of one
// node: AVX2 computes (b − o)·(1/d) for the four lower and four upper corners of an axis in one
// register; the scalar twin does the same operations one lane at a time.  Both give the binary
// slab_entry's floats: the same subtraction and product per corner, then only min and max (exact).
#include <softgfx/trace/wide_bvh.h>

#include <algorithm>

#include <softgfx/util/huge_pages.h>

namespace softgfx::trace {

namespace {

// out.bounds[a][l] = lane l's node's lo[a], out.bounds[a][4 + l] its hi[a]: the transpose of the
// four nodes' first six floats (moved, not computed).
void store_lane_bounds(const BvhNode* nodes, const std::uint32_t (&lanes)[4], WideBvhNode& out) {
#if defined(__AVX2__)
  // Each node as a row (lo.x, lo.y, lo.z, hi.x, hi.y, hi.z, index, count), transposed in two
  // 4 × 4 halves: c_k holds column k in its lower half and column k + 4 in its upper one.
  const auto row = [&](int l) { return _mm256_loadu_ps(&nodes[lanes[l]].bounds.lo.x); };
  const __m256 r0 = row(0), r1 = row(1), r2 = row(2), r3 = row(3);
  const __m256 t0 = _mm256_unpacklo_ps(r0, r1), t1 = _mm256_unpackhi_ps(r0, r1);
  const __m256 t2 = _mm256_unpacklo_ps(r2, r3), t3 = _mm256_unpackhi_ps(r2, r3);
  const __m256 c0 = _mm256_shuffle_ps(t0, t2, _MM_SHUFFLE(1, 0, 1, 0)), c1 = _mm256_shuffle_ps(t0, t2, _MM_SHUFFLE(3, 2, 3, 2));
  const __m256 c2 = _mm256_shuffle_ps(t1, t3, _MM_SHUFFLE(1, 0, 1, 0)), c3 = _mm256_shuffle_ps(t1, t3, _MM_SHUFFLE(3, 2, 3, 2));
  _mm256_store_ps(out.bounds[0], _mm256_permute2f128_ps(c0, c3, 0x20));  // lo.x | hi.x
  _mm256_store_ps(out.bounds[1], _mm256_permute2f128_ps(c1, c0, 0x30));  // lo.y | hi.y
  _mm256_store_ps(out.bounds[2], _mm256_permute2f128_ps(c2, c1, 0x30));  // lo.z | hi.z
#else
  for (int l = 0; l < 4; ++l) {
    const Aabb& b = nodes[lanes[l]].bounds;
    for (int a = 0; a < 3; ++a) {
      out.bounds[a][l] = b.lo[static_cast<std::size_t>(a)];
      out.bounds[a][4 + l] = b.hi[static_cast<std::size_t>(a)];
    }
  }
#endif
}

}  // namespace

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
    store_lane_bounds(binary.nodes.data(), lanes, out);
    for (int l = 0; l < 4; ++l) {
      const BvhNode& b = binary.nodes[lanes[l]];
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
