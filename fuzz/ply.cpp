// Fuzz target: PLY meshes, ASCII and both binary byte orders.
#include <softgfx/geometry/ply_io.h>

#include "fuzz_util.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  return softgfx::fuzz::expect_only_errors([&] { softgfx::parse_ply(softgfx::fuzz::as_text(data, size), "fuzz.ply"); });
}
