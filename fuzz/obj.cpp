// Fuzz target: Wavefront OBJ text.  mtllib is not followed (materials are the MTL target's job,
// and a fuzzed path must not open files of the machine).
#include <softgfx/geometry/obj_io.h>

#include "fuzz_util.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  return softgfx::fuzz::expect_only_errors([&] {
    softgfx::ObjReadOptions options;
    options.load_materials = false;
    std::vector<std::string> warnings;
    softgfx::parse_obj(softgfx::fuzz::as_text(data, size), "fuzz.obj", options, &warnings);
  });
}
