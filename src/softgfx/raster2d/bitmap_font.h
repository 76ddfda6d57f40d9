// A 5×7 bitmap font for the labels of the teaching pictures (axes, step numbers, legends): one
// glyph per printable ASCII character (32..126), each 7 rows of 5 bits, drawn onto a Canvas with
// every font pixel an s×s block.  Invariants: a glyph occupies 5×7 font pixels and advances 6
// (one column of spacing); characters outside 32..126 are drawn as '?'.
#pragma once

#include <array>
#include <cstdint>
#include <string_view>

#include <softgfx/raster2d/canvas.h>

namespace softgfx {

inline constexpr int kGlyphWidth = 5, kGlyphHeight = 7, kGlyphAdvance = 6;

// The rows of the glyph of `c`, top row first; bit 4 is the leftmost column.
const std::array<std::uint8_t, kGlyphHeight>& glyph_rows(char c);

// Whether font pixel (column, row) of `c` is set (column 0 at the left, row 0 at the top).
inline bool glyph_pixel(char c, int column, int row) {
  return (glyph_rows(c)[static_cast<std::size_t>(row)] >> (kGlyphWidth - 1 - column)) & 1u;
}

// The size of `text` drawn at `scale` (≥ 1) canvas pixels per font pixel: the advance of every
// character but the last, which ends at its glyph (no trailing spacing); 0 × 7s for empty text.
int text_width(std::string_view text, int scale);
inline int text_height(int scale) { return kGlyphHeight * scale; }

// Draws `text` with its box's lower-left canvas pixel at (x, y) (canvas lattice, y up), so the
// box covers x .. x + text_width − 1 and y .. y + 7·scale − 1.  Pixels outside the canvas'
// scissor rectangle are skipped.
void draw_text(Canvas& canvas, int x, int y, std::string_view text, int scale, Rgba8 color);

}  // namespace softgfx
