#include <softgfx/pipeline/spectral_render.h>

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include <softgfx/image/image.h>
#include <softgfx/scene/builtin_scenes.h>
#include <softgfx/scene/scene_json.h>
#include <softgfx/scene/scene_spectra.h>
#include <softgfx/util/error.h>

namespace softgfx {
namespace {

// The 8-bit codes' differences of two images: their mean and largest over every channel.
struct CodeDifference {
  double mean = 0;
  int most = 0;
};
CodeDifference code_difference(const Image& a, const Image& b) {
  EXPECT_EQ(a.width(), b.width());
  EXPECT_EQ(a.height(), b.height());
  CodeDifference d;
  const std::size_t n = a.pixels().size();
  for (std::size_t i = 0; i < n; ++i) {
    const Rgba p = a.pixels()[i], q = b.pixels()[i];
    for (const auto& [x, y] : {std::pair{p.r, q.r}, std::pair{p.g, q.g}, std::pair{p.b, q.b}}) {
      const int diff = std::abs(int(to_8bit(x)) - int(to_8bit(y)));
      d.mean += diff;
      d.most = std::max(d.most, diff);
    }
  }
  d.mean /= 3.0 * double(n);
  return d;
}

// The Cornell box (RGB colours) lit by white: its light and its lamp's emission (1, 1, 1).
Scene white_lit_cornell(int size) {
  Scene s = builtin_scene("cornell");
  s.image.width = s.image.height = size;
  for (Light& l : s.lights) l.color = Color::gray(1);
  for (Material& m : s.materials)
    if (m.emission.max_component() > 0) m.emission = Color::gray(1);
  return s;
}

// render_scene, or render_spectral at `spectral` > 0 wavelengths.
RenderResult render(const Scene& s, const RenderOptions& o, int spectral, const SceneSpectra& spectra = {}) {
  return spectral > 0 ? render_spectral(s, spectra, o, spectral) : render_scene(s, o);
}

// Radiosity with coarse patches and hemicubes, small shadow maps: the properties tested do not need more.
RenderOptions with_method(RenderMethod method) {
  RenderOptions o;
  o.method = method;
  o.threads = 2;
  o.radiosity.solve.patches.patch_size = 60;
  o.radiosity.solve.hemicube_resolution = 32;
  o.raster.shadow_resolution = 256;
  return o;
}

// The contract's property: an RGB scene under white light renders the same image with and
// without spectral sampling (mean below one level of 255), by every method.
TEST(SpectralRender, AnRgbSceneUnderWhiteLightRendersTheRgbImage) {
  const Scene s = white_lit_cornell(64);
  for (RenderMethod m : {RenderMethod::Raster, RenderMethod::Raytrace, RenderMethod::Radiosity}) {
    const Image rgb = render(s, with_method(m), 0).color;
    const CodeDifference d16 = code_difference(rgb, render(s, with_method(m), 16).color);
    EXPECT_LT(d16.mean, 1.0) << int(m);
    // Direct light is one product (reflectance × light): at 32 wavelengths within a level everywhere.
    if (m != RenderMethod::Radiosity) {
      EXPECT_LE(code_difference(rgb, render(s, with_method(m), 32).color).most, 1) << int(m);
    }
  }
}

// Grey surfaces under white light: the weights sum to white, so even one wavelength renders the
// RGB image (up to float rounding).
TEST(SpectralRender, AGreySceneIsTheSameAtAnyNumberOfWavelengths) {
  Scene s = white_lit_cornell(32);
  for (Material& m : s.materials) m.color = Color::gray(m.color.g);
  for (RenderMethod m : {RenderMethod::Raster, RenderMethod::Raytrace, RenderMethod::Radiosity}) {
    const Image rgb = render(s, with_method(m), 0).color;
    for (int n : {1, 4}) {
      const Image spectral = render(s, with_method(m), n).color;
      double most = 0;
      for (std::size_t i = 0; i < rgb.pixels().size(); ++i)
        most = std::max<double>(most, std::abs(rgb.pixels()[i].g - spectral.pixels()[i].g));
      EXPECT_LT(most, 1e-4) << int(m) << " " << n;
    }
  }
}

TEST(SpectralRender, TheSpectralCornellBoxHasRedAndGreenWalls) {
  Scene s = builtin_scene("cornell-spectral");
  s.image.width = s.image.height = 48;
  for (RenderMethod m : {RenderMethod::Radiosity, RenderMethod::Raytrace}) {
    const RenderResult r = render(s, with_method(m), 12, builtin_scene_spectra("cornell-spectral"));
    // Mid-height, near the left (red) and right (green) edges of the image.
    const Rgba left = r.color.at(3, 24), right = r.color.at(44, 24);
    EXPECT_GT(left.r, 3 * left.g) << int(m);
    EXPECT_GT(right.g, 1.2 * right.r) << int(m);
    EXPECT_GT(right.g, right.b) << int(m);
  }
}

// A glass sphere in front of white stripes on black: refraction by Cauchy's law splits the
// stripes' edges into colours; without dispersion (B = 0) every pixel stays grey.
SceneWithSpectra stripes_behind_glass(double cauchy_b) {
  std::string objects;
  for (int k = -4; k <= 4; ++k)
    objects += R"(, {"type": "quad", "corner": [)" + std::to_string(0.5 * k - 0.06) +
               R"(, -3, -3], "edge1": [0.12, 0, 0], "edge2": [0, 6, 0], "material": "white"})";
  return parse_scene_with_spectra(R"({"camera": {"eye": [0, 0, 6], "target": [0, 0, 0], "fov_y": 30},
      "image": {"width": 48, "height": 32}, "lights": [{"type": "directional", "direction": [0, 0, -1]}],
      "materials": {"white": {"kd": 0, "emission": 1},
                    "glass": {"kd": 0, "transmit": 1, "ior": {"cauchy": [1.5, )" + std::to_string(cauchy_b) + R"(]}}},
      "objects": [{"type": "sphere", "center": [0, 0, 0], "radius": 1.2, "material": "glass"})" + objects + "]}",
                                  "stripes.json");
}

