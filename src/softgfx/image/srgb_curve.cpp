// The sRGB transfer curve of IEC 61966-2-1 and its inverse (declared in image.h).  Invariant: the
// same bits natively and in the playground, so the power is the portable powf (glibc's x86-64 build
// takes an FMA variant that rounds some powers otherwise than musl's).
#include <softgfx/image/image.h>

#include <softgfx/math/portable_pow.h>

namespace softgfx {

float srgb_encode(float v) {
  v = v > 0 ? (v < 1 ? v : 1) : 0;
  return v <= 0.0031308f ? 12.92f * v : 1.055f * portable_powf(v, 1.0f / 2.4f) - 0.055f;
}

float srgb_decode(float e) {
  e = e > 0 ? (e < 1 ? e : 1) : 0;
  return e <= 0.04045f ? e / 12.92f : portable_powf((e + 0.055f) / 1.055f, 2.4f);
}

}  // namespace softgfx
