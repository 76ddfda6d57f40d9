// Linked at -O0 with raster/zbuffer.cpp before raster2d/lines.cpp (see CMakeLists.txt): when a
// render type shares a name with a raster2d one, the linker resolves lines.cpp's calls to the
// render type's inline members and the closed 1×1 rectangle [0,0]×[0,0] reads as empty.
#include <cstdio>

#include <softgfx/raster2d/lines.h>

int main() {
  // The line (0,0)→(3,0) meets the single pixel (0,0) at step 0 only.
  const auto steps = softgfx::clip_bresenham_steps({0, 0}, {3, 0}, {0, 0, 0, 0});
  if (!steps || steps->first != 0 || steps->last != 0) {
    std::fprintf(stderr, "odr_probe: clip_bresenham_steps((0,0), (3,0), [0,0]x[0,0]) = %s; expected steps 0..0"
                 " (an inline member of another type of the same name was linked in?)\n",
                 steps ? "a different range" : "none");
    return 1;
  }
  std::puts("odr_probe: ok");
  return 0;
}
