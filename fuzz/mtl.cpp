// Fuzz target: Wavefront MTL material libraries.
#include <softgfx/geometry/mtl_io.h>

#include "fuzz_util.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  return softgfx::fuzz::expect_only_errors([&] { softgfx::parse_mtl(softgfx::fuzz::as_text(data, size), "fuzz.mtl"); });
}
