// The 2D raster canvas: a W × H grid of packed 8-bit RGBA pixels (one uint32 each) addressed on
// the integer lattice in mathematical orientation, lattice point (x, y) for 0 ≤ x < W, 0 ≤ y < H,
// y UP.  Written to an Image the lattice row y becomes image row H−1−y.  A scissor rectangle
// (always inside the canvas) gives per-pixel clipping: plot() and fill_span() write only inside
// it; the *_unchecked forms are for callers that clipped analytically beforehand.
#pragma once

#include <cstddef>
#include <cstdint>
#include <vector>

#include <softgfx/image/image.h>
#include <softgfx/raster2d/pixel.h>

namespace softgfx {

// Packed colour: byte 0 = R, 1 = G, 2 = B, 3 = A (little-endian uint32 r | g<<8 | b<<16 | a<<24).
using Rgba8 = std::uint32_t;

constexpr Rgba8 rgba8(std::uint8_t r, std::uint8_t g, std::uint8_t b, std::uint8_t a = 255) {
  return static_cast<Rgba8>(r) | static_cast<Rgba8>(g) << 8 | static_cast<Rgba8>(b) << 16 |
         static_cast<Rgba8>(a) << 24;
}
constexpr std::uint8_t red8(Rgba8 c) { return static_cast<std::uint8_t>(c); }
constexpr std::uint8_t green8(Rgba8 c) { return static_cast<std::uint8_t>(c >> 8); }
constexpr std::uint8_t blue8(Rgba8 c) { return static_cast<std::uint8_t>(c >> 16); }
constexpr std::uint8_t alpha8(Rgba8 c) { return static_cast<std::uint8_t>(c >> 24); }
// Float colour → packed, each channel round(255·clamp(v, 0, 1)) as every 8-bit output does.
Rgba8 to_rgba8(const Rgba& c);
Rgba from_rgba8(Rgba8 c);

constexpr Rgba8 kBlack8 = rgba8(0, 0, 0);
constexpr Rgba8 kWhite8 = rgba8(255, 255, 255);

// How a drawing routine keeps to the scissor rectangle (the two methods the notes contrast).
enum class ClipMode {
  Scissor,   // scan-convert the whole primitive, test every pixel against the rectangle
  Analytic,  // clip the primitive to the rectangle first, then scan-convert only what is inside
};

class Canvas {
 public:
  // Sizes follow Image's limits (1..16384 on each side); anything else is an Error.
  Canvas(int width, int height, Rgba8 background = kBlack8);

  int width() const { return w_; }
  int height() const { return h_; }
  LatticeRect bounds() const { return {0, 0, w_ - 1, h_ - 1}; }

  // Per-pixel clipping rectangle; set_scissor intersects with bounds() (it may become empty).
  const LatticeRect& scissor() const { return scissor_; }
  void set_scissor(const LatticeRect& r) { scissor_ = r.intersect(bounds()); }
  void reset_scissor() { scissor_ = bounds(); }
  bool in_scissor(int x, int y) const { return scissor_.contains(x, y); }

  // Storage is lattice-row-major: row y starts at data() + y·width(), so moving one up in y is
  // +width() in memory (stride()).  Pointers stay valid for the canvas' lifetime.
  Rgba8* data() { return px_.data(); }
  const Rgba8* data() const { return px_.data(); }
  std::ptrdiff_t stride() const { return w_; }
  Rgba8* row(int y) { return px_.data() + static_cast<std::size_t>(y) * static_cast<std::size_t>(w_); }
  const Rgba8* row(int y) const { return px_.data() + static_cast<std::size_t>(y) * static_cast<std::size_t>(w_); }
  Rgba8* pixel_ptr(int x, int y) { return row(y) + x; }

  // Colour at a lattice point inside bounds() (precondition, not checked).
  Rgba8 at(int x, int y) const { return row(y)[x]; }
  // Colour at (x, y), or `outside` when the point is not on the canvas.
  Rgba8 get(int x, int y, Rgba8 outside = 0) const {
    return bounds().contains(x, y) ? at(x, y) : outside;
  }

  // Writes one pixel if it lies in the scissor rectangle.
  void plot(int x, int y, Rgba8 c) {
    if (scissor_.contains(x, y)) row(y)[x] = c;
  }
  // Writes one pixel; (x, y) must be inside bounds().
  void plot_unchecked(int x, int y, Rgba8 c) { row(y)[x] = c; }

  // Fills the lattice points x0..x1 (inclusive) of row y that lie in the scissor rectangle;
  // nothing when x0 > x1.  The primitive of every filling algorithm.
  void fill_span(int y, int x0, int x1, Rgba8 c);
  // Same for a span already inside bounds() (0 ≤ x0, x1 < width(), 0 ≤ y < height()).
  void fill_span_unchecked(int y, int x0, int x1, Rgba8 c);

  void clear(Rgba8 c);
  // Counts the pixels that differ from `background` (tests, statistics).
  std::size_t count_not(Rgba8 background) const;

  // To an Image (row 0 at the top: lattice row y → image row H−1−y) and back.
  Image to_image() const;
  static Canvas from_image(const Image& img);

  bool operator==(const Canvas& o) const { return w_ == o.w_ && h_ == o.h_ && px_ == o.px_; }

 private:
  int w_, h_;
  LatticeRect scissor_;
  std::vector<Rgba8> px_;
};

}  // namespace softgfx
