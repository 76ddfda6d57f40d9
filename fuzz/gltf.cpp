// Fuzz target: glTF 2.0 (JSON with data: buffers, or a .glb container), through tinygltf and the
// accessor checks and node flattening of gltf_io.  External URIs are resolved against a folder
// that does not exist, so they fail as missing files (ErrorKind::Io).
#include <softgfx/geometry/gltf_io.h>

#include "fuzz_util.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  return softgfx::fuzz::expect_only_errors(
      [&] { softgfx::parse_gltf(softgfx::fuzz::as_text(data, size), "fuzz.gltf", "/nonexistent-softgfx-fuzz"); });
}
