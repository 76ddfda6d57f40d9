// The z-buffer's depth test on eight lanes at once (zbuffer.h): which fragments of a row of eight
// pixels pass against the stored keys (keys grow toward the eye), and the test with the write.
// Internal: the lanes are simd.h's, whose layout follows -march.
#pragma once

#include <type_traits>

#include <softgfx/raster/detail/simd.h>
#include <softgfx/raster/zbuffer.h>

namespace softgfx {

// Lanes whose fragment key passes the test against the stored key (keys grow toward the eye).
inline unsigned depth_pass_mask(DepthTest test, simd::F8 fragment, simd::F8 stored) {
  using namespace simd;
  switch (test) {
    case DepthTest::Less: return gt_mask(fragment, stored);
    case DepthTest::LessEqual: return ge_mask(fragment, stored);
    case DepthTest::Greater: return lt_mask(fragment, stored);
    case DepthTest::GreaterEqual: return le_mask(fragment, stored);
    case DepthTest::Equal: return eq_mask(fragment, stored);
    case DepthTest::NotEqual: return ne_mask(fragment, stored);
    case DepthTest::Always: return 0xffu;
    case DepthTest::Never: return 0u;
  }
  return 0u;
}

template <typename Lanes>
inline unsigned ZBuffer::test_and_write(int x, int y, unsigned candidates, Lanes fragment, DepthTest test) {
  static_assert(std::is_same_v<Lanes, simd::F8>, "the z-buffer's lanes are simd::F8");
  float* p = at(x, y);
  const unsigned pass = candidates & depth_pass_mask(test, fragment, simd::load(p));
  if (pass) simd::store_masked(p, fragment, pass);
  return pass;
}

}  // namespace softgfx
