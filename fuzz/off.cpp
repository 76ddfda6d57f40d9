// Fuzz target: OFF meshes (every [ST][C][N]OFF vertex layout).
#include <softgfx/geometry/off_io.h>

#include "fuzz_util.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  return softgfx::fuzz::expect_only_errors([&] { softgfx::parse_off(softgfx::fuzz::as_text(data, size), "fuzz.off"); });
}
