#include <softgfx/radiosity/form_factor_cache.h>

#include <gtest/gtest.h>

#include <softgfx/scene/builtin_scenes.h>

namespace softgfx::radiosity {
namespace {

// A second scene with the same geometry and other colours, solved with the first one's matrix,
// gives the solution it gets with its own.
TEST(FormFactorCache, ReusedMatrixGivesTheSameSolution) {
  Scene a = builtin_scene("cornell");
  RadiosityOptions o;
  o.patches.patch_size = 90;
  o.hemicube_resolution = 32;
  o.threads = 2;
  Scene b = a;
  for (Material& m : b.materials) m.color = m.color * 0.5;
  FormFactorCache cache;
  const RadiosityResult first = solve_radiosity(a, o, &cache);
  ASSERT_EQ(cache.patches, first.patches.patches.size());
  const RadiosityResult reused = solve_radiosity(b, o, &cache);
  const RadiosityResult own = solve_radiosity(b, o);
  ASSERT_EQ(reused.radiosity.size(), own.radiosity.size());
  for (std::size_t i = 0; i < own.radiosity.size(); ++i) {
    EXPECT_EQ(reused.radiosity[i].r, own.radiosity[i].r);
    EXPECT_EQ(reused.radiosity[i].b, own.radiosity[i].b);
  }
  // Another resolution is another matrix: computed anew.
  o.hemicube_resolution = 16;
  const RadiosityResult coarse = solve_radiosity(b, o, &cache);
  EXPECT_EQ(cache.resolution, 16);
  EXPECT_EQ(coarse.radiosity.size(), own.radiosity.size());
}

}  // namespace
}  // namespace softgfx::radiosity
