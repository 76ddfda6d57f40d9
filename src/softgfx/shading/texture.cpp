#include <softgfx/shading/texture.h>

#include <cmath>

namespace softgfx {

TextureSampler::TextureSampler(const Image& image, TextureWrap wrap) : w_(image.width()), h_(image.height()), wrap_(wrap) {
  texels_.reserve(image.pixels().size());
  for (const Rgba& p : image.pixels()) texels_.push_back({p.r, p.g, p.b});
}

int TextureSampler::wrap_index(int i, int n) const {
  if (wrap_ == TextureWrap::Clamp) return i < 0 ? 0 : (i >= n ? n - 1 : i);
  const int m = i % n;
  return m < 0 ? m + n : m;
}

Vec3f TextureSampler::texel(int i, int j) const {
  const int x = wrap_index(i, w_), y = wrap_index(j, h_);
  return texels_[static_cast<std::size_t>(y) * static_cast<std::size_t>(w_) + static_cast<std::size_t>(x)];
}

Vec3f TextureSampler::sample(float u, float v) const {
  if (texels_.empty()) return {1, 1, 1};
  if (!std::isfinite(u) || !std::isfinite(v)) return texel(0, 0);
  // Continuous texel coordinates with texel centres at integers.
  double s = static_cast<double>(u) * w_ - 0.5;
  double t = (1.0 - static_cast<double>(v)) * h_ - 0.5;
  if (wrap_ == TextureWrap::Repeat) {
    // Reduce far-away coordinates first so that the integer part fits an int.
    s -= std::floor(s / w_) * w_;
    t -= std::floor(t / h_) * h_;
  } else {
    s = s < -1 ? -1 : (s > w_ ? w_ : s);
    t = t < -1 ? -1 : (t > h_ ? h_ : t);
  }
  const double fs = std::floor(s), ft = std::floor(t);
  const int i = static_cast<int>(fs), j = static_cast<int>(ft);
  const float a = static_cast<float>(s - fs), b = static_cast<float>(t - ft);
  const Vec3f top = lerp(texel(i, j), texel(i + 1, j), a);
  const Vec3f bottom = lerp(texel(i, j + 1), texel(i + 1, j + 1), a);
  return lerp(top, bottom, b);
}

}  // namespace softgfx
