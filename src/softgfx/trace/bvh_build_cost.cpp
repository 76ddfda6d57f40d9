// The SAH cost of a built BVH: one pass over the nodes, areas in double (the sum of ~10^5
// terms of mixed size would lose digits in float).
#include <softgfx/trace/bvh_build_cost.h>

namespace softgfx::trace {
namespace {

double half_area(const Aabb& b) {
  const double ex = double(b.hi.x) - b.lo.x, ey = double(b.hi.y) - b.lo.y, ez = double(b.hi.z) - b.lo.z;
  return ex * ey + ey * ez + ez * ex;
}

}  // namespace

double sah_cost(const Bvh& bvh, const BvhConfig& config) {
  if (bvh.nodes.empty()) return 0;
  double sum = 0;
  for (const BvhNode& n : bvh.nodes) {
    const double cost = n.is_leaf() ? double(config.intersection_cost) * n.count : double(config.traversal_cost);
    sum += cost * half_area(n.bounds);
  }
  const double root = half_area(bvh.nodes[0].bounds);
  if (root > 0) return sum / root;
  double plain = 0;
  for (const BvhNode& n : bvh.nodes)
    plain += n.is_leaf() ? double(config.intersection_cost) * n.count : double(config.traversal_cost);
  return plain;
}

}  // namespace softgfx::trace
