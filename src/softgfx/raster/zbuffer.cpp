#include <softgfx/raster/zbuffer.h>

#include <algorithm>
#include <cmath>

#include <softgfx/util/error.h>

namespace softgfx {

float DepthKey::from_view_z(double z_v) const {
  if (std::isinf(z_v) && z_v > 0) return kEmptyDepth;
  return static_cast<float>(perspective ? 1.0 / z_v : (far - z_v) / (far - near));
}

double DepthKey::to_view_z(float k) const {
  if (k == kEmptyDepth) return std::numeric_limits<double>::infinity();
  return perspective ? 1.0 / static_cast<double>(k) : far - static_cast<double>(k) * (far - near);
}

DepthTest parse_depth_test(const std::string& text, const std::string& what) {
  if (const std::optional<DepthTest> t = find_enum(kDepthTestNames, text)) return *t;
  fail_field(what, "unknown depth test '" + text + "' (expected " + enum_choices(kDepthTestNames) + ")");
}

const char* to_string(DepthTest t) { return enum_c_name(kDepthTestNames, t); }

void ZBuffer::reset(const ScreenRect& rect) {
  rect_ = rect;
  const std::size_t n = rect.empty() ? 0 : static_cast<std::size_t>(rect.width()) * static_cast<std::size_t>(rect.height());
  keys_.resize(n + 8);
  clear();
}

void ZBuffer::clear(float key) { std::fill(keys_.begin(), keys_.end(), key); }

void load_view_depths(ZBuffer& buffer, const std::vector<float>& view_z, int image_width, const DepthKey& key) {
  const ScreenRect& r = buffer.rect();
  for (int y = r.y0; y < r.y1; ++y) {
    const float* src = view_z.data() + static_cast<std::size_t>(y) * static_cast<std::size_t>(image_width);
    float* dst = buffer.at(r.x0, y);
    for (int x = r.x0; x < r.x1; ++x) dst[x - r.x0] = key.from_view_z(src[x]);
  }
}

void store_view_depths(const ZBuffer& buffer, std::vector<float>& view_z, int image_width, const DepthKey& key) {
  const ScreenRect& r = buffer.rect();
  for (int y = r.y0; y < r.y1; ++y) {
    float* dst = view_z.data() + static_cast<std::size_t>(y) * static_cast<std::size_t>(image_width);
    const float* src = buffer.at(r.x0, y);
    for (int x = r.x0; x < r.x1; ++x) dst[x] = static_cast<float>(key.to_view_z(src[x - r.x0]));
  }
}

}  // namespace softgfx
