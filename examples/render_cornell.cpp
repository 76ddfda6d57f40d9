// Uses the installed softgfx library: renders the built-in Cornell box with the one entry point
// every front end uses (pipeline/render_scene.h), by radiosity and by the ray tracer, the second
// in bands of rows written straight to the file; checks that the images are lit.
#include <cstdio>
#include <string>

#include <softgfx/image/image_io.h>
#include <softgfx/pipeline/render_scene.h>
#include <softgfx/scene/builtin_scenes.h>

int main(int argc, char** argv) {
  using namespace softgfx;
  const std::string folder = argc > 1 ? argv[1] : ".";
  try {
    const Scene scene = builtin_scene("cornell");
    RenderOptions options;  // every default as documented (render_option_descriptors)
    options.method = RenderMethod::Radiosity;
    options.width = options.height = 128;
    options.radiosity.solve.patches.patch_size = 60;  // scene units (mm)
    const RenderResult radiosity = render_scene(scene, options);
    write_image(radiosity.color, folder + "/cornell-radiosity.png");
    std::printf("radiosity: %zu patches, exposure %.4g\n", radiosity.radiosity->patches, radiosity.radiosity->exposure);

    // The ray tracer, 32 rows at a time: memory for one band, the same bytes as the whole image.
    options.method = RenderMethod::Raytrace;
    options.raytrace.samples = 4;
    SceneRowRenderer rows(scene, options);
    write_rendered_rows(rows, folder + "/cornell-raytrace.png", {}, 32);
    std::printf("raytrace: %llu primary rays\n", static_cast<unsigned long long>(rows.result().raytrace.primary_rays));

    // A centre pixel of the radiosity image is lit (the back wall).
    const Rgba centre = radiosity.color.row(64)[64];
    const bool lit = centre.r > 0.05f && centre.g > 0.05f && centre.b > 0.05f;
    std::printf("lit: %s\n", lit ? "yes" : "no");
    return lit ? 0 : 1;
  } catch (const Error& e) {
    // Errors about one option name its field: e.field() == "samples", ...
    std::fprintf(stderr, "error: %s\n", e.what());
    return e.exit_status();
  }
}
