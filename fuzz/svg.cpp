// Fuzz target: SVG, parsed and rendered onto a small canvas (the geometry's conversion to pixel
// coordinates is where huge or non-finite numbers would overflow); and parse_svg's two element
// sources compared: wherever the pull reader of the XML subset reads the text, pugixml's tree must
// read the same document, and where the pull reader rejects it, the tree must too (else abort).
#include <cstdlib>
#include <optional>

#include <softgfx/raster2d/svg.h>
#include <softgfx/raster2d/svg_parse_paths.h>

#include "fuzz_util.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view text = softgfx::fuzz::as_text(data, size);
  std::optional<softgfx::SvgDocument> streamed, tree;
  bool stream_error = false;
  try {
    streamed = softgfx::parse_svg_streaming(text, "fuzz.svg");
  } catch (const softgfx::Error&) {
    stream_error = true;
  }
  try {
    tree = softgfx::parse_svg_tree(text, "fuzz.svg");
  } catch (const softgfx::Error&) {
  }
  if (streamed && (!tree || !softgfx::svg_documents_equal(*streamed, *tree))) std::abort();
  if (stream_error && tree) std::abort();
  return softgfx::fuzz::expect_only_errors([&] {
    const softgfx::SvgDocument doc = softgfx::parse_svg(text, "fuzz.svg");
    softgfx::SvgRenderOptions options;
    options.width = 32;  // the other side follows the aspect ratio (at most 16384)
    softgfx::render_svg(doc, options);
  });
}
