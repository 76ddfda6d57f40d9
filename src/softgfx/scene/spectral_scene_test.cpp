#include <softgfx/scene/spectral_scene.h>

#include <gtest/gtest.h>

#include <cmath>

#include <softgfx/scene/builtin_scenes.h>
#include <softgfx/scene/scene_json.h>
#include <softgfx/util/error.h>

namespace softgfx {
namespace {

double max_diff(Color a, Color b) { return std::max({std::abs(a.r - b.r), std::abs(a.g - b.g), std::abs(a.b - b.b)}); }

SceneWithSpectra parsed(const std::string& text) { return parse_scene_with_spectra(text, "s.json"); }

TEST(SpectralScene, ColoursBecomeTheirSpectraAtTheWavelengths) {
  const SceneWithSpectra loaded = parsed(R"({"ambient": 0.2, "image": {"background": [0.5, 0.5, 0.5]},
    "lights": [{"type": "point", "position": [0, 5, 0]}, {"type": "point", "position": [0, 5, 0], "color": 3}],
    "materials": {"m": {"reflectance": [[400, 0.2], [700, 0.8]]}, "c": {"color": [0.8, 0.2, 0.1]}},
    "objects": [{"type": "sphere", "material": "m"}, {"type": "sphere", "material": "c"}]})");
  const Scene& s = loaded.load.scene;
  const SpectralScene spectral(s, loaded.spectra);
  const double nm[3] = {450, 550, 650};
  const Scene at = spectral.at(nm);
  // Greys are constant spectra: white light reads 1 at every wavelength, (3,3,3) reads 3.
  EXPECT_LT(max_diff(at.lights[0].color, Color::gray(1)), 1e-12);
  EXPECT_LT(max_diff(at.lights[1].color, Color::gray(3)), 1e-12);
  EXPECT_LT(max_diff(at.ambient, Color::gray(0.2)), 1e-12);
  EXPECT_LT(max_diff(at.image.background, Color::gray(0.5)), 1e-12);
  // The table, linear between 400:0.2 and 700:0.8: 0.3, 0.5, 0.7 at 450, 550, 650 nm.
  const Material& m = at.materials[*at.find_material("m")];
  EXPECT_NEAR(m.color.r, 0.3, 1e-12);
  EXPECT_NEAR(m.color.g, 0.5, 1e-12);
  EXPECT_NEAR(m.color.b, 0.7, 1e-12);
  // A red colour's smooth spectrum is low in the blue and high in the red.
  const Material& c = at.materials[*at.find_material("c")];
  EXPECT_LT(c.color.r, 0.3);
  EXPECT_GT(c.color.b, 0.6);
  // One wavelength: the three channels hold it.
  const double one[1] = {650};
  const Color c1 = spectral.at(one).materials[*s.find_material("c")].color;
  EXPECT_EQ(c1.r, c1.g);
  EXPECT_EQ(c1.g, c1.b);
  EXPECT_NEAR(c1.r, c.color.b, 1e-12);
}

TEST(SpectralScene, ALightBrighterThanWhiteKeepsItsColour) {
  const SpectralColor s = smooth_spectral_color({2, 1, 0.5});
  const Color rgb = reflectance_to_rgb([&](double nm) { return s.at(nm); });
  EXPECT_LT(max_diff(rgb, {2, 1, 0.5}), 2e-3);
}

TEST(SpectralScene, SpectraInSceneFiles) {
  const SceneWithSpectra loaded = parsed(R"({"lights": [{"type": "point", "spectrum": "illuminant:D65"},
      {"type": "directional", "spectrum": "blackbody:2856", "color": 0.5},
      {"type": "area", "spectrum": "table:\"400:0 700:1\""}],
    "materials": {"m": {"reflectance": [[500, 0.4]]}, "g": {"ior": {"cauchy": [1.5, 0.0042]}, "transmit": 1}},
    "objects": []})");
  const Scene& s = loaded.load.scene;
  for (std::size_t i = 0; i < 3; ++i) ASSERT_NE(loaded.spectra.light(i), nullptr) << i;
  // D65 is white; a black body at 2856 K is orange, at half D65's luminance.
  EXPECT_LT(max_diff(s.lights[0].color, Color::gray(1)), 1e-9);
  const Color a = s.lights[1].color;
  EXPECT_NEAR(0.2126 * a.r + 0.7152 * a.g + 0.0722 * a.b, 0.5, 1e-3);
  EXPECT_GT(a.r, 1.5 * a.g);
  EXPECT_GT(a.g, 2 * a.b);
  // One point: a constant reflectance, its RGB that grey.
  const Material& m = s.materials[*s.find_material("m")];
  const MaterialSpectra* ms = loaded.spectra.material("m");
  ASSERT_NE(ms, nullptr);
  ASSERT_NE(ms->reflectance, nullptr);
  EXPECT_NEAR(ms->reflectance->at(360), 0.4, 1e-12);
  EXPECT_NEAR(ms->reflectance->at(830), 0.4, 1e-12);
  EXPECT_LT(max_diff(m.color, Color::gray(0.4)), 1e-9);
  // Cauchy: n_d = 1.5 + 0.0042/0.58756² = 1.5121659 in RGB renders.
  const Material& g = s.materials[*s.find_material("g")];
  const MaterialSpectra* gs = loaded.spectra.material("g");
  ASSERT_NE(gs, nullptr);
  EXPECT_TRUE(gs->cauchy);
  EXPECT_NEAR(g.ior, 1.5121659, 1e-6);
  EXPECT_TRUE(SpectralScene(s, loaded.spectra).disperses());
  // The scene alone reads the spectra it holds (Scene::spectra): the same Cauchy glass and lights.
  EXPECT_TRUE(SpectralScene(s).disperses());
  const double nm[3] = {450, 550, 650};
  const Scene apart = SpectralScene(s, loaded.spectra).at(nm), own = SpectralScene(s).at(nm);
  for (std::size_t i = 0; i < 3; ++i) EXPECT_EQ(own.lights[i].color, apart.lights[i].color) << i;
  // Explicitly no spectra: every colour's smooth spectrum, no dispersion; the table light is then
  // the smooth spectrum of its RGB colour, not the table's ramp.
  const SceneSpectra none;
  EXPECT_FALSE(SpectralScene(s, none).disperses());
  EXPECT_NE(SpectralScene(s, none).at(nm).lights[2].color, own.lights[2].color);
  Scene plain = s;
  plain.spectra = {};
  EXPECT_FALSE(SpectralScene(plain).disperses());
}

