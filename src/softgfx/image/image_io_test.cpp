// Tests of PNG/PPM/PFM reading and writing: round trips, hand-built files (the PNG builder
// below writes stored deflate blocks with its own CRC-32 and Adler-32, so the decoder is checked
// against bytes libpng's writer did not produce), quantisation, size limits, atomic writes,
// and fuzzing (truncated, mutated and random files always give an Error, never a crash).
#include <softgfx/image/image_io.h>

#include <sys/resource.h>

#include <algorithm>
#include <cmath>
#include <csignal>
#include <cstdint>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <limits>
#include <random>
#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <unistd.h>

#include <softgfx/util/atomic_file.h>
#include <softgfx/util/error.h>
#include <softgfx/util/detail/scratch_dir_test_util.h>

namespace softgfx {
namespace {

// ---- helpers ---------------------------------------------------------------------------------


using ScratchDir = TestScratchDir;  // a fresh directory, removed with its contents when it goes

void write_bytes(const std::string& path, const std::string& bytes) {
  std::ofstream f(path, std::ios::binary | std::ios::trunc);
  f.write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
}

std::string read_bytes(const std::string& path) {
  std::ifstream f(path, std::ios::binary);
  std::string s;
  char buf[4096];
  while (f.read(buf, sizeof buf) || f.gcount() > 0) s.append(buf, static_cast<std::size_t>(f.gcount()));
  return s;
}

std::uint32_t crc32(const std::string& data) {
  std::uint32_t c = 0xffffffffu;
  for (unsigned char b : data) {
    c ^= b;
    for (int k = 0; k < 8; ++k) c = (c >> 1) ^ (0xedb88320u & (0u - (c & 1u)));
  }
  return c ^ 0xffffffffu;
}

std::string be32(std::uint32_t v) {
  return {static_cast<char>(v >> 24), static_cast<char>(v >> 16), static_cast<char>(v >> 8), static_cast<char>(v)};
}

// One PNG chunk: length, type, data, CRC over type and data.
std::string png_chunk(const std::string& type, const std::string& data) {
  return be32(static_cast<std::uint32_t>(data.size())) + type + data + be32(crc32(type + data));
}

// A zlib stream of stored (uncompressed) deflate blocks.
std::string zlib_stored(const std::string& raw) {
  std::string z = "\x78\x01";
  std::size_t pos = 0;
  do {
    const std::size_t n = std::min<std::size_t>(65535, raw.size() - pos);
    const bool last = pos + n == raw.size();
    z += static_cast<char>(last ? 1 : 0);
    z += static_cast<char>(n & 0xff);
    z += static_cast<char>(n >> 8);
    z += static_cast<char>(~n & 0xff);
    z += static_cast<char>((~n >> 8) & 0xff);
    z += raw.substr(pos, n);
    pos += n;
  } while (pos < raw.size());
  std::uint32_t a = 1, b = 0;  // Adler-32
  for (unsigned char ch : raw) {
    a = (a + ch) % 65521;
    b = (b + a) % 65521;
  }
  return z + be32(b << 16 | a);
}

// A complete PNG: IHDR from the arguments, optional extra chunks (PLTE, tRNS) before the data,
// and `scanlines` (each row's filter byte followed by its samples) as one IDAT.
std::string build_png(std::uint32_t w, std::uint32_t h, int depth, int color_type, const std::string& scanlines,
                             const std::string& extra_chunks = "", int interlace = 0) {
  std::string ihdr = be32(w) + be32(h);
  ihdr += static_cast<char>(depth);
  ihdr += static_cast<char>(color_type);
  ihdr += '\0';  // compression
  ihdr += '\0';  // filter
  ihdr += static_cast<char>(interlace);
  return std::string("\x89PNG\r\n\x1a\n", 8) + png_chunk("IHDR", ihdr) + extra_chunks +
         png_chunk("IDAT", zlib_stored(scanlines)) + png_chunk("IEND", "");
}

// Recomputes every chunk's CRC (after a mutation), so that fuzzing reaches past the CRC check.
void fix_png_crcs(std::string& png) {
  std::size_t pos = 8;
  while (pos + 12 <= png.size()) {
    const auto len = static_cast<std::uint32_t>(static_cast<unsigned char>(png[pos])) << 24 |
                     static_cast<std::uint32_t>(static_cast<unsigned char>(png[pos + 1])) << 16 |
                     static_cast<std::uint32_t>(static_cast<unsigned char>(png[pos + 2])) << 8 |
                     static_cast<std::uint32_t>(static_cast<unsigned char>(png[pos + 3]));
    if (len > png.size() - pos - 12) return;
    const std::string crc = be32(crc32(png.substr(pos + 4, 4 + len)));
    png.replace(pos + 8 + len, 4, crc);
    pos += 12 + len;
  }
}


std::string le32f(float v) {
  std::uint32_t u;
  std::memcpy(&u, &v, 4);
  return {static_cast<char>(u), static_cast<char>(u >> 8), static_cast<char>(u >> 16), static_cast<char>(u >> 24)};
}
std::string be32f(float v) {
  std::uint32_t u;
  std::memcpy(&u, &v, 4);
  return be32(u);
}

// Runs `fn`, expecting an Error with the given exit status whose message contains `needle`.
template <typename Fn>
void expect_error(Fn fn, int status, const std::string& needle) {
  try {
    fn();
    ADD_FAILURE() << "no Error; expected one mentioning '" << needle << "'";
  } catch (const Error& e) {
    EXPECT_EQ(e.exit_status(), status) << e.what();
    EXPECT_NE(std::string(e.what()).find(needle), std::string::npos) << e.what();
  }
}

// A test image whose channels are exact multiples of 1/255 (so 8-bit round trips are exact).
Image pattern_image(int w, int h) {
  Image img(w, h);
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x)
      img.at(x, y) = {static_cast<float>((x * 37 + y * 11) % 256) / 255.0f, static_cast<float>((x * 5 + y * 91) % 256) / 255.0f,
                      static_cast<float>((x * y + 3) % 256) / 255.0f, static_cast<float>((x + 2 * y) % 256) / 255.0f};
  return img;
}

int code8(float v) { return static_cast<int>(std::lround(v * 255.0f)); }

// ---- round trips -----------------------------------------------------------------------------

TEST(ImageIo, PngRoundTripRgbAndRgba) {
  ScratchDir dir;
  const Image img = pattern_image(37, 23);
  write_png(img, dir.path("rgb.png"));
  WriteOptions alpha;
  alpha.alpha = true;
  write_png(img, dir.path("rgba.png"), alpha);
  const Image rgb = read_image(dir.path("rgb.png"));
  const Image rgba = read_png(dir.path("rgba.png"));
  ASSERT_EQ(rgb.width(), 37);
  ASSERT_EQ(rgb.height(), 23);
  for (int y = 0; y < 23; ++y)
    for (int x = 0; x < 37; ++x) {
      const Rgba p = img.at(x, y), a = rgb.at(x, y), b = rgba.at(x, y);
      EXPECT_EQ(code8(a.r), code8(p.r)) << "pixel " << x << "," << y;
      EXPECT_EQ(code8(a.g), code8(p.g)) << "pixel " << x << "," << y;
      EXPECT_EQ(code8(a.b), code8(p.b)) << "pixel " << x << "," << y;
      EXPECT_EQ(a.a, 1.0f) << "RGB file reads opaque, pixel " << x << "," << y;
      EXPECT_EQ(code8(b.r), code8(p.r)) << "pixel " << x << "," << y;
      EXPECT_EQ(code8(b.a), code8(p.a)) << "alpha, pixel " << x << "," << y;
    }
}

TEST(ImageIo, PpmRoundTrip) {
  ScratchDir dir;
  const Image img = pattern_image(19, 31);
  write_image(img, dir.path("a.ppm"));
  const Image back = read_image(dir.path("a.ppm"));
  ASSERT_EQ(back.width(), 19);
  ASSERT_EQ(back.height(), 31);
  for (int y = 0; y < 31; ++y)
    for (int x = 0; x < 19; ++x) {
      EXPECT_EQ(code8(back.at(x, y).r), code8(img.at(x, y).r)) << "pixel " << x << "," << y;
      EXPECT_EQ(code8(back.at(x, y).g), code8(img.at(x, y).g)) << "pixel " << x << "," << y;
      EXPECT_EQ(code8(back.at(x, y).b), code8(img.at(x, y).b)) << "pixel " << x << "," << y;
    }
  // The header is the plain one: "P6\n19 31\n255\n" and then 19·31·3 bytes.
  const std::string bytes = read_bytes(dir.path("a.ppm"));
  EXPECT_EQ(bytes.substr(0, 13), "P6\n19 31\n255\n");
  EXPECT_EQ(bytes.size(), 13u + 19 * 31 * 3);
}

TEST(ImageIo, PfmRoundTripIsExact) {
  ScratchDir dir;
  Image img(5, 4);
  std::mt19937 rng(5);
  std::uniform_real_distribution<float> u(-1000, 1000);
  for (auto& p : img.pixels()) p = {u(rng), u(rng), u(rng), 1};
  img.at(1, 2).r = std::numeric_limits<float>::infinity();  // depth buffers store inf
  img.at(3, 0).g = -0.0f;
  img.at(4, 3).b = 1e-40f;  // subnormal
  write_image(img, dir.path("a.pfm"));
  const Image back = read_image(dir.path("a.pfm"));
  ASSERT_EQ(back.width(), 5);
  ASSERT_EQ(back.height(), 4);
  for (int y = 0; y < 4; ++y)
    for (int x = 0; x < 5; ++x) {
      EXPECT_EQ(std::memcmp(&back.at(x, y), &img.at(x, y), 3 * sizeof(float)), 0) << "pixel " << x << "," << y;
      EXPECT_EQ(back.at(x, y).a, 1.0f);
    }
}

TEST(ImageIo, PfmGrayRoundTrip) {
  ScratchDir dir;
  std::vector<float> depth = {1, 2, 3, 4, 5, std::numeric_limits<float>::infinity()};
  write_pfm_gray(depth, 3, 2, dir.path("d.pfm"));
  int w = 0, h = 0;
  EXPECT_EQ(read_pfm_gray(dir.path("d.pfm"), w, h), depth);
  EXPECT_EQ(w, 3);
  EXPECT_EQ(h, 2);
  const Image img = read_pfm(dir.path("d.pfm"));  // one channel reads into r = g = b
  EXPECT_EQ(img.at(2, 0), (Rgba{3, 3, 3, 1}));
  EXPECT_EQ(img.at(0, 1), (Rgba{4, 4, 4, 1}));
  expect_error([&] { write_pfm_gray(depth, 4, 2, dir.path("e.pfm")); }, 2, "6 values for a 4x2 image");
  write_pfm(img, dir.path("c.pfm"));
  expect_error([&] { read_pfm_gray(dir.path("c.pfm"), w, h); }, 2, "three-channel");
}

// ---- PFM row order against hand-built bytes --------------------------------------------------

TEST(ImageIo, PfmStoresRowsBottomToTop) {
  ScratchDir dir;
  // A 2×2 image, row 0 at the top: top = (1,2,3) (4,5,6), bottom = (7,8,9) (10,11,12).
  Image img(2, 2);
  img.at(0, 0) = {1, 2, 3, 1};
  img.at(1, 0) = {4, 5, 6, 1};
  img.at(0, 1) = {7, 8, 9, 1};
  img.at(1, 1) = {10, 11, 12, 1};
  write_pfm(img, dir.path("a.pfm"));
  // The file: header, then the bottom row first, little-endian because the scale is negative.
  std::string want = "PF\n2 2\n-1.0\n";
  for (float v : {7, 8, 9, 10, 11, 12, 1, 2, 3, 4, 5, 6}) want += le32f(v);
  EXPECT_EQ(read_bytes(dir.path("a.pfm")), want);

  // Reading a hand-built big-endian file (positive scale): the first stored row is the bottom.
  std::string be = "PF\n2 2\n1.0\n";
  for (float v : {7, 8, 9, 10, 11, 12, 1, 2, 3, 4, 5, 6}) be += be32f(v);
  write_bytes(dir.path("be.pfm"), be);
  const Image back = read_pfm(dir.path("be.pfm"));
  EXPECT_EQ(back.at(0, 0), img.at(0, 0));
  EXPECT_EQ(back.at(1, 0), img.at(1, 0));
  EXPECT_EQ(back.at(0, 1), img.at(0, 1));
  EXPECT_EQ(back.at(1, 1), img.at(1, 1));

  // One channel, 1×3, scale −2.5 (only the sign matters): stored 30, 20, 10 → rows 10, 20, 30.
  std::string gray = "Pf\n1 3\n-2.5\n" + le32f(30) + le32f(20) + le32f(10);
  write_bytes(dir.path("g.pfm"), gray);
  int w = 0, h = 0;
  EXPECT_EQ(read_pfm_gray(dir.path("g.pfm"), w, h), (std::vector<float>{10, 20, 30}));
}

// ---- 8-bit quantisation ----------------------------------------------------------------------

TEST(ImageIo, EightBitOutputsStoreRound255TimesClampedValue) {
  ScratchDir dir;
  // round(255·clamp(v)) halves up: −1 → 0; 0.0019 → 0.4845 → 0; 0.002 → 0.51 → 1;
  // 0.25 → 63.75 → 64; 0.5 → 127.5 → 128; 0.75 → 191.25 → 191; 1/3 → 85; 1 → 255; 2 → 255;
  // NaN → 0.
  const float in[] = {-1, 0.0019f, 0.002f, 0.25f, 0.5f, 0.75f, 1.0f / 3.0f, 1, 2, std::nanf("")};
  const int want[] = {0, 0, 1, 64, 128, 191, 85, 255, 255, 0};
  const int n = 10;
  Image img(n, 1);
  for (int x = 0; x < n; ++x) img.at(x, 0) = {in[x], in[x], in[x], 1};
  write_ppm(img, dir.path("q.ppm"));
  write_png(img, dir.path("q.png"));
  const std::string ppm = read_bytes(dir.path("q.ppm"));
  const std::string header = "P6\n10 1\n255\n";
  ASSERT_EQ(ppm.size(), header.size() + 3 * n);
  const Image png = read_png(dir.path("q.png"));
  for (int x = 0; x < n; ++x) {
    EXPECT_EQ(static_cast<unsigned char>(ppm[header.size() + 3 * x]), want[x]) << "PPM value " << in[x];
    EXPECT_EQ(code8(png.at(x, 0).r), want[x]) << "PNG value " << in[x];
  }
}

TEST(ImageIo, SrgbEncodingOnRequest) {
  ScratchDir dir;
  // sRGB: 12.92·v below 0.0031308, else 1.055·v^(1/2.4) − 0.055, then round(255·e):
  // 0.5 → 0.735357 → 187.516 → 188; 0.18 → 0.461356 → 117.646 → 118; 0.002 → 0.02584 → 6.589 → 7.
  const float in[] = {0, 0.002f, 0.18f, 0.5f, 1};
  const int want[] = {0, 7, 118, 188, 255};
  Image img(5, 1);
  for (int x = 0; x < 5; ++x) img.at(x, 0) = {in[x], in[x], in[x], 0.5f};
  WriteOptions o;
  o.srgb = true;
  o.alpha = true;
  write_png(img, dir.path("s.png"), o);
  write_ppm(img, dir.path("s.ppm"), o);
  write_png(img, dir.path("linear.png"));
  const Image png = read_png(dir.path("s.png"));
  const std::string ppm = read_bytes(dir.path("s.ppm"));
  for (int x = 0; x < 5; ++x) {
    EXPECT_EQ(code8(png.at(x, 0).g), want[x]) << "value " << in[x];
    EXPECT_EQ(code8(png.at(x, 0).a), 128) << "alpha is not encoded";
    EXPECT_EQ(static_cast<unsigned char>(ppm[11 + 3 * x]), want[x]) << "value " << in[x];
  }
  // The encoded file says so; the linear one carries no colour chunk at all.
  EXPECT_NE(read_bytes(dir.path("s.png")).find("sRGB"), std::string::npos);
  const std::string linear = read_bytes(dir.path("linear.png"));
  EXPECT_EQ(linear.find("sRGB"), std::string::npos);
  EXPECT_EQ(linear.find("gAMA"), std::string::npos);
  EXPECT_NEAR(srgb_decode(srgb_encode(0.3f)), 0.3f, 1e-6f);
}

// ---- hand-built PNGs of every colour type ----------------------------------------------------

TEST(ImageIo, PngGrayPaletteSixteenBitAndInterlaced) {
  ScratchDir dir;
  auto read_built = [&](const std::string& bytes) {
    write_bytes(dir.path("h.png"), bytes);
    return read_png(dir.path("h.png"));
  };
  // Gray 8-bit, 2×1: 0 and 51 → r = g = b = 0 and 0.2.
  Image g = read_built(build_png(2, 1, 8, 0, std::string("\0\0\x33", 3)));
  EXPECT_EQ(g.at(1, 0), (Rgba{0.2f, 0.2f, 0.2f, 1}));
  // Gray 1-bit, 8×1, bits 10100000: pixels 0 and 2 white.
  g = read_built(build_png(8, 1, 1, 0, std::string("\0\xa0", 2)));
  for (int x = 0; x < 8; ++x) EXPECT_EQ(g.at(x, 0).r, x == 0 || x == 2 ? 1.0f : 0.0f) << "pixel " << x;
  // Gray + alpha, 1×1: gray 255, alpha 0.
  g = read_built(build_png(1, 1, 8, 4, std::string("\0\xff\0", 3)));
  EXPECT_EQ(g.at(0, 0), (Rgba{1, 1, 1, 0}));
  // Palette, 2×1, entries red and blue, red half transparent (tRNS 0x80 for entry 0).
  const std::string plte = png_chunk("PLTE", std::string("\xff\0\0\0\0\xff", 6)) + png_chunk("tRNS", "\x80");
  g = read_built(build_png(2, 1, 8, 3, std::string("\0\0\1", 3), plte));
  EXPECT_EQ(g.at(0, 0), (Rgba{1, 0, 0, 128 / 255.0f}));
  EXPECT_EQ(g.at(1, 0), (Rgba{0, 0, 1, 1}));
  // RGB 16-bit, 1×1: 0xffff, 0x8000, 0x0001 → 1, 32768/65535, 1/65535 (no truncation to 8 bits).
  g = read_built(build_png(1, 1, 16, 2, std::string("\0\xff\xff\x80\x00\x00\x01", 7)));
  EXPECT_FLOAT_EQ(g.at(0, 0).r, 1.0f);
  EXPECT_FLOAT_EQ(g.at(0, 0).g, 32768.0f / 65535.0f);
  EXPECT_FLOAT_EQ(g.at(0, 0).b, 1.0f / 65535.0f);
  // RGBA 8-bit with the Sub filter (type 1): stored deltas 10,20,30,40 then 5,5,5,5 → 15,25,35,45.
  g = read_built(build_png(2, 1, 8, 6, std::string("\1\x0a\x14\x1e\x28\x05\x05\x05\x05", 9)));
  EXPECT_EQ(code8(g.at(1, 0).r), 15);
  EXPECT_EQ(code8(g.at(1, 0).a), 45);
  // Adam7-interlaced gray 2×2: pass 1 holds (0,0), pass 6 (1,0), pass 7 row 1; the other passes
  // are empty.  Values 10, 20 / 30, 40.
  g = read_built(build_png(2, 2, 8, 0, std::string("\0\x0a\0\x14\0\x1e\x28", 7), "", 1));
  EXPECT_EQ(code8(g.at(0, 0).r), 10);
  EXPECT_EQ(code8(g.at(1, 0).r), 20);
  EXPECT_EQ(code8(g.at(0, 1).r), 30);
  EXPECT_EQ(code8(g.at(1, 1).r), 40);
}

// ---- PPM variants ----------------------------------------------------------------------------

TEST(ImageIo, PpmAsciiSixteenBitAndGraymaps) {
  ScratchDir dir;
  auto read_text = [&](const std::string& bytes) {
    write_bytes(dir.path("t.ppm"), bytes);
    return read_image(dir.path("t.ppm"));
  };
  // P3 with comments and maxval 15: 15 → 1, 5 → 1/3, 0 → 0.
  Image a = read_text("P3\n# a comment\n2 1 # another\n15\n15 5 0\n  0 15 5\n");
  EXPECT_EQ(a.at(0, 0), (Rgba{1, 5 / 15.0f, 0, 1}));
  EXPECT_EQ(a.at(1, 0), (Rgba{0, 1, 5 / 15.0f, 1}));
  // P6 with two bytes per sample (maxval ≥ 256), big-endian: 0x0100 = 256 of 65535.
  a = read_text(std::string("P6 1 1 65535\n\x01\x00\xff\xff\x00\x00", 19));
  EXPECT_FLOAT_EQ(a.at(0, 0).r, 256 / 65535.0f);
  EXPECT_FLOAT_EQ(a.at(0, 0).g, 1.0f);
  // P5 and P2 graymaps read into r = g = b.
  a = read_text(std::string("P5\n2 1\n255\n\x33\xff", 13));
  EXPECT_EQ(a.at(0, 0), (Rgba{0.2f, 0.2f, 0.2f, 1}));
  a = read_text("P2 1 1 10 5");
  EXPECT_EQ(a.at(0, 0), (Rgba{0.5f, 0.5f, 0.5f, 1}));
}

// ---- malformed files, limits and I/O errors --------------------------------------------------

TEST(ImageIo, MalformedFilesAreBadInputNamingTheFile) {
  ScratchDir dir;
  struct Case {
    const char* name;
    std::string bytes;
    const char* needle;
  } cases[] = {
      {"a.ppm", "P6\n2 2\n255\n\x01\x02", "truncated"},
      {"b.ppm", "P3 1 1 255 1 2", "truncated"},
      {"c.ppm", "P3 1 1 255 1 2 300", "exceeds maxval 255"},
      {"d.ppm", "P6 x 1 255\n", "width 'x'"},
      {"e.ppm", "P6 1 1 0\n", "maxval 0"},
      {"f.ppm", "P6 1 1 70000\n", "maxval 70000"},
      {"g.ppm", "P6 1", "height is missing"},
      {"h.ppm", "P7 1 1 255\n", "not a PNG, PPM or PFM"},
      {"i.ppm", "P6 16385 1 255\n", "out of range"},
      {"j.ppm", "P6 0 5 255\n", "out of range"},
      {"k.ppm", "P6 16000 16000 255\n\x01\x02\x03", "truncated"},
      {"l.ppm", "P3 16000 16000 255\n1 2 3", "truncated"},
      {"m.ppm", "P6 1 1 255x", "maxval '255x'"},
      {"n.ppm", "P3 1 1 255 1 -2 3", "sample '-2'"},
      {"a.pfm", "PF\n1 1\n-1.0\n\x01\x02", "truncated"},
      {"b.pfm", "PF\n1 1\n0\n", "scale '0'"},
      {"c.pfm", "PF\n1 1\nnan\n", "scale 'nan'"},
      {"d.pfm", "PF\n99999 1\n-1\n", "out of range"},
      {"e.pfm", "PF\n16384 16384\n-1\n", "truncated"},
      {"f.pfm", "PX\n1 1\n-1\n", "not a PNG, PPM or PFM"},
      {"a.png", "\x89PNG\r\n\x1a\n", "truncated"},
      {"b.png", "\x89PNX\r\n\x1a\nxxxxxxxx", "not a PNG"},
      {"c.png", build_png(20000, 1, 8, 0, std::string(20001, '\0')), "out of range"},
      {"d.png", build_png(16000, 16000, 8, 2, std::string(100, '\0')), "truncated"},
      // The largest size PNG allows: rejected before libpng sizes its row buffers from it.
      {"d2.png", build_png(0x7fffffff, 0x7fffffff, 16, 6, std::string(100, '\0')), "out of range"},
      {"d3.png", build_png(16384, 16384, 1, 0, std::string(100, '\0')), "truncated"},
      {"e.png", build_png(2, 1, 8, 0, std::string("\0\0", 2)), "PNG"},             // too little data
      {"f.png", build_png(1, 1, 8, 0, std::string("\x07\0", 2)), "PNG"},           // bad filter type
      {"g.png", build_png(1, 1, 7, 0, std::string("\0\0", 2)), "PNG"},             // bad bit depth
      {"h.txt", "hello", "not a PNG, PPM or PFM"},
  };
  for (const auto& c : cases) {
    const std::string path = dir.path(c.name);
    write_bytes(path, c.bytes);
    expect_error([&] { read_image(path); }, 2, c.needle);
    expect_error([&] { read_image(path); }, 2, path);
  }
  // Corrupt a CRC: reported as malformed, naming the file.
  std::string png = build_png(1, 1, 8, 0, std::string("\0\x10", 2));
  png[29] = static_cast<char>(png[29] ^ 1);  // inside IHDR's CRC
  write_bytes(dir.path("crc.png"), png);
  expect_error([&] { read_png(dir.path("crc.png")); }, 2, "malformed PNG");
}

// An ancillary chunk whose header declares 1.9 GB, in a file of a hundred bytes: libpng allocates
// (and clears) a chunk at its declared length before reading it, so the reader must cap those
// allocations.  The read runs in a child process that reports its peak resident memory.
TEST(ImageIo, HugeDeclaredAncillaryChunksAreNotAllocated) {
  ScratchDir dir;
  const std::string head = std::string("\x89PNG\r\n\x1a\n", 8) +
                           png_chunk("IHDR", be32(1) + be32(1) + std::string("\x08\x00\x00\x00\x00", 5));
  for (const char* type : {"iTXt", "sPLT", "zTXt", "iCCP", "abCd"}) {
    const std::string path = dir.path(std::string(type) + ".png");
    write_bytes(path, head + be32(0x71717171u) + type + std::string(16, 'q'));
    EXPECT_EXIT(
        {
          try {
            read_image(path);
          } catch (const Error&) {
          }
          rusage use{};
          getrusage(RUSAGE_SELF, &use);
          std::_Exit(use.ru_maxrss < 256 * 1024 ? 0 : 1);  // kilobytes
        },
        ::testing::ExitedWithCode(0), "")
        << type;
    expect_error([&] { read_image(path); }, 2, path);
  }
}

TEST(ImageIo, MissingAndUnwritableFilesAreIoErrors) {
  ScratchDir dir;
  expect_error([&] { read_image(dir.path("missing.png")); }, 1, "missing.png");
  expect_error([&] { read_ppm(dir.path("missing.ppm")); }, 1, "No such file");
  expect_error([&] { read_pfm(dir.dir().string()); }, 1, "directory");
  const Image img(2, 2);
  const std::string nowhere = dir.path("no/such/dir/out.png");
  expect_error([&] { write_image(img, nowhere); }, 1, nowhere);
  expect_error([&] { write_image(img, dir.path("no/out.ppm")); }, 1, "cannot write");
  expect_error([&] { write_image(img, dir.path("no/out.pfm")); }, 1, "cannot write");
  EXPECT_TRUE(dir.files().empty());  // nothing left behind, not even the "no" directory
  expect_error([&] { write_image(img, dir.path("out.bmp")); }, 2, "unknown image format");
  expect_error([&] { write_png(Image(), dir.path("e.png")); }, 2, "empty");
}

TEST(ImageIo, FormatFromExtension) {
  EXPECT_EQ(image_format_for("a/b.PNG"), ImageFormat::Png);
  EXPECT_EQ(image_format_for("x.ppm"), ImageFormat::Ppm);
  EXPECT_EQ(image_format_for("depth.Pfm"), ImageFormat::Pfm);
  EXPECT_THROW(image_format_for("dir.png/file"), Error);
  EXPECT_THROW(image_format_for("noext"), Error);
}

// ---- atomic writes ---------------------------------------------------------------------------

TEST(ImageIo, FailedWriteLeavesNoPartialFileAndKeepsTheOldOne) {
  ScratchDir dir;
  const std::string target = dir.path("out.png");
  write_png(pattern_image(4, 4), target);
  const std::string before = read_bytes(target);
  // A noisy 200×200 image does not fit in 1000 bytes: with the file-size limit lowered the
  // write fails half way (EFBIG), as on a full disk.
  Image noise(200, 200);
  std::mt19937 rng(1);
  for (auto& p : noise.pixels()) p = {static_cast<float>(rng() % 256) / 255.0f, 0.5f, 0.25f, 1};
  rlimit old{};
  ASSERT_EQ(getrlimit(RLIMIT_FSIZE, &old), 0);
  auto* old_handler = std::signal(SIGXFSZ, SIG_IGN);
  rlimit small = old;
  small.rlim_cur = 1000;
  ASSERT_EQ(setrlimit(RLIMIT_FSIZE, &small), 0);
  bool threw_io = false;
  for (const char* name : {"out.png", "out.ppm", "out.pfm"}) {
    try {
      write_image(noise, dir.path(name));
    } catch (const Error& e) {
      threw_io = e.exit_status() == 1;
      EXPECT_NE(std::string(e.what()).find(name), std::string::npos) << e.what();
    }
    EXPECT_TRUE(threw_io) << name;
  }
  setrlimit(RLIMIT_FSIZE, &old);
  std::signal(SIGXFSZ, old_handler);
  EXPECT_EQ(read_bytes(target), before);  // the old file is untouched
  EXPECT_EQ(dir.files(), std::vector<std::string>{"out.png"});  // no temporary, no partial output
}

TEST(ImageIo, AtomicFileWithoutCommitLeavesNothing) {
  ScratchDir dir;
  {
    AtomicFile f(dir.path("x.bin"));
    f.write("partial");
  }
  EXPECT_TRUE(dir.files().empty());
  AtomicFile f(dir.path("y.bin"));
  f.write("whole");
  EXPECT_FALSE(std::filesystem::exists(dir.path("y.bin")));  // not before the commit
  f.commit();
  EXPECT_EQ(read_bytes(dir.path("y.bin")), "whole");
  EXPECT_EQ(dir.files(), std::vector<std::string>{"y.bin"});
}

// ---- fuzzing ---------------------------------------------------------------------------------

// Reads `bytes` as an image; anything but success or an Error (another exception, a crash
// under the sanitizers) fails the test.  Returns whether it read.
bool read_survives(const ScratchDir& dir, const std::string& name, const std::string& bytes) {
  const std::string path = dir.path(name);
  write_bytes(path, bytes);
  try {
    (void)read_image(path);
    return true;
  } catch (const Error& e) {
    EXPECT_FALSE(std::string(e.what()).empty());
    EXPECT_EQ(std::string(e.what()).find('\n'), std::string::npos) << e.what();
    return false;
  }
}

std::vector<std::pair<std::string, std::string>> valid_files(const ScratchDir& dir) {
  const Image img = pattern_image(9, 7);
  WriteOptions alpha;
  alpha.alpha = true;
  write_png(img, dir.path("v.png"), alpha);
  write_ppm(img, dir.path("v.ppm"));
  write_pfm(img, dir.path("v.pfm"));
  std::string p3 = "P3\n3 2\n255\n";
  for (int k = 0; k < 18; ++k) p3 += std::to_string(k * 13) + (k % 3 == 2 ? "\n" : " ");
  return {{"v.png", read_bytes(dir.path("v.png"))},
          {"v.ppm", read_bytes(dir.path("v.ppm"))},
          {"v.pfm", read_bytes(dir.path("v.pfm"))},
          {"v3.ppm", p3},
          {"i.png", build_png(2, 2, 8, 0, std::string("\0\x0a\0\x14\0\x1e\x28", 7), "", 1)},
          {"p.png", build_png(2, 1, 8, 3, std::string("\0\0\1", 3),
                              png_chunk("PLTE", std::string("\xff\0\0\0\0\xff", 6)))}};
}

TEST(ImageIoFuzz, EveryTruncationIsAnError) {
  ScratchDir dir;
  for (const auto& [name, bytes] : valid_files(dir)) {
    ASSERT_TRUE(read_survives(dir, "f_" + name, bytes)) << name << " must read whole";
    for (std::size_t n = 0; n < bytes.size(); ++n) {
      const bool ok = read_survives(dir, "f_" + name, bytes.substr(0, n));
      // An ASCII file cut inside its last number can still be a complete image.
      if (name != "v3.ppm") {
        EXPECT_FALSE(ok) << name << " cut to " << n << " bytes";
      }
    }
  }
}

TEST(ImageIoFuzz, MutatedFilesNeverCrash) {
  ScratchDir dir;
  std::mt19937 rng(20240607);
  for (const auto& [name, bytes] : valid_files(dir)) {
    for (int i = 0; i < 1500; ++i) {
      std::string m = bytes;
      const int flips = 1 + static_cast<int>(rng() % 4);
      for (int k = 0; k < flips; ++k) {
        const std::size_t at = rng() % m.size();
        switch (rng() % 3) {
          case 0: m[at] = static_cast<char>(m[at] ^ (1 << (rng() % 8))); break;
          case 1: m[at] = static_cast<char>(rng()); break;
          default: m.insert(at, 1, static_cast<char>(rng())); break;
        }
      }
      read_survives(dir, "m_" + name, m);
      if (name.ends_with(".png")) {  // and again past the CRC checks, into inflate and the filters
        fix_png_crcs(m);
        read_survives(dir, "m_" + name, m);
      }
    }
  }
}

TEST(ImageIoFuzz, RandomBytesAfterEachMagicNeverCrash) {
  ScratchDir dir;
  std::mt19937 rng(77);
  const std::string magics[] = {"", "P6", "P6 ", "P3\n", "P5 4 4 ", "P2 ", "PF\n", "Pf\n2 2\n", "PF 1 1 -1 ",
                                std::string("\x89PNG\r\n\x1a\n", 8)};
  const std::string digits = "0123456789 \n#-.e";
  for (const std::string& magic : magics)
    for (int i = 0; i < 1000; ++i) {
      std::string b = magic;
      const int n = static_cast<int>(rng() % 64);
      const bool text = rng() % 2;  // header-like text reaches deeper into the parsers
      for (int k = 0; k < n; ++k) b += text ? digits[rng() % digits.size()] : static_cast<char>(rng());
      read_survives(dir, "r.bin", b);
    }
}

}  // namespace
}  // namespace softgfx
