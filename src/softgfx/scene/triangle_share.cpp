// scene_triangle_share: the share's bounds, then each object's part of them.
#include <softgfx/scene/triangle_share.h>

#include <algorithm>
#include <string>

#include <softgfx/util/error.h>

namespace softgfx {

SceneTriangleShare scene_triangle_share(std::span<const std::size_t> counts, int share, int shares) {
  if (shares < 1 || share < 0 || share >= shares)
    fail("share " + std::to_string(share) + " of " + std::to_string(shares) + " is not a share (0 … shares − 1)");
  SceneTriangleShare out;
  for (const std::size_t c : counts) out.total += c;
  const auto bound = [&](int s) { return out.total * static_cast<std::size_t>(s) / static_cast<std::size_t>(shares); };
  out.first = bound(share);
  out.end = bound(share + 1);
  out.windows.reserve(counts.size());
  std::size_t base = 0;
  for (const std::size_t c : counts) {
    out.windows.push_back({std::clamp(out.first, base, base + c) - base, std::clamp(out.end, base, base + c) - base});
    base += c;
  }
  return out;
}

}  // namespace softgfx
