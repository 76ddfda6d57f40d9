// The resolve of a tile into the frame: planar float colour → interleaved RGBA rows (AVX2: four
// pixels per 4×4 transpose, streamed past the caches), depth keys → view depths.
// Invariants: the values written are the tile's own, bit for bit, with or without AVX2.
#include <softgfx/render/detail/tile_resolve.h>

// (simd.h says whether the build has AVX2: without it, SOFTGFX_SIMD_AVX2 is undefined here and
// the resolve silently falls back to its scalar loop.)
#include <softgfx/raster/detail/simd.h>

#include <cstddef>
#include <cstdint>

namespace softgfx::raster_detail {

// The image is written once per frame and not read back, so the stores bypass the caches.
void resolve_tile_colors(const TileTarget& tt, const ScreenRect& rect, int y0, int y1, Image& color, int first_row) {
  const std::size_t stride = static_cast<std::size_t>(rect.width());
  for (int y = y0; y < y1; ++y) {
    const std::size_t o = static_cast<std::size_t>(y - rect.y0) * stride;
    const float* r = tt.r() + o;
    const float* g = tt.g() + o;
    const float* b = tt.b() + o;
    Rgba* row = color.row(y - first_row) + rect.x0;
    std::size_t i = 0;
#if SOFTGFX_SIMD_AVX2
    if (reinterpret_cast<std::uintptr_t>(row) % 16 == 0) {
      const __m128 one = _mm_set1_ps(1.0f);
      for (; i + 4 <= stride; i += 4) {
        __m128 c0 = _mm_loadu_ps(r + i), c1 = _mm_loadu_ps(g + i), c2 = _mm_loadu_ps(b + i), c3 = one;
        _MM_TRANSPOSE4_PS(c0, c1, c2, c3);
        float* dst = reinterpret_cast<float*>(row + i);
        _mm_stream_ps(dst, c0);
        _mm_stream_ps(dst + 4, c1);
        _mm_stream_ps(dst + 8, c2);
        _mm_stream_ps(dst + 12, c3);
      }
    }
#endif
    for (; i < stride; ++i) row[i] = Rgba{r[i], g[i], b[i], 1.0f};
  }
#if SOFTGFX_SIMD_AVX2
  _mm_sfence();
#endif
}

void resolve_tile_background(const ScreenRect& rect, int y0, int y1, const Rgba& value, Image& color, int first_row) {
  const std::size_t width = static_cast<std::size_t>(rect.width());
  for (int y = y0; y < y1; ++y) {
    Rgba* row = color.row(y - first_row) + rect.x0;
    std::size_t i = 0;
#if SOFTGFX_SIMD_AVX2
    if (reinterpret_cast<std::uintptr_t>(row) % 16 == 0) {
      // (One pixel to reach a 32-byte boundary, then two pixels a store.)
      const __m128 c = _mm_setr_ps(value.r, value.g, value.b, value.a);
      if (reinterpret_cast<std::uintptr_t>(row) % 32 != 0 && i < width) _mm_stream_ps(reinterpret_cast<float*>(row + i++), c);
      const __m256 c2 = _mm256_setr_m128(c, c);
      for (; i + 8 <= width; i += 8) {
        float* dst = reinterpret_cast<float*>(row + i);
        _mm256_stream_ps(dst, c2);
        _mm256_stream_ps(dst + 8, c2);
        _mm256_stream_ps(dst + 16, c2);
        _mm256_stream_ps(dst + 24, c2);
      }
      for (; i + 2 <= width; i += 2) _mm256_stream_ps(reinterpret_cast<float*>(row + i), c2);
      for (; i < width; ++i) _mm_stream_ps(reinterpret_cast<float*>(row + i), c);
    }
#endif
    for (; i < width; ++i) row[i] = value;
  }
#if SOFTGFX_SIMD_AVX2
  _mm_sfence();
#endif
}

void resolve_tile_depths(const ZBuffer& depth, int y0, int y1, std::vector<float>& view_z, int width, int first_row,
                         const DepthKey& key) {
  const ScreenRect& r = depth.rect();
  for (int y = y0; y < y1; ++y) {
    float* dst = view_z.data() + static_cast<std::size_t>(y - first_row) * static_cast<std::size_t>(width);
    const float* src = depth.at(r.x0, y);
    for (int x = r.x0; x < r.x1; ++x) dst[x] = static_cast<float>(key.to_view_z(src[x - r.x0]));
  }
}

}  // namespace softgfx::raster_detail
