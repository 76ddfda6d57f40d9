#include <softgfx/raster2d/bitmap_font.h>

#include <set>

#include <gtest/gtest.h>

namespace softgfx {
namespace {

TEST(BitmapFont, EveryPrintableCharacterHasItsOwnGlyph) {
  std::set<std::array<std::uint8_t, kGlyphHeight>> seen;
  for (int c = 32; c <= 126; ++c) {
    const auto& g = glyph_rows(static_cast<char>(c));
    int bits = 0;
    for (std::uint8_t row : g) {
      EXPECT_EQ(row & ~0x1Fu, 0u) << "glyph " << c << " is wider than 5 columns";
      for (int b = 0; b < 5; ++b) bits += (row >> b) & 1;
    }
    EXPECT_EQ(bits == 0, c == ' ') << "only the space is blank: " << static_cast<char>(c);
    EXPECT_TRUE(seen.insert(g).second) << "glyph of '" << static_cast<char>(c) << "' repeats another";
  }
  EXPECT_EQ(glyph_rows('\n'), glyph_rows('?'));
  EXPECT_EQ(glyph_rows(static_cast<char>(200)), glyph_rows('?'));
}

TEST(BitmapFont, TextIsDrawnWhereItsBoxIs) {
  EXPECT_EQ(text_width("", 1), 0);
  EXPECT_EQ(text_width("a", 1), 5);
  EXPECT_EQ(text_width("ab", 1), 11);  // 6 advance + 5
  EXPECT_EQ(text_width("ab", 3), 33);
  EXPECT_EQ(text_height(2), 14);
  Canvas c(30, 20, kBlack8);
  draw_text(c, 2, 3, "L", 1, kWhite8);
  // 'L' is the left column (rows 0..6) and the bottom row: lattice x = 2, y = 3..9 and y = 3, x = 2..6.
  int lit = 0;
  for (int y = 0; y < 20; ++y)
    for (int x = 0; x < 30; ++x) {
      const bool on = (x == 2 && y >= 3 && y <= 9) || (y == 3 && x >= 2 && x <= 6);
      EXPECT_EQ(c.at(x, y) == kWhite8, on) << x << "," << y;
      lit += c.at(x, y) == kWhite8;
    }
  EXPECT_EQ(lit, 11);
  // At scale 2 every font pixel is a 2×2 block: 11 font pixels, 44 canvas pixels, all inside
  // x 0..9, y 0..13.
  Canvas d(30, 20, kBlack8);
  draw_text(d, 0, 0, "L", 2, kWhite8);
  EXPECT_EQ(d.count_not(kBlack8), 44u);
  EXPECT_EQ(d.at(0, 13), kWhite8);
  EXPECT_EQ(d.at(9, 0), kWhite8);
  EXPECT_EQ(d.at(10, 0), kBlack8);
  // Text running off the canvas is clipped, not an error.
  draw_text(d, 25, 15, "WWW", 3, kWhite8);
  draw_text(d, -40, -40, "x", 1, kWhite8);
}

}  // namespace
}  // namespace softgfx
