// Scan-line visible-surface determination (Wylie, Romney, Evans & Erdahl 1967; Watkins 1970;
// "alg. scan-line" in the notes): the image is built row by row.  An edge table lists every
// polygon by the first row it reaches; the active polygon list holds those that cross the current
// row; their edge crossings on the row, sorted by x, form the active edge list.  Walking the row
// left to right, each crossing flips its polygon's in/out flag; between two crossings the
// polygons "in" are known: none leaves the background, one is visible on the whole span, and
// where several overlap their depths (the planes' ζ, incrementally along the span) are compared
// per pixel, as Watkins does where spans intersect.
// Polygons enter as the rasterizer's fan triangles, and a crossing is computed exactly from the
// integer edge functions, so a span covers exactly the pixel centres the rasterizer would draw.
// Invariants: each pixel is decided once, by the nearest polygon covering its centre (the first
// in scene order on exact ties, as the z-buffer's `less`); rows are independent.
#pragma once

#include <cstdint>
#include <vector>

#include <softgfx/visibility/visibility.h>

namespace softgfx {

// Writes the visible polygon of every pixel of `in` into `ids` (row-major) and fills the
// scan-line fields of `stats`.
void scanline_visibility(const VisibilityInput& in, std::vector<std::uint32_t>& ids, VisibilityStats& stats);

}  // namespace softgfx
