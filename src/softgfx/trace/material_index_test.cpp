// An object whose material index names no material is the same Error from the rasterizer and the
// ray tracer (the shading stage's one rule, shading/materials.h), not material 0 in one of them.
#include <string>

#include <gtest/gtest.h>

#include <softgfx/render/raster_renderer.h>
#include <softgfx/scene/builtin_scenes.h>
#include <softgfx/trace/ray_tracer.h>
#include <softgfx/util/error.h>

namespace softgfx {
namespace {

template <typename Render> Error error_of(Render render) {
  try {
    render();
  } catch (const Error& e) {
    return e;
  }
  ADD_FAILURE() << "no error";
  return Error("");
}

TEST(MaterialIndex, OutOfRangeIsTheSameErrorFromTheRasterizerAndTheRayTracer) {
  Scene s = builtin_scene("cornell");
  ASSERT_FALSE(s.objects.empty());
  s.objects.back().material = static_cast<std::uint32_t>(s.materials.size());
  RasterOptions ro;
  ro.width = ro.height = 16;
  ro.threads = 1;
  RayTraceOptions to;
  to.width = to.height = 16;
  to.threads = 1;
  const Error raster = error_of([&] { render_raster(s, ro); });
  const Error traced = error_of([&] { render_raytrace(s, to); });
  EXPECT_EQ(std::string(raster.what()), "mesh material index out of range");
  EXPECT_EQ(std::string(traced.what()), std::string(raster.what()));
  EXPECT_EQ(traced.exit_status(), raster.exit_status());
}

}  // namespace
}  // namespace softgfx
