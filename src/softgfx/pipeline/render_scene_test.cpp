#include <softgfx/pipeline/render_scene.h>

#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <sstream>

#include <softgfx/image/image_io.h>
#include <softgfx/radiosity/display.h>
#include <softgfx/scene/builtin_scenes.h>
#include <softgfx/scene/tessellate.h>
#include <softgfx/util/parse.h>

namespace softgfx {
namespace {

bool same_pixels(const Image& a, const Image& b) {
  if (a.width() != b.width() || a.height() != b.height()) return false;
  for (int j = 0; j < a.height(); ++j)
    if (!std::equal(a.row(j), a.row(j) + a.width(), b.row(j))) return false;
  return true;
}

float brightest(const Image& img) {
  float m = 0;
  for (int j = 0; j < img.height(); ++j)
    for (int i = 0; i < img.width(); ++i) m = std::max({m, img.row(j)[i].r, img.row(j)[i].g, img.row(j)[i].b});
  return m;
}

Scene small_scene(const char* name, int w, int h) {
  Scene s = builtin_scene(name);
  s.image.width = w;
  s.image.height = h;
  return s;
}

TEST(RenderScene, RasterIsTheRasterRenderersImage) {
  const Scene scene = small_scene("cornell", 48, 40);
  RenderOptions o;
  o.raster.shading = ShadingMode::Gouraud;
  o.raster.visibility = Visibility::Bsp;
  o.threads = 2;
  o.repeat = 2;
  const RenderResult r = render_scene(scene, o);
  RasterOptions ro = o.raster;
  ro.threads = 2;
  const RasterFrame direct = render_raster(scene, ro);
  EXPECT_TRUE(same_pixels(r.color, direct.color));
  EXPECT_EQ(r.render_ms.size(), 2u);
  EXPECT_EQ(r.image_width, 48);
  EXPECT_EQ(r.image_height, 40);
  EXPECT_GT(r.triangles, 0u);
  EXPECT_GT(r.raster.visibility.polygons, 0u);  // the BSP method's own figures, as data
  EXPECT_EQ(r.visibility, Visibility::Bsp);
  EXPECT_FALSE(r.radiosity.has_value());
}

TEST(RenderScene, RaytraceIsTheRayTracersImageAndDepth) {
  const Scene scene = small_scene("glass", 40, 30);
  RenderOptions o;
  o.method = RenderMethod::Raytrace;
  o.raytrace.max_depth = 3;
  o.keep_depth = true;
  RayTraceStats stats;
  RayTraceOptions ro = o.raytrace;
  ro.keep_depth = true;
  const RayTraceFrame direct = render_raytrace(scene, ro, &stats);
  const RenderResult r = render_scene(scene, o);
  EXPECT_TRUE(same_pixels(r.color, direct.color));
  EXPECT_EQ(r.depth, direct.depth);
  EXPECT_EQ(r.raytrace.primary_rays, 40u * 30u);
  EXPECT_EQ(r.raytrace.secondary_rays, stats.secondary_rays);
  EXPECT_EQ(r.triangles, stats.triangles);
}

TEST(RenderScene, WireframeUsesTheScenesCameraForPerspectiveAndTheFramingOtherwise) {
  const Scene scene = small_scene("teapot", 64, 48);
  const Mesh mesh = world_mesh(scene);
  RenderOptions o;
  o.method = RenderMethod::Wireframe;
  EXPECT_TRUE(same_pixels(render_scene(scene, o).color, render_wireframe(mesh, camera_for(scene, 64, 48), 64, 48)));
  o.wireframe.projection = ProjectionKind::Isometric;
  const Image iso = render_scene(scene, o).color;
  EXPECT_TRUE(same_pixels(iso, render_wireframe(mesh, frame_points(ProjectionKind::Isometric, mesh.positions, 64, 48), 64, 48)));
  EXPECT_FALSE(same_pixels(iso, render_wireframe(mesh, camera_for(scene, 64, 48), 64, 48)));
}

TEST(RenderScene, RadiosityWithDefaultOptionsIsTheGouraudDisplayOfTheSolution) {
  const Scene scene = small_scene("cornell", 32, 32);
  RenderOptions o;
  o.method = RenderMethod::Radiosity;
  o.radiosity.solve.patches.patch_size = 100;
  const RenderResult r = render_scene(scene, o);
  // By hand, as the CLI composed it: solve, automatic exposure, display scene, z-buffer Gouraud
  // without shadows.
  radiosity::RadiosityOptions ro;
  ro.patches.patch_size = 100;
  const radiosity::RadiosityResult solved = radiosity::solve_radiosity(scene, ro);
  const double exposure = radiosity::automatic_exposure(solved, scene.objects.size());
  const Scene display = radiosity::display_scene(scene, solved, exposure);
  RasterOptions gouraud;
  gouraud.shading = ShadingMode::Gouraud;
  gouraud.shadows = false;
  EXPECT_TRUE(same_pixels(r.color, render_raster(display, gouraud).color));
  EXPECT_GT(brightest(r.color), 0.5f);  // lit walls, not black
  ASSERT_TRUE(r.radiosity.has_value());
  EXPECT_EQ(r.radiosity->patches, solved.patches.patches.size());
  EXPECT_EQ(r.radiosity->exposure, exposure);
  EXPECT_EQ(r.radiosity->hemicube_resolution, 128);
  EXPECT_EQ(r.radiosity->iterations, solved.iterations);
}

// The one material rule (shading/materials.h): an object naming no material is the same Error
// from every method that shades, radiosity's patches included.
TEST(RenderScene, AMaterialIndexNamingNoMaterialIsOneErrorForEveryMethod) {
  Scene s = small_scene("cornell", 16, 16);
  ASSERT_FALSE(s.objects.empty());
  s.objects.back().material = static_cast<std::uint32_t>(s.materials.size());
  for (const RenderMethod method : {RenderMethod::Raster, RenderMethod::Raytrace, RenderMethod::Radiosity}) {
    RenderOptions o;
    o.method = method;
    o.radiosity.solve.patches.patch_size = 1e6;
    try {
      render_scene(s, o);
      ADD_FAILURE() << "no error from method " << static_cast<int>(method);
    } catch (const Error& e) {
      EXPECT_STREQ(e.what(), "mesh material index out of range") << static_cast<int>(method);
      EXPECT_EQ(e.exit_status(), 2);
    }
  }
}

TEST(RenderScene, OptionErrorsNameTheirField) {
  const Scene scene = small_scene("cornell", 16, 16);
  RenderOptions o;
  o.method = RenderMethod::Raytrace;
  o.raytrace.samples = 0;
  try {
    render_scene(scene, o);
    FAIL() << "samples 0 accepted";
  } catch (const Error& e) {
    EXPECT_EQ(e.field(), "samples");
    EXPECT_EQ(e.detail(), "'0' is not a whole number from 1 to 4096");
    EXPECT_EQ(std::string(e.renamed("--samples").what()), "--samples: '0' is not a whole number from 1 to 4096");
  }
  o = RenderOptions{};
  o.raster.shadow_resolution = 8;  // the one range: 16 to 16384
  try {
    render_scene(scene, o);
    FAIL() << "shadow_resolution 8 accepted";
  } catch (const Error& e) {
    EXPECT_EQ(e.field(), "shadow_resolution");
  }
  // An option of another method is not the chosen method's business.
  o = RenderOptions{};
  o.raytrace.max_depth = 100;
  EXPECT_NO_THROW(render_scene(scene, o));
  o.raster.hybrid_crease_deg = 200;
  EXPECT_THROW(render_scene(scene, o), Error);
  o = RenderOptions{};
  o.method = RenderMethod::Radiosity;
  o.radiosity.solve.ambient = true;  // with the full solver
  try {
    render_scene(scene, o);
    FAIL() << "ambient with the full solver accepted";
  } catch (const Error& e) {
    EXPECT_EQ(e.field(), "ambient");
  }
}

TEST(RenderScene, TheTablesDefaultsAreTheOptionsDefaults) {
  const RenderOptions o;
  const std::vector<std::pair<std::string_view, double>> fields = {
      {"threads", o.threads},
      {"repeat", o.repeat},
      {"band_height", o.raster.band_height},
      {"shadow_resolution", o.raster.shadow_resolution},
      {"shadow_bias", o.raster.shadow_bias},
      {"hybrid_crease_deg", o.raster.hybrid_crease_deg},
      {"max_depth", o.raytrace.max_depth},
      {"samples", o.raytrace.samples},
      {"patch_size", o.radiosity.solve.patches.patch_size},
      {"iterations", o.radiosity.solve.iterations},
      {"hemicube_resolution", o.radiosity.solve.hemicube_resolution},
      {"exposure", o.radiosity.exposure}};
  for (const auto& [field, value] : fields) {
    const OptionDescriptor& d = render_option(field);
    const double parsed = d.type == OptionType::Integer ? parse_option_integer(d, d.default_value)
                                                        : parse_option_number(d, d.default_value);
    EXPECT_EQ(parsed, value) << field;
  }
  EXPECT_EQ(render_option("shading").default_value, to_string(o.raster.shading));
  EXPECT_EQ(render_option("visibility").default_value, to_string(o.raster.visibility));
  EXPECT_EQ(render_option("cull").default_value, to_string(o.raster.cull));
  EXPECT_EQ(render_option("solver").default_value, radiosity::to_string(o.radiosity.solve.solver));
  EXPECT_EQ(render_option("projection").default_value, to_string(o.wireframe.projection));
  EXPECT_EQ(render_option("method").default_value, enum_name<RenderMethod>(kRenderMethodNames, o.method));
  EXPECT_EQ(render_option("shadows").default_value, o.raster.shadows && o.raytrace.shadows ? "on" : "off");
  EXPECT_EQ(render_method_list(render_option("cull").methods), "raster and raytrace");
  EXPECT_EQ(render_method_list(render_option("max_depth").methods), "raytrace");
  EXPECT_EQ(std::string(parse_option_choice(render_option("solver"), "progressive")), "progressive");
  EXPECT_THROW(parse_option_choice(render_option("solver"), "jacobi"), Error);
  EXPECT_EQ(parse_option_number(render_option("exposure"), "auto"), 0.0);
}

// The table's choices are the enums' own names (util/enum_names.h), in the tables' order, so the
// CLI's help, its checks and the library's parsers list the same values.
TEST(RenderScene, TheTablesChoicesAreTheEnumsNames) {
  EXPECT_EQ(render_option("method").choices, enum_choices(kRenderMethodNames, ", "));
  EXPECT_EQ(render_option("visibility").choices, enum_choices(kVisibilityNames, ", "));
  EXPECT_EQ(render_option("shading").choices, enum_choices(kShadingModeNames, ", "));
  EXPECT_EQ(render_option("depth_test").choices, enum_choices(kDepthTestNames, ", "));
  EXPECT_EQ(render_option("cull").choices, enum_choices(kCullModeNames, ", "));
  EXPECT_EQ(render_option("projection").choices, enum_choices(kProjectionKindNames, ", "));
  EXPECT_EQ(render_option("solver").choices, enum_choices(radiosity::kSolverNames, ", "));
  // Each Choice's help names every one of them.
  for (const OptionDescriptor& d : render_option_descriptors()) {
    if (d.type != OptionType::Choice) continue;
    std::string_view rest = d.choices;
    while (!rest.empty()) {
      const std::size_t comma = rest.find(", ");
      EXPECT_NE(d.help.find(rest.substr(0, comma)), std::string_view::npos) << d.field << ": " << d.help;
      rest = comma == std::string_view::npos ? std::string_view() : rest.substr(comma + 2);
    }
  }
}

TEST(RenderScene, RaytracedRowsAreThoseRowsOfTheWholeImage) {
  const Scene scene = small_scene("glass", 37, 29);
  RayTraceOptions ro;
  ro.keep_depth = true;
  ro.samples = 4;
  const RayTraceFrame whole = render_raytrace(scene, ro);
  RayTracer tracer(scene, ro);
  int next = 0;
  for (const RowRange rows : {RowRange{0, 5}, RowRange{5, 22}, RowRange{22, 0}}) {
    RayTraceFrame part;
    tracer.render_rows(part, rows);
    ASSERT_EQ(part.color.height(), rows.last(29) - rows.begin);
    EXPECT_EQ(part.first_row, next);
    for (int j = 0; j < part.color.height(); ++j) {
      EXPECT_TRUE(std::equal(part.color.row(j), part.color.row(j) + 37, whole.color.row(next + j))) << next + j;
      EXPECT_TRUE(std::equal(part.depth.begin() + j * 37, part.depth.begin() + (j + 1) * 37,
                             whole.depth.begin() + (next + j) * 37));
    }
    next += part.color.height();
  }
  EXPECT_EQ(next, 29);
  // Through the options, as render_scene passes them.
  ro.rows = {10, 12};
  const RayTraceFrame two = render_raytrace(scene, ro);
  ASSERT_EQ(two.color.height(), 2);
  EXPECT_TRUE(std::equal(two.color.row(1), two.color.row(1) + 37, whole.color.row(11)));
  RayTraceFrame bad;
  for (const RowRange rows : {RowRange{5, 5}, RowRange{-1, 3}, RowRange{20, 30}}) {
    try {
      tracer.render_rows(bad, rows);
      ADD_FAILURE() << rows.begin << ".." << rows.end << " accepted";
    } catch (const Error& e) {
      EXPECT_EQ(e.field(), "rows");
    }
  }
}

TEST(RenderScene, BandsAreTheWholeImage) {
  for (const RenderMethod method : {RenderMethod::Raytrace, RenderMethod::Raster}) {
    const Scene scene = small_scene("cornell", 30, 23);
    RenderOptions o;
    o.method = method;
    const RenderResult whole_result = render_scene(scene, o);
    const Image& whole = whole_result.color;
    Image joined(30, 23, Rgba{9, 9, 9, 9});
    int next = 0;
    const RenderResult r = render_scene_rows(scene, o, 7, [&](int first, const Image& band) {
      EXPECT_EQ(first, next);
      EXPECT_EQ(band.height(), std::min(7, 23 - first));
      for (int j = 0; j < band.height(); ++j) std::copy(band.row(j), band.row(j) + 30, joined.row(first + j));
      next += band.height();
    });
    EXPECT_EQ(next, 23);
    EXPECT_TRUE(same_pixels(joined, whole)) << static_cast<int>(method);
    EXPECT_GT(r.triangles, 0u);
    if (method == RenderMethod::Raytrace) {
      EXPECT_EQ(r.raytrace.primary_rays, 30u * 23u);  // all bands'
    } else {
      EXPECT_EQ(r.raster.fragments, whole_result.raster.fragments);  // all bands'
      EXPECT_GT(r.raster.fragments, 0u);
    }
  }
}

TEST(RenderScene, RowsOfEveryMethodAreThoseRowsOfTheWholeImage) {
  const Scene scene = small_scene("cornell", 24, 20);
  for (const RenderMethod method :
       {RenderMethod::Raster, RenderMethod::Raytrace, RenderMethod::Radiosity, RenderMethod::Wireframe}) {
    RenderOptions o;
    o.method = method;
    o.keep_depth = method != RenderMethod::Wireframe;
    o.radiosity.solve.patches.patch_size = 1e6;  // one patch per face: a quick solution
    o.radiosity.solve.hemicube_resolution = 16;
    const RenderResult whole = render_scene(scene, o);
    o.rows = {6, 15};
    const RenderResult part = render_scene(scene, o);
    ASSERT_EQ(part.color.height(), 9) << static_cast<int>(method);
    EXPECT_EQ(part.first_row, 6);
    for (int j = 0; j < 9; ++j) EXPECT_TRUE(std::equal(part.color.row(j), part.color.row(j) + 24, whole.color.row(6 + j)));
    if (o.keep_depth) {
      EXPECT_TRUE(std::equal(part.depth.begin(), part.depth.end(), whole.depth.begin() + 6 * 24, whole.depth.begin() + 15 * 24));
    }
    o.rows = {15, 6};
    EXPECT_THROW(render_scene(scene, o), Error);
  }
}

std::string file_bytes(const std::filesystem::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::ostringstream bytes;
  bytes << in.rdbuf();
  return bytes.str();
}

TEST(RenderScene, AnImageWrittenInBandsHasTheBytesOfTheWholeImage) {
  const Scene scene = small_scene("glass", 33, 21);
  const auto dir = std::filesystem::temp_directory_path() / "softgfx_render_rows_test";
  std::filesystem::create_directories(dir);
  for (const RenderMethod method : {RenderMethod::Raytrace, RenderMethod::Raster}) {
    RenderOptions o;
    o.method = method;
    const Image whole = render_scene(scene, o).color;
    for (const char* ext : {".png", ".ppm"})
      for (const bool srgb : {false, true}) {
        WriteOptions wo;
        wo.srgb = srgb;
        const auto a = dir / (std::string("whole") + ext), b = dir / (std::string("bands") + ext);
        write_image(whole, a.string(), wo);
        SceneRowRenderer renderer(scene, o);
        write_rendered_rows(renderer, b.string(), wo, 4);
        const std::string bytes = file_bytes(a);
        EXPECT_GT(bytes.size(), 33u * 21u);
        EXPECT_EQ(bytes, file_bytes(b)) << ext << " srgb " << srgb << " method " << static_cast<int>(method);
      }
    SceneRowRenderer renderer(scene, o);
    EXPECT_THROW(write_rendered_rows(renderer, (dir / "x.pfm").string(), {}, 4), Error);
  }
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace softgfx
