// Fuzz target: the spectrum notation SPEC (`softgfx spectrum`, a light's "spectrum"), parsed and
// then integrated against the CIE observer.
#include <softgfx/color/spectrum.h>

#include "fuzz_util.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  return softgfx::fuzz::expect_only_errors(
      [&] { softgfx::colorimetry(softgfx::parse_spectrum_spec(softgfx::fuzz::as_text(data, size), "SPEC")); });
}
