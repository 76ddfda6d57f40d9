// render_svg queues opaque 1-pixel lines and draws them in bands: against a second method that
// draws the same display list one item at a time, per pixel, on the y-down lattice (lines walked
// whole and scissored pixel by pixel, rectangles as spans of the pixel centres they cover) and
// mirrors the rows after; and a translucent line that must blend over a queued opaque one.
#include <softgfx/raster2d/svg.h>

#include <gtest/gtest.h>

#include <cstdint>
#include <cstdio>
#include <random>
#include <string>

#include <softgfx/raster2d/line_batch.h>
#include <softgfx/raster2d/lines.h>

namespace softgfx {
namespace {

std::string batch_hex(Rgba8 c) {
  char s[8];
  std::snprintf(s, sizeof s, "#%02x%02x%02x", red8(c), green8(c), blue8(c));
  return s;
}

TEST(SvgLineBatch, QueuedLinesKeepTheirOrderWithFillsBetween) {
  // A 300 × 200 canvas has bands of LineBatch::band_rows(300) = 218 rows: a taller one, 300 × 500,
  // makes three bands.  Lines from pixel centre to pixel centre (x + ½, y + ½ in SVG units are
  // lattice points (x, y) on the y-down lattice), many off the canvas, some of zero length (no
  // cap: nothing drawn); every fifth item a rectangle of whole units (pixel centres i + ½ inside
  // [x, x + w] are i = x .. x + w − 1).
  const int w = 300, h = 500;
  ASSERT_LT(LineBatch::band_rows(w), h / 2);
  std::mt19937 rng(77);
  std::uniform_int_distribution<int> cx(-40, w + 40), cy(-40, h + 40), size(1, 60);
  std::string body;
  Canvas ref(w, h, kWhite8);  // y-down rows
  for (int i = 0; i < 600; ++i) {
    const Rgba8 c = rgba8(static_cast<std::uint8_t>(i), static_cast<std::uint8_t>(i >> 8), 99);
    if (i % 5 == 4) {
      const int x = cx(rng), y = cy(rng), rw = size(rng), rh = size(rng);
      body += "<rect x='" + std::to_string(x) + "' y='" + std::to_string(y) + "' width='" + std::to_string(rw) +
              "' height='" + std::to_string(rh) + "' fill='" + batch_hex(c) + "'/>\n";
      for (int j = y; j < y + rh; ++j) ref.fill_span(j, x, x + rw - 1, c);
      continue;
    }
    const Pixel p0{cx(rng), cy(rng)};
    const Pixel p1 = i % 37 == 0 ? p0 : Pixel{cx(rng), cy(rng)};
    auto centre = [](std::int64_t v) { return std::to_string(static_cast<double>(v) + 0.5); };  // "-4.500000"
    body += "<line x1='" + centre(p0.x) + "' y1='" + centre(p0.y) + "' x2='" + centre(p1.x) + "' y2='" + centre(p1.y) +
            "' stroke='" + batch_hex(c) + "'/>\n";
    if (!(p0 == p1)) draw_bresenham_line(ref, p0, p1, c, ClipMode::Scissor);
  }
  SvgRenderOptions o;
  o.background = kWhite8;
  const std::string svg = "<svg xmlns='http://www.w3.org/2000/svg' width='" + std::to_string(w) + "' height='" +
                          std::to_string(h) + "'>\n" + body + "</svg>";
  const Canvas got = render_svg(parse_svg(svg, "batch.svg"), o);
  for (int j = 0; j < h; ++j)
    for (int x = 0; x < w; ++x) ASSERT_EQ(got.at(x, h - 1 - j), ref.at(x, j)) << "pixel " << x << ", row " << j;
}

TEST(SvgLineBatch, TranslucentLineBlendsOverTheQueuedOpaqueOne) {
  // Straight-alpha source-over of black at alpha ½ on an opaque pixel: each channel
  // round(½·d) = round(127.5) = 128 for d = 255, 0 for d = 0.
  SvgRenderOptions o;
  o.background = rgba8(255, 0, 0);
  const Canvas c = render_svg(
      parse_svg("<svg xmlns='http://www.w3.org/2000/svg' width='64' height='48'>"
                "<line x1='0.5' y1='10.5' x2='63.5' y2='10.5' stroke='white'/>"
                "<line x1='20.5' y1='0.5' x2='20.5' y2='47.5' stroke='black' stroke-opacity='0.5'/></svg>",
                "blend.svg"),
      o);
  EXPECT_EQ(c.at(20, 48 - 1 - 10), rgba8(128, 128, 128));  // over the white line
  EXPECT_EQ(c.at(20, 48 - 1 - 30), rgba8(128, 0, 0));      // over the red background
  EXPECT_EQ(c.at(40, 48 - 1 - 10), kWhite8);
}

}  // namespace
}  // namespace softgfx
