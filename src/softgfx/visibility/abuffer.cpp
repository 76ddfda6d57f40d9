#include <softgfx/visibility/abuffer.h>

#include <algorithm>

namespace softgfx {

void ABufferTile::reset(const ScreenRect& rect, int max_per_pixel) {
  rect_ = rect;
  max_per_pixel_ = std::clamp(max_per_pixel, 1, 65535);
  const std::size_t n = static_cast<std::size_t>(rect.width()) * static_cast<std::size_t>(rect.height());
  head_.assign(n, -1);
  count_.assign(n, 0);
  pool_.clear();
  layers_.clear();
  fragments_ = max_fragments_ = dropped_ = translucent_ = 0;
}

void ABufferTile::add(int x, int y, float key, std::uint32_t id, float opacity) {
  const std::size_t p = index(x, y);
  ++fragments_;
  if (count_[p] < max_per_pixel_) {
    pool_.push_back({key, id, opacity, head_[p]});
    head_[p] = static_cast<std::int32_t>(pool_.size() - 1);
    ++count_[p];
    return;
  }
  // The list is full: the farthest fragment (smallest key; the later one on ties) gives way to a
  // nearer one.
  ++dropped_;
  std::int32_t far = head_[p];
  for (std::int32_t i = pool_[static_cast<std::size_t>(far)].next; i >= 0; i = pool_[static_cast<std::size_t>(i)].next) {
    const Fragment& f = pool_[static_cast<std::size_t>(i)];
    const Fragment& g = pool_[static_cast<std::size_t>(far)];
    if (f.key < g.key || (f.key == g.key && f.id > g.id)) far = i;
  }
  Fragment& g = pool_[static_cast<std::size_t>(far)];
  if (key > g.key || (key == g.key && id < g.id)) g.key = key, g.id = id, g.opacity = opacity;
}

void ABufferTile::resolve() {
  const std::size_t n = head_.size();
  layer_first_.resize(n);
  layer_count_.resize(n);
  transmittance_.resize(n);
  layers_.clear();
  for (std::size_t p = 0; p < n; ++p) {
    max_fragments_ = std::max<std::size_t>(max_fragments_, count_[p]);
    scratch_.clear();
    for (std::int32_t i = head_[p]; i >= 0; i = pool_[static_cast<std::size_t>(i)].next) scratch_.push_back(pool_[static_cast<std::size_t>(i)]);
    // Front to back: larger keys are nearer; equal depths in scene order.
    std::sort(scratch_.begin(), scratch_.end(),
              [](const Fragment& a, const Fragment& b) { return a.key > b.key || (a.key == b.key && a.id < b.id); });
    layer_first_[p] = static_cast<std::uint32_t>(layers_.size());
    float T = 1.0f;
    for (std::size_t i = 0; i < scratch_.size() && T > 0.0f; ++i) {
      const float a = std::clamp(scratch_[i].opacity, 0.0f, 1.0f);
      if (a > 0.0f || i == 0) layers_.push_back({scratch_[i].id, a * T, i == 0});
      T *= 1.0f - a;
    }
    layer_count_[p] = static_cast<std::uint16_t>(layers_.size() - layer_first_[p]);
    transmittance_[p] = T;
    if (layer_count_[p] > 1) ++translucent_;
  }
}

}  // namespace softgfx
