// SVG drawings rendered with the 2D raster algorithms.  The parser (a one-pass pull reader of the
// XML; pugixml's tree for other text) turns the subset of SVG that simple drawings use into a
// display list: one item per shape, holding its outline as a path in user units, the current
// transformation matrix composed from the nested `transform` attributes, and its resolved style.
// The renderer maps user units to the viewport with the window→viewport transform of the viewBox
// (preserveAspectRatio), flattens curves adaptively, fills with the scan-line fill (non-zero /
// even-odd) and strokes 1-pixel lines with Bresenham and wider ones as filled outlines, everything
// clipped analytically to the canvas and aliased.
//   Elements: svg (nested too), g, a, switch, line, polyline, polygon, rect (rx, ry), circle,
//   ellipse, path (M L H V C S Q T A Z, absolute and relative).  Skipped silently: defs, symbol,
//   title, desc, metadata and foreign-namespace elements; anything else is skipped with a warning.
// Errors (malformed XML, numbers, path data, colours) name the file and line.
#pragma once

#include <cstddef>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include <softgfx/math/mat.h>
#include <softgfx/math/transform2d.h>
#include <softgfx/raster2d/canvas.h>
#include <softgfx/raster2d/path2d.h>
#include <softgfx/raster2d/polygon_fill.h>
#include <softgfx/raster2d/stroke.h>

namespace softgfx {

// Numbers in an SVG file (coordinates, lengths, radii, stroke widths, viewBox, transform
// arguments) are at most this in magnitude, else an Error naming the element and attribute:
// products and sums of a few such numbers stay finite, so nothing downstream overflows.
inline constexpr double kMaxSvgNumber = 1e15;
// Where the transforms put geometry on the canvas lattice: at most this far from the origin (in
// pixels), else an Error naming the element.  Within it every difference of two points is a
// finite double, and the line walk and scan-line fill clip to the canvas before converting to
// integers.
inline constexpr double kMaxSvgLattice = 1e18;

// Bounds that keep any input finite in time and memory (an Error beyond them).
struct SvgLimits {
  std::size_t max_bytes = 64u << 20;          // size of the file
  int max_depth = 256;                        // element nesting
  std::size_t max_elements = 1'000'000;       // elements of any kind
  std::size_t max_path_commands = 5'000'000;  // path segments over the whole drawing
  std::size_t max_points = 20'000'000;        // flattened vertices over the whole drawing
};

struct SvgPaint {
  bool none = true;
  Rgba8 color = kBlack8;
};

struct SvgStyle {
  SvgPaint fill{false, kBlack8};
  SvgPaint stroke{};
  FillRule fill_rule = FillRule::NonZero;
  StrokeStyle stroke_style{};
  double fill_opacity = 1, stroke_opacity = 1, opacity = 1;
};

// A circle or ellipse element's geometry in user units (besides its path of four cubic arcs).
struct SvgEllipse {
  double cx = 0, cy = 0, rx = 0, ry = 0;
};

struct SvgItem {
  Path2 path;      // user units
  // Set for circle and ellipse elements: where the CTM puts them on the pixel lattice unrotated,
  // with integer centre and radii, they are drawn by the midpoint algorithms (svg_render.cpp).
  std::optional<SvgEllipse> ellipse;
  Mat3 ctm = Mat3::identity();
  SvgStyle style;
  bool fillable = true;  // false for <line>, which has no interior
  int line = 0;          // source line, for messages
  std::string_view element;  // the element's name ("path", "rect", ...; a static string), for messages
};

struct SvgDocument {
  std::string name;                 // file name used in messages
  double width = 300, height = 150;  // intrinsic size (CSS px)
  bool has_viewbox = false;
  Rect2 viewbox{0, 0, 300, 150};    // x, y, x + w, y + h
  // preserveAspectRatio: align is "none" or x{Min,Mid,Max}Y{Min,Mid,Max}; slice = "slice".
  std::string align = "xMidYMid";
  bool slice = false;
  std::vector<SvgItem> items;
  std::vector<std::string> warnings;  // one line each, "FILE:LINE: ..." (not prefixed)
  std::size_t elements = 0;           // shapes in the display list's source (drawn or not)
};

SvgDocument parse_svg(std::string_view text, const std::string& name = "<svg>", const SvgLimits& limits = {});
// Reads the file (missing/unreadable: an I/O Error, exit status 1) and parses it.
SvgDocument load_svg(const std::string& path, const SvgLimits& limits = {});

struct SvgRenderOptions {
  int width = 0, height = 0;        // 0: from the document (the other side keeps the aspect ratio)
  Rgba8 background = rgba8(0, 0, 0, 0);
  double tolerance = 0.2;           // flattening tolerance in pixels
};

// The output size the options give for this document (1..16384 each, else an Error).
void svg_output_size(const SvgDocument& doc, const SvgRenderOptions& opt, int& width, int& height);
// The window→viewport transform of a viewBox onto a w × h viewport at the origin under
// preserveAspectRatio: `none` is the transform module's window_viewport, `xMidYMid` meet its
// uniform variant; the other alignments place the uniformly scaled window at the viewport's
// min / mid / max, `slice` scales to cover instead of to fit.
Mat3 svg_viewbox_transform(const Rect2& viewbox, double w, double h, std::string_view align, bool slice);
// The matrix from user units (after the items' CTMs) to canvas pixels (y down, pixel corners at
// integers) for the document's viewBox on a width × height canvas.
Mat3 svg_viewport_matrix(const SvgDocument& doc, int width, int height);

// Draws the display list.  For a circle or ellipse on the lattice, the range check on its
// geometry is made on the item's own centre and radii (`ellipse`), assuming its path is the one
// parse_svg builds from them: a hand-built SvgDocument must keep `ellipse` and `path` consistent.
Canvas render_svg(const SvgDocument& doc, const SvgRenderOptions& opt = {}, const SvgLimits& limits = {});

}  // namespace softgfx
