// Fuzz target: the PFM reader, as an image ("PF" or "Pf") and as a one-channel map (the depth
// maps read back by the tests and tools).  The reader takes a path, so each input goes through
// a scratch file.
#include <softgfx/image/image_io.h>

#include "fuzz_util.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static softgfx::fuzz::ScratchFile file(".pfm");
  const std::string& path = file.write(data, size);
  softgfx::fuzz::expect_only_errors([&] { softgfx::read_pfm(path); });
  return softgfx::fuzz::expect_only_errors([&] {
    int width = 0, height = 0;
    softgfx::read_pfm_gray(path, width, height);
  });
}
