// Fuzz target: STL meshes, ASCII and binary (the size rule deciding between them).
#include <softgfx/geometry/stl_io.h>

#include "fuzz_util.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  return softgfx::fuzz::expect_only_errors([&] { softgfx::parse_stl(softgfx::fuzz::as_text(data, size), "fuzz.stl"); });
}
