// Andrew's monotone chain: the points sorted by x then y, the lower hull left to right and the
// upper hull right to left, popping while the last turn is not strictly counterclockwise.
#include <softgfx/raster2d/convex_hull.h>

#include <algorithm>

#include <softgfx/raster2d/orient2d.h>

namespace softgfx {

std::vector<Vec2> convex_hull(std::vector<Vec2> p) {
  std::sort(p.begin(), p.end(), [](Vec2 u, Vec2 v) { return u.x < v.x || (u.x == v.x && u.y < v.y); });
  p.erase(std::unique(p.begin(), p.end(), [](Vec2 u, Vec2 v) { return u.x == v.x && u.y == v.y; }), p.end());
  if (p.size() < 3) return {};
  std::vector<Vec2> h(2 * p.size());
  std::size_t k = 0;
  for (std::size_t i = 0; i < p.size(); ++i) {
    while (k >= 2 && orient2d_sign(h[k - 2], h[k - 1], p[i]) <= 0) --k;
    h[k++] = p[i];
  }
  for (std::size_t i = p.size() - 1, t = k + 1; i > 0; --i) {
    while (k >= t && orient2d_sign(h[k - 2], h[k - 1], p[i - 1]) <= 0) --k;
    h[k++] = p[i - 1];
  }
  h.resize(k - 1);
  if (h.size() < 3) return {};
  return h;
}

}  // namespace softgfx
