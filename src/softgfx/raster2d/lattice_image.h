// Pictures of lattice results: the plain image (one image pixel per lattice point, lattice y
// growing upward, image row H−1−(y − ymin)) and the enlarged teaching view (K×K image pixels per
// lattice point, the pixel grid, the lattice points and the ideal primitive drawn over the chosen
// pixels, so the reader sees why each pixel was chosen).
#pragma once

#include <optional>
#include <vector>

#include <softgfx/image/image.h>
#include <softgfx/math/vec.h>
#include <softgfx/raster2d/canvas.h>
#include <softgfx/raster2d/picture.h>
#include <softgfx/raster2d/pixel.h>
#include <softgfx/raster2d/step_marks.h>

namespace softgfx {

// The part of the lattice an image shows: the bounding box of the pixels, or, with `size`
// (W×H), the origin-based rectangle [0, W−1] × [0, H−1].  An empty result without a size shows
// the origin.
struct LatticeSize {
  int width = 0, height = 0;
};
LatticeRect image_region(const PixelList& pixels, std::optional<LatticeSize> size = std::nullopt);

// "WxH" (1..16384 each) for --size; `what` names the option in errors.
LatticeSize parse_lattice_size(const std::string& text, const std::string& what);
// "X0,Y0,X1,Y1" for --view: the lattice rectangle [X0, X1] × [Y0, Y1], integers at most 10^6 in
// magnitude, X0 ≤ X1 and Y0 ≤ Y1.
LatticeRect parse_lattice_view(const std::string& text, const std::string& what);

// One image pixel per lattice point of `region`: `on` where a pixel of the list lies, `off`
// elsewhere (pixels outside the region are left out).  Errors for regions beyond 16384².
// Pictures are 8-bit canvases (4 bytes per pixel; lattice row 0 at the bottom of the image)
// for the writers to stream to a file.
Canvas lattice_image(const PixelList& pixels, const LatticeRect& region, Rgba8 on = kWhite8, Rgba8 off = kBlack8);
// The same picture as a display list (for SVG): background `off`, each run of pixels along a row
// one rectangle in `on`.
Picture lattice_picture(const PixelList& pixels, const LatticeRect& region, Rgba8 on = kWhite8, Rgba8 off = kBlack8);

// The ideal (continuous) primitives a teaching view overlays, in lattice coordinates.
struct IdealShape {
  enum class Kind { Segment, Circle, Ellipse, Polygon };
  Kind kind = Kind::Segment;
  std::vector<Vec2> points;  // Segment: 2 points; Polygon: the closed vertex loop
  Vec2 centre{};
  double rx = 0, ry = 0;     // Circle: rx = ry = R; Ellipse: semi-axes

  static IdealShape segment(Vec2 a, Vec2 b) { return {Kind::Segment, {a, b}, {}, 0, 0}; }
  static IdealShape circle(Vec2 c, double r) { return {Kind::Circle, {}, c, r, r}; }
  static IdealShape ellipse(Vec2 c, double a, double b) { return {Kind::Ellipse, {}, c, a, b}; }
  static IdealShape polygon(std::vector<Vec2> pts) { return {Kind::Polygon, std::move(pts), {}, 0, 0}; }
};

inline constexpr int kMaxZoom = 1024;

// The teaching view of `region` at K×K image pixels per lattice point (1 ≤ K ≤ 1024; the image
// must stay within 16384² or it is an Error): white background, chosen pixels as blue cells, a
// grey grid on the cell borders (K ≥ 4), the lattice points as dots (K ≥ 8), the axes x = 0 and
// y = 0 where visible, and the ideal primitives in red on top.
Canvas teaching_view(const PixelList& pixels, const LatticeRect& region, int zoom,
                    const std::vector<IdealShape>& ideal);

// The region a teaching view frames: the pixels' bounding box and the whole ideal shapes (a
// segment's end points, a circle's or ellipse's extent, a polygon's vertices), widened by
// `margin` lattice points on every side.
LatticeRect teaching_region(const PixelList& pixels, const std::vector<IdealShape>& ideal, int margin = 1);

// What a teaching view adds around and over the cells.
struct TeachingOptions {
  bool labels = false;     // the lattice coordinates along the bottom and left edges
  bool legend = false;     // a band below saying what each colour and mark means
  std::vector<StepMark> steps;  // marks of the algorithm's steps (step_marks.h)
  bool numbers = false;    // each step's number in its pixel's cell
  bool midpoints = false;  // each step's tested midpoint as a green dot
  std::string ideal_name;  // the legend's word for the first ideal shape ("ideal line"); "" by kind
};

// The teaching view as a display list: exactly teaching_view's picture with default options;
// labels and legend add margins (left, bottom) around the cells.  The size check (16384²) comes
// before anything is built.
Picture teaching_picture(const PixelList& pixels, const LatticeRect& region, int zoom,
                         const std::vector<IdealShape>& ideal, const TeachingOptions& options = {});

}  // namespace softgfx
