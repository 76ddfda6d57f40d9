// Fuzz target: the Netpbm reader (P6/P3 pixmaps, P5/P2 graymaps, maxval up to 65535).  The
// reader takes a path, so each input goes through a scratch file.
#include <softgfx/image/image_io.h>

#include "fuzz_util.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static softgfx::fuzz::ScratchFile file(".ppm");
  const std::string& path = file.write(data, size);
  return softgfx::fuzz::expect_only_errors([&] { softgfx::read_ppm(path); });
}