TEST(SpectralRender, DispersionMakesColourFringes) {
  auto most_colour = [](const Image& img) {
    double most = 0;
    for (const Rgba& p : img.pixels()) most = std::max<double>(most, std::abs(p.r - p.b));
    return most;
  };
  const RenderOptions o = with_method(RenderMethod::Raytrace);
  const SceneWithSpectra plain = stripes_behind_glass(0), flint = stripes_behind_glass(0.05);
  EXPECT_LT(most_colour(render(plain.load.scene, o, 12, plain.spectra).color), 1e-3);
  EXPECT_GT(most_colour(render(flint.load.scene, o, 12, flint.spectra).color), 0.1);
  // In RGB the dispersive glass is one index (n_d): grey again.
  EXPECT_LT(most_colour(render(flint.load.scene, o, 0).color), 1e-6);
}

TEST(SpectralRender, RowsAreThoseOfTheWholeImage) {
  const Scene s = white_lit_cornell(24);
  for (RenderMethod m : {RenderMethod::Raster, RenderMethod::Raytrace, RenderMethod::Radiosity}) {
    const Image whole = render(s, with_method(m), 5).color;
    RenderOptions o = with_method(m);
    o.rows = {7, 13};
    const RenderResult part = render(s, o, 5);
    ASSERT_EQ(part.color.height(), 6) << int(m);
    EXPECT_EQ(part.first_row, 7);
    for (int j = 0; j < 6; ++j)
      for (int i = 0; i < 24; ++i) EXPECT_EQ(part.color.at(i, j), whole.at(i, j + 7)) << int(m);
  }
}

TEST(SpectralRender, ItCannotDrawIntoAnEarlierImage) {
  const Scene s = white_lit_cornell(8);
  RenderOptions o = with_method(RenderMethod::Raster);
  const Image background(8, 8);
  o.raster.color_in = &background;
  try {
    render(s, o, 3);
    FAIL();
  } catch (const Error& e) {
    EXPECT_EQ(e.field(), "spectral");
  }
}

}  // namespace
}  // namespace softgfx
