// The row-streaming reader and the 8-bit row writer: every row is asked for once, in the
// file's order, and read back once (so neither side needs the whole picture in memory), and
// the codes round trip exactly through PNG (RGB and RGBA), PPM and PFM; the whole-image
// readers are the same decoders behind a sink.
#include <softgfx/image/image_io.h>

#include <algorithm>
#include <filesystem>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include <softgfx/util/error.h>
#include <softgfx/util/detail/scratch_dir_test_util.h>

namespace softgfx {
namespace {

// A 5×3 pattern of codes: channel k of pixel (x, j) is (40·x + 70·j + 13·k) mod 256; alpha
// varies only when `alpha`.
unsigned char code(int x, int j, int k, bool alpha) {
  if (k == 3 && !alpha) return 255;
  return static_cast<unsigned char>((40 * x + 70 * j + 13 * k) % 256);
}

TEST(ImageRows, WriterAsksEachRowOnceInOrderAndCodesRoundTrip) {
  for (const char* ext : {"png", "ppm", "pfm"})
    for (bool alpha : {false, true}) {
      if (alpha && std::string(ext) != "png") continue;
      const TestScratchDir dir;
      const std::string path = dir.path(std::string("rows_") + (alpha ? "a." : "o.") + ext);
      std::vector<int> asked;
      WriteOptions opt;
      opt.alpha = alpha;
      write_image_rgba8(
          5, 3,
          [&](int j, unsigned char* out) {
            asked.push_back(j);
            for (int x = 0; x < 5; ++x)
              for (int k = 0; k < 4; ++k) out[4 * x + k] = code(x, j, k, alpha);
          },
          path, opt);
      // PNG and PPM store the top row first, PFM the bottom row first.
      const bool bottom_first = std::string(ext) == "pfm";
      EXPECT_EQ(asked, bottom_first ? (std::vector<int>{2, 1, 0}) : (std::vector<int>{0, 1, 2})) << path;

      std::vector<int> got;
      int w = 0, h = 0;
      read_image_rows(path, {[&](int ww, int hh) {
                               w = ww;
                               h = hh;
                             },
                             [&](int j, const Rgba* px) {
                               got.push_back(j);
                               for (int x = 0; x < 5; ++x) {
                                 EXPECT_EQ(to_8bit(px[x].r), code(x, j, 0, alpha)) << path << " " << x << "," << j;
                                 EXPECT_EQ(to_8bit(px[x].g), code(x, j, 1, alpha)) << path;
                                 EXPECT_EQ(to_8bit(px[x].b), code(x, j, 2, alpha)) << path;
                                 EXPECT_EQ(to_8bit(px[x].a), code(x, j, 3, alpha)) << path;
                               }
                             }});
      EXPECT_EQ(w, 5);
      EXPECT_EQ(h, 3);
      std::sort(got.begin(), got.end());  // a PFM stores its rows bottom first
      EXPECT_EQ(got, (std::vector<int>{0, 1, 2})) << path;
      // The whole-image reader agrees.
      const Image img = read_image(path);
      EXPECT_EQ(to_8bit(img.at(4, 2).r), code(4, 2, 0, alpha)) << path;
    }
}

TEST(ImageRows, ErrorsAsForWholeImages) {
  const TestScratchDir dir;
  auto none = [](int, unsigned char*) {};
  EXPECT_THROW(write_image_rgba8(0, 3, none, dir.path("zero.png")), Error);
  EXPECT_THROW(write_image_rgba8(16385, 1, none, dir.path("wide.png")), Error);
  try {
    write_image_rgba8(2, 2, none, "/nonexistent/dir/x.png");
    ADD_FAILURE();
  } catch (const Error& e) {
    EXPECT_EQ(e.exit_status(), 1);
  }
  // A failing row source leaves no file behind.
  const std::string path = dir.path("thrown.png");
  EXPECT_THROW(write_image_rgba8(
                   2, 2, [](int j, unsigned char*) { if (j == 1) fail("no row 1"); }, path),
               Error);
  EXPECT_FALSE(std::filesystem::exists(path));
}

TEST(ImageRows, LargePngsWrittenWithTheFastSettingsRoundTripExactly) {
  // Beyond 4 Mpx the writer uses one filter and zlib's fastest level: a different file, the
  // same pixels.
  const int w = 2049, h = 2049;  // 4 198 401 pixels
  auto px = [](int x, int j, int k) { return static_cast<unsigned char>((x * 7 + j * 3 + k * 85 + (x * j) % 13) % 256); };
  const TestScratchDir dir;
  const std::string path = dir.path("large.png");
  WriteOptions opt;
  opt.alpha = true;
  write_image_rgba8(
      w, h,
      [&](int j, unsigned char* out) {
        for (int x = 0; x < w; ++x)
          for (int k = 0; k < 4; ++k) out[4 * x + k] = px(x, j, k);
      },
      path, opt);
  std::size_t wrong = 0, rows = 0;
  read_image_rows(path, {[&](int ww, int hh) {
                           EXPECT_EQ(ww, w);
                           EXPECT_EQ(hh, h);
                         },
                         [&](int j, const Rgba* p) {
                           ++rows;
                           for (int x = 0; x < w; ++x)
                             wrong += to_8bit(p[x].r) != px(x, j, 0) || to_8bit(p[x].g) != px(x, j, 1) ||
                                      to_8bit(p[x].b) != px(x, j, 2) || to_8bit(p[x].a) != px(x, j, 3);
                         }});
  EXPECT_EQ(rows, static_cast<std::size_t>(h));
  EXPECT_EQ(wrong, 0u);
  std::filesystem::remove(path);
}

}  // namespace
}  // namespace softgfx
