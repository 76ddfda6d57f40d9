// Fuzz target: the transform expression language (`softgfx transform EXPR`), 2D and 3D terms.
#include <softgfx/math/transform_expr.h>

#include "fuzz_util.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  return softgfx::fuzz::expect_only_errors([&] { softgfx::parse_transform(softgfx::fuzz::as_text(data, size)); });
}
