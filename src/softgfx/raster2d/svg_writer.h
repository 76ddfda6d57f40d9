// The vector form of a Picture (picture.h): an SVG 1.1 document of the picture's size (width,
// height and viewBox "0 0 W H", one user unit per canvas pixel, y down), one element per item in
// drawing order — rect, line, polygon, circle, ellipse, polyline, text (XML-escaped) — each with
// class = the item's role; the lattice points become one rect filled with a pattern.
// Invariants: canvas point (x, y) (y up, pixel centres at integers) is SVG point
// (x + ½, H − ½ − y), so a raster pixel and its SVG square cover the same place.
#pragma once

#include <cstddef>
#include <string>
#include <string_view>

#include <softgfx/raster2d/picture.h>

namespace softgfx {

// `<`, `>`, `&`, `"` and `'` as entities; other characters below 0x20 (not XML text) as '?'.
std::string xml_escape(std::string_view text);

// At most this many elements in one SVG picture (an Error beyond: the picture is then better
// written as PNG); a teaching view of 10^7 chosen pixels merges runs of a row into one rect.
inline constexpr std::size_t kMaxSvgElements = 2'000'000;

std::string picture_svg(const Picture& picture);

}  // namespace softgfx
