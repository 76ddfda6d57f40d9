// The framebuffer: a width × height grid of linear float RGBA pixels, row 0 at the top (image
// convention: pixel (i, j), i to the right, j downward).  Values are linear intensities; 8-bit
// outputs store round(255·clamp(v, 0, 1)) with no gamma curve unless sRGB is asked for.
#pragma once

#include <cmath>
#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include <softgfx/util/error.h>

namespace softgfx {

// Rows [begin, end) of an image of known height, for rendering an image in bands (streamed to a
// file) or in pieces on several machines: a renderer given rows renders a frame of end − begin
// rows whose pixels equal those rows of the whole image.  end = 0 means "to the bottom"; the
// default is the whole image.
struct RowRange {
  int begin = 0, end = 0;
  constexpr bool whole() const { return begin == 0 && end == 0; }
  constexpr int last(int height) const { return end == 0 ? height : end; }  // the end, resolved
  constexpr bool operator==(const RowRange&) const = default;
};

struct Rgba {
  float r = 0, g = 0, b = 0, a = 1;
  constexpr bool operator==(const Rgba&) const = default;
};

class Image {
 public:
  // Images are limited to kMaxSide × kMaxSide (the contract's 16384); larger or empty sizes
  // are an Error, never an allocation attempt.
  static constexpr int kMaxSide = 16384;

  Image() = default;
  Image(int width, int height, Rgba fill = {0, 0, 0, 1}) : w_(width), h_(height) {
    check_size(width, height);
    px_.assign(static_cast<std::size_t>(width) * static_cast<std::size_t>(height), fill);
  }

  static void check_size(int width, int height) {
    if (width <= 0 || height <= 0 || width > kMaxSide || height > kMaxSide)
      fail("image size " + std::to_string(width) + "x" + std::to_string(height) +
           " is out of range (1..16384 on each side)");
  }

  int width() const { return w_; }
  int height() const { return h_; }
  bool empty() const { return px_.empty(); }
  bool contains(int i, int j) const { return i >= 0 && j >= 0 && i < w_ && j < h_; }

  Rgba& at(int i, int j) { return px_[index(i, j)]; }
  const Rgba& at(int i, int j) const { return px_[index(i, j)]; }
  Rgba* row(int j) { return px_.data() + static_cast<std::size_t>(j) * w_; }
  const Rgba* row(int j) const { return px_.data() + static_cast<std::size_t>(j) * w_; }
  std::vector<Rgba>& pixels() { return px_; }
  const std::vector<Rgba>& pixels() const { return px_; }

 private:
  std::size_t index(int i, int j) const { return static_cast<std::size_t>(j) * w_ + i; }
  int w_ = 0, h_ = 0;
  std::vector<Rgba> px_;
};

// One channel quantised as the contract's 8-bit outputs do: round(255·clamp(v, 0, 1)), halves
// up (NaN stores 0).
inline std::uint8_t to_8bit(float v) {
  v = v > 0 ? (v < 1 ? v : 1) : 0;
  return static_cast<std::uint8_t>(v * 255.0f + 0.5f);
}

// The sRGB transfer curve (IEC 61966-2-1) from linear intensity to the encoded value, both in
// [0, 1]: a linear toe below 0.0031308, then 1.055·v^(1/2.4) − 0.055 (image/srgb_curve.cpp).
float srgb_encode(float v);
// Its inverse, from an encoded value to linear intensity.
float srgb_decode(float e);

// 8-bit quantisation of a linear value, through the sRGB curve when `srgb` is set.
inline std::uint8_t encode_8bit(float v, bool srgb) { return to_8bit(srgb ? srgb_encode(v) : v); }

}  // namespace softgfx
