// RasterOptions::rows: a frame of rows [begin, end) equals, byte for byte, those rows of the
// whole frame, for every visibility method, shading mode, band height, with shadows and with
// --depth-in / --color-in; the stats that count pixels add up over the ranges.
#include <softgfx/render/raster_renderer.h>

#include <algorithm>
#include <cstring>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include <softgfx/scene/builtin_scenes.h>
#include <softgfx/scene/scene.h>
#include <softgfx/util/error.h>

namespace softgfx {
namespace {

constexpr int kWidth = 120, kHeight = 150;  // three tile rows, the last one partial

Scene small_builtin(const char* name) {
  Scene s = builtin_scene(name);
  s.image.width = kWidth;
  s.image.height = kHeight;
  return s;
}

RasterOptions base_options(Visibility v, ShadingMode mode) {
  RasterOptions o;
  o.visibility = v;
  o.shading = mode;
  o.shadow_resolution = 256;
  o.threads = 2;
  o.keep_depth = true;
  return o;
}

// Ranges that start and end inside tiles, on tile edges, a single row, and "to the bottom".
const std::vector<RowRange> kRanges = {{0, 37}, {37, 64}, {64, 65}, {65, 130}, {130, 0}};

struct Pieces {
  std::vector<Rgba> color;
  std::vector<float> depth;
  std::vector<RasterStats> stats;
};

// Renders every range of `ranges` with options `o` and concatenates the frames.
Pieces render_pieces(const Scene& s, RasterOptions o, const std::vector<RowRange>& ranges) {
  Pieces p;
  for (const RowRange& r : ranges) {
    o.rows = r;
    RasterRenderer renderer(s, o);
    const RasterFrame f = renderer.render();
    const int rows = r.last(kHeight) - r.begin;
    EXPECT_EQ(f.width(), kWidth);
    EXPECT_EQ(f.height(), rows);
    EXPECT_EQ(f.depth.size(), static_cast<std::size_t>(kWidth) * static_cast<std::size_t>(rows));
    p.color.insert(p.color.end(), f.color.pixels().begin(), f.color.pixels().end());
    p.depth.insert(p.depth.end(), f.depth.begin(), f.depth.end());
    p.stats.push_back(renderer.stats());
  }
  return p;
}

bool same_bytes(const std::vector<Rgba>& a, const std::vector<Rgba>& b) {
  return a.size() == b.size() && std::memcmp(a.data(), b.data(), a.size() * sizeof(Rgba)) == 0;
}
bool same_bytes(const std::vector<float>& a, const std::vector<float>& b) {
  return a.size() == b.size() && std::memcmp(a.data(), b.data(), a.size() * sizeof(float)) == 0;
}

// The whole frame against its pieces: the same bytes, and the per-pixel counts add up.
void expect_pieces_make_the_frame(const Scene& s, const RasterOptions& o, const std::string& what,
                                  const std::vector<RowRange>& ranges = kRanges) {
  RasterRenderer whole_renderer(s, o);
  const RasterFrame whole = whole_renderer.render();
  const RasterStats& w = whole_renderer.stats();
  const Pieces p = render_pieces(s, o, ranges);
  EXPECT_TRUE(same_bytes(p.color, whole.color.pixels())) << what << ": colour";
  EXPECT_TRUE(same_bytes(p.depth, whole.depth)) << what << ": depth";
  std::size_t rasterized = 0, fragments = 0, ab_fragments = 0, dropped = 0, translucent = 0, max_fragments = 0;
  for (const RasterStats& r : p.stats) {
    fragments += r.fragments;
    ab_fragments += r.visibility.fragments;
    dropped += r.visibility.dropped;
    translucent += r.visibility.translucent;
    max_fragments = std::max(max_fragments, r.visibility.max_fragments);
    // The geometry stage works on the whole view: its figures are the whole frame's; a range
    // sets up only the triangles that reach it.
    EXPECT_EQ(r.triangles, w.triangles) << what;
    EXPECT_EQ(r.polygons, w.polygons) << what;
    EXPECT_LE(r.rasterized, w.rasterized) << what;
    rasterized += r.rasterized;
  }
  EXPECT_GE(rasterized, w.rasterized) << what << ": every triangle is set up for some range";
  EXPECT_EQ(fragments, w.fragments) << what << ": fragments";
  if (o.visibility == Visibility::ABuffer) {
    EXPECT_EQ(ab_fragments, w.visibility.fragments) << what;
    EXPECT_EQ(dropped, w.visibility.dropped) << what;
    EXPECT_EQ(translucent, w.visibility.translucent) << what;
    EXPECT_EQ(max_fragments, w.visibility.max_fragments) << what;
  }
}

TEST(RasterRows, PiecesMakeTheWholeFrameForEveryMethodAndShading) {
  // The Cornell box under every shading; the glass scene (translucent, curved) under Phong.
  for (const char* name : {"cornell", "glass"}) {
    const Scene s = small_builtin(name);
    for (Visibility v : {Visibility::ZBuffer, Visibility::ABuffer, Visibility::Painter, Visibility::Bsp,
                         Visibility::ScanLine, Visibility::Warnock})
      for (ShadingMode mode : {ShadingMode::Flat, ShadingMode::Gouraud, ShadingMode::Phong, ShadingMode::Hybrid}) {
        if (std::string(name) == "glass" && mode != ShadingMode::Phong) continue;
        expect_pieces_make_the_frame(s, base_options(v, mode),
                                     std::string(name) + " " + to_string(v) + " " + to_string(mode));
      }
  }
}

TEST(RasterRows, PiecesMakeTheWholeFrameWithBandsAndWithoutShadows) {
  const Scene s = small_builtin("teapot");
  for (int band : {0, 1, 64, 100})
    for (bool shadows : {true, false}) {
      RasterOptions o = base_options(Visibility::ZBuffer, ShadingMode::Phong);
      o.band_height = band;
      o.shadows = shadows;
      expect_pieces_make_the_frame(s, o, "band " + std::to_string(band) + (shadows ? " shadows" : ""));
    }
  RasterOptions a = base_options(Visibility::ABuffer, ShadingMode::Gouraud);
  a.band_height = 64;
  a.abuffer_max_fragments = 1;  // fragments are dropped: the counts must add up all the same
  expect_pieces_make_the_frame(small_builtin("glass"), a, "abuffer, one fragment per pixel");
  // Rows one by one across a tile edge.
  std::vector<RowRange> single{{0, 56}};
  for (int y = 56; y < 72; ++y) single.push_back({y, y + 1});
  single.push_back({72, 0});
  expect_pieces_make_the_frame(s, base_options(Visibility::ZBuffer, ShadingMode::Hybrid), "single rows", single);
}

TEST(RasterRows, DepthInAndColorInAreTheWholeImageAndTheirRowsAreRead) {
  // An earlier frame (the Cornell box) as --depth-in / --color-in for the teapot scene: the
  // inputs have the whole image's size whatever the rows.
  const RasterFrame earlier = render_raster(small_builtin("cornell"), base_options(Visibility::ZBuffer, ShadingMode::Phong));
  const Scene s = small_builtin("teapot");
  for (DepthTest test : {DepthTest::Less, DepthTest::Greater}) {
    RasterOptions o = base_options(Visibility::ZBuffer, ShadingMode::Gouraud);
    o.depth_in = &earlier.depth;
    o.color_in = &earlier.color;
    o.depth_test = test;
    expect_pieces_make_the_frame(s, o, "depth-in");
    // Inputs of the range's size are refused like any other wrong size.
    std::vector<float> part_depth(earlier.depth.begin(), earlier.depth.begin() + kWidth * 10);
    o.rows = {0, 10};
    o.color_in = nullptr;
    o.depth_in = &part_depth;
    RasterRenderer r(s, o);
    EXPECT_THROW(r.render(), Error);
  }
}

TEST(RasterRows, InvalidRangesAreErrorsAboutTheRowsField) {
  const Scene s = small_builtin("cornell");
  for (RowRange r : std::vector<RowRange>{{-1, 10}, {0, kHeight + 1}, {10, 10}, {20, 10}, {kHeight, 0}, {0, -5}}) {
    RasterOptions o = base_options(Visibility::ZBuffer, ShadingMode::Phong);
    o.rows = r;
    try {
      RasterRenderer renderer(s, o);
      ADD_FAILURE() << "rows " << r.begin << ", " << r.end << " accepted";
    } catch (const Error& e) {
      EXPECT_EQ(e.field(), "rows") << e.what();
    }
  }
  // The whole image spelled out is the whole image.
  RasterOptions o = base_options(Visibility::ZBuffer, ShadingMode::Phong);
  o.rows = {0, kHeight};
  const RasterFrame f = render_raster(s, o);
  o.rows = {};
  EXPECT_TRUE(same_bytes(f.color.pixels(), render_raster(s, o).color.pixels()));
}

}  // namespace
}  // namespace softgfx
