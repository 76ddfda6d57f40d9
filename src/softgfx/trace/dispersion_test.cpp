// Dispersion in the ray tracer: the scene at one wavelength carries Cauchy's index n(λ), and the
// tracer's refraction (optics.h) bends that wavelength's ray by Snell's law with it.
#include <softgfx/trace/optics.h>

#include <gtest/gtest.h>

#include <cmath>

#include <softgfx/math/angle.h>
#include <softgfx/scene/scene_json.h>
#include <softgfx/scene/spectral_scene.h>

namespace softgfx {
namespace {

SceneWithSpectra parsed(const std::string& text) { return parse_scene_with_spectra(text, "s.json"); }

// Each wavelength's refracted ray obeys Snell's law with Cauchy's n(λ): by hand, A = 1.5,
// B = 0.0042 µm² give n(450 nm) = 1.5 + 0.0042/0.2025 = 1.520741 and n(650 nm) = 1.509941; a ray
// entering at 60° bends to asin(sin 60°/n): 34.7137° and 34.9981°.
TEST(Dispersion, EachWavelengthRefractsByCauchysLaw) {
  const SceneWithSpectra loaded =
      parsed(R"({"materials": {"g": {"ior": {"cauchy": [1.5, 0.0042]}, "transmit": 1}}, "objects": []})");
  const SpectralScene spectral(loaded.load.scene, loaded.spectra);
  const struct {
    double nm, n, refracted_deg;
  } cases[] = {{450, 1.5207407, 34.71370}, {650, 1.5099408, 34.99810}};
  const Vec3 normal{0, 1, 0};
  const Vec3 d = normalize(Vec3{std::sin(radians(60.0)), -std::cos(radians(60.0)), 0});
  for (const auto& c : cases) {
    const double nm[1] = {c.nm};
    const Scene at = spectral.at(nm);  // (a scene by value: keep it while its material is used)
    const Material& g = at.materials[0];
    EXPECT_NEAR(g.ior, c.n, 1e-6) << c.nm;
    EXPECT_NEAR(ior_at(g, loaded.spectra.material("g"), c.nm), c.n, 1e-6);
    // The ray tracer's refraction with that index (trace/optics.h), from air into the glass.
    const std::optional<Vec3> t = trace::refract(d, normal, 1.0 / g.ior);
    ASSERT_TRUE(t.has_value());
    const double angle = degrees(std::acos(-dot(*t, normal)));
    EXPECT_NEAR(angle, c.refracted_deg, 1e-4) << c.nm;
    EXPECT_NEAR(std::sin(radians(60.0)), g.ior * std::sin(radians(angle)), 1e-9);  // Snell
  }
}

}  // namespace
}  // namespace softgfx