TEST(SpectralScene, BadSpectraAreErrorsNamingTheirPath) {
  auto message = [](const std::string& text) {
    try {
      parse_scene(text, "s.json");
    } catch (const Error& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  EXPECT_EQ(message(R"({"lights": [{"type": "point", "spectrum": "mono:500"}]})"),
            "s.json: lights[0].spectrum: a single wavelength cannot be sampled by a spectral render (use "
            "table:\"λ:v ...\")");
  EXPECT_EQ(message(R"({"lights": [{"type": "point", "spectrum": "table:\"900:1 950:1\""}]})"),
            "s.json: lights[0].spectrum: the spectrum has no luminance over 360-830 nm");
  EXPECT_NE(message(R"({"lights": [{"type": "point", "spectrum": "blackbody:x"}]})").find("s.json: lights[0].spectrum: "),
            std::string::npos);
  EXPECT_EQ(message(R"({"materials": {"m": {"reflectance": [[500, 0.4], [500, 0.5]]}}})"),
            "s.json: materials.m.reflectance[1][0]: wavelengths must increase strictly");
  EXPECT_EQ(message(R"({"materials": {"m": {"reflectance": [[500, 1.5]]}}})"),
            "s.json: materials.m.reflectance[0][1]: must be a number from 0 to 1");
  EXPECT_EQ(message(R"({"materials": {"m": {"reflectance": []}}})"),
            "s.json: materials.m.reflectance: must be an array of [wavelength nm, reflectance] pairs");
  EXPECT_EQ(message(R"({"materials": {"m": {"ior": {"cauchy": [1.5]}}}})"),
            "s.json: materials.m.ior.cauchy: must be an array of 2 numbers [A, B] (n = A + B/λ², λ in µm)");
}

TEST(SpectralScene, TheSpectralCornellBoxHasTheMeasuredSpectra) {
  const Scene s = builtin_scene("cornell-spectral");
  const SceneSpectra spectra = builtin_scene_spectra("cornell-spectral");
  const Scene rgb = builtin_scene("cornell");
  EXPECT_EQ(s.objects.size(), rgb.objects.size());
  EXPECT_TRUE(builtin_scene_spectra("cornell").materials.empty());
  for (const char* name : {"white", "red", "green"}) {
    const MaterialSpectra* m = spectra.material(name);
    ASSERT_NE(m, nullptr) << name;
    EXPECT_NE(m->reflectance, nullptr) << name;
  }
  const MaterialSpectra* lamp = spectra.material("light");
  ASSERT_NE(lamp, nullptr);
  EXPECT_NE(lamp->emission.spectrum, nullptr);
  // The light is the measured emission: none at 400 nm, rising to the red; the same luminance.
  ASSERT_NE(spectra.light(0), nullptr);
  const double nm[3] = {400, 500, 700};
  const Color l = SpectralScene(s, spectra).at(nm).lights[0].color;
  EXPECT_NEAR(l.r, 0, 1e-12);
  EXPECT_GT(l.b, l.g);
  auto y = [](Color c) { return 0.2126 * c.r + 0.7152 * c.g + 0.0722 * c.b; };
  EXPECT_NEAR(y(s.lights[0].color), y(rgb.lights[0].color), 1e-3);
  // The red wall is red, the green one green, under D65.
  const Color red = s.materials[*s.find_material("red")].color, green = s.materials[*s.find_material("green")].color;
  EXPECT_GT(red.r, 5 * red.g);
  EXPECT_GT(green.g, 3 * green.r);
}

}  // namespace
}  // namespace softgfx
