// Fuzz target: SVG, parsed and rendered onto a small canvas (the geometry's conversion to pixel
// coordinates is where huge or non-finite numbers would overflow).
#include <softgfx/raster2d/svg.h>

#include "fuzz_util.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  return softgfx::fuzz::expect_only_errors([&] {
    const softgfx::SvgDocument doc = softgfx::parse_svg(softgfx::fuzz::as_text(data, size), "fuzz.svg");
    softgfx::SvgRenderOptions options;
    options.width = 32;  // the other side follows the aspect ratio (at most 16384)
    softgfx::render_svg(doc, options);
  });
}
