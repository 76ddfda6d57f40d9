// Fuzz target: the PNG reader (libpng under softgfx's checks).  The reader takes a path, so
// each input goes through a scratch file.
#include <softgfx/image/image_io.h>

#include "fuzz_util.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static softgfx::fuzz::ScratchFile file(".png");
  const std::string& path = file.write(data, size);
  return softgfx::fuzz::expect_only_errors([&] { softgfx::read_png(path); });
}
