// Texture mapping ("aplicarea texturilor"): the diffuse colour O_d of a surface point is multiplied
// by a colour read from an image at the point's texture coordinates (u, v), which the rasterizer
// interpolates perspective-correctly (u/w, v/w and 1/w linear in screen space).  Sampling is
// bilinear over the four texels around (u, v); outside [0, 1] the image repeats or its border
// texels extend (clamp).  (0, 0) is the image's bottom-left corner and (1, 1) its top-right
// (OBJ's convention); texel (i, j) of a W × H image has its centre at u = (i + ½)/W,
// v = 1 − (j + ½)/H, j counted from the top row.
#pragma once

#include <vector>

#include <softgfx/image/image.h>
#include <softgfx/math/vec.h>
#include <softgfx/scene/scene.h>

namespace softgfx {

class TextureSampler {
 public:
  TextureSampler() = default;
  TextureSampler(const Image& image, TextureWrap wrap);

  bool empty() const { return texels_.empty(); }
  int width() const { return w_; }
  int height() const { return h_; }
  TextureWrap wrap() const { return wrap_; }

  // Texel (i, j), j from the top, with the wrap rule applied to out-of-range indices.
  Vec3f texel(int i, int j) const;
  // Bilinear sample at (u, v).  Non-finite coordinates give texel (0, 0).
  Vec3f sample(float u, float v) const;

 private:
  int wrap_index(int i, int n) const;
  int w_ = 0, h_ = 0;
  TextureWrap wrap_ = TextureWrap::Repeat;
  std::vector<Vec3f> texels_;  // RGB, row 0 at the top
};

}  // namespace softgfx
