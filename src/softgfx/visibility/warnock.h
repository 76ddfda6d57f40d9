// Warnock's area subdivision (Warnock 1969; the notes' "algoritmi bazați pe subdivizare"): a
// window of the screen is decided at once when it is simple enough, and otherwise cut into four
// quarters.  Relative to a window a polygon is disjoint, surrounding (covers it all), intersecting
// or contained; the window is decided when
//   1. every polygon is disjoint from it: the background;
//   2. only one polygon reaches it (intersecting, contained or surrounding): that polygon where it
//      covers, the background elsewhere;
//   3. a surrounding polygon is in front of every other polygon over the whole window: it fills
//      the window;
//   4. the window is one pixel: the nearest polygon at the pixel centre wins (tested before 3,
//      which at one pixel would always apply).
// Polygons enter as the rasterizer's fan triangles and "covers" means the rasterizer's edge-
// function test at pixel centres, so decided windows agree with it exactly.
// Invariants: every pixel is decided by exactly one window; the depth comparison of case 3 is
// conservative (the planes' extremes over the window, at its corners), so a window is filled only
// if the surrounding polygon is nearest at every pixel of it; the recursion depth is at most
// ⌈log₂ max(width, height)⌉ + 1, kept on an explicit stack.
#pragma once

#include <cstdint>
#include <vector>

#include <softgfx/visibility/visibility.h>

namespace softgfx {

// How a window examined by the subdivision was decided (the cases above), or that it was cut.
enum class WarnockCase : std::uint8_t { Empty, Single, Surrounded, Pixel, Subdivided };

// One window the subdivision examined, in the order examined (for the stage picture of the method,
// render/stage_images.h).
struct WarnockWindow {
  ScreenRect rect;
  WarnockCase decided = WarnockCase::Subdivided;
};

// Writes the visible polygon of every pixel of `in` into `ids` (row-major) and fills the Warnock
// fields of `stats`; with `windows`, also lists every window examined (stats.windows of them).
void warnock_visibility(const VisibilityInput& in, std::vector<std::uint32_t>& ids, VisibilityStats& stats,
                        std::vector<WarnockWindow>* windows);
inline void warnock_visibility(const VisibilityInput& in, std::vector<std::uint32_t>& ids, VisibilityStats& stats) {
  warnock_visibility(in, ids, stats, nullptr);
}

}  // namespace softgfx
