#include <softgfx/raster/clip.h>

#include <algorithm>
#include <cstring>

namespace softgfx {

int clip_polygon(const float* in, int n, int stride, unsigned planes, const ClipVolume& volume, float* out) {
  float buffer[2][kMaxClipVertices * kMaxClipStride];
  const std::size_t vsize = static_cast<std::size_t>(stride) * sizeof(float);
  const float* src = in;
  int count = n;
  int which = 0;
  for (int plane = 0; plane < 6 && count > 0; ++plane) {
    if (!(planes & (1u << plane))) continue;
    float dist[kMaxClipVertices];
    bool any_out = false;
    for (int i = 0; i < count; ++i) {
      dist[i] = volume.distance(plane, src + i * stride);
      any_out |= dist[i] < 0;
    }
    if (!any_out) continue;  // wholly inside this plane: nothing to do
    float* dst = buffer[which];
    int m = 0;
    for (int i = 0; i < count; ++i) {
      const int j = i + 1 == count ? 0 : i + 1;
      const float* a = src + i * stride;
      const float* b = src + j * stride;
      const bool a_in = dist[i] >= 0, b_in = dist[j] >= 0;
      if (a_in) std::memcpy(dst + m++ * stride, a, vsize);
      if (a_in != b_in) {
        // The crossing point, from the inside end toward the outside end (see clip.h).
        const float* p = a_in ? a : b;
        const float* q = a_in ? b : a;
        const float dp = a_in ? dist[i] : dist[j], dq = a_in ? dist[j] : dist[i];
        const float t = dp / (dp - dq);
        float* v = dst + m++ * stride;
        for (int k = 0; k < stride; ++k) v[k] = p[k] + t * (q[k] - p[k]);
      }
    }
    count = m >= 3 ? m : 0;
    src = dst;
    which ^= 1;
  }
  if (count > 0) std::memcpy(out, src, static_cast<std::size_t>(count) * vsize);
  return count;
}

}  // namespace softgfx
