// Fuzz target: scene JSON.  The base directory does not exist, so relative mesh and texture paths
// fail to open (an Io Error) instead of reading files of the machine.
#include <softgfx/scene/scene_json.h>

#include "fuzz_util.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  return softgfx::fuzz::expect_only_errors([&] {
    softgfx::parse_scene(softgfx::fuzz::as_text(data, size), "fuzz.json", "/nonexistent-softgfx-fuzz");
  });
}
