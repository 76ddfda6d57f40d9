// Pictures as vectors: a frame's visible polygons as an SVG drawing (one <polygon> per visible
// piece, filled and stroked half a pixel wide with its face's flat-shaded colour, back to front), a wireframe's edges as SVG
// <line>s, and hidden-line removal: the edges cut to the parts that no visible piece lies in
// front of (Weiler–Atherton's pieces, visibility/weiler_atherton_visibility.h).
// Invariants: the SVG's viewBox is the image (one user unit per pixel, y down, the raster
// coordinates themselves), so an SVG rasterised at the image's size gives the frame's pixels
// except along edges; colours are the 8-bit codes the PNG of the frame stores (linear, or sRGB
// with `srgb`).  A visible part of an edge is one no piece hides on both of its sides.
#pragma once

#include <span>
#include <string>
#include <vector>

#include <softgfx/image/image.h>
#include <softgfx/render/raster_renderer.h>
#include <softgfx/render/wireframe.h>
#include <softgfx/util/error.h>
#include <softgfx/visibility/weiler_atherton_visibility.h>

namespace softgfx {

struct Scene;
struct Mesh;

// The SVG document of `polygons` (drawn in the order given) on a width × height background.
std::string polygons_svg(std::span<const VectorPolygon> polygons, int width, int height, Rgba background, bool srgb);
// The SVG document of `segments` as <line>s of one pixel's width on a width × height background.
std::string segments_svg(std::span<const ProjectedSegment> segments, int width, int height, Rgba background, bool srgb);

// The parts of `segments` that are not hidden: cut where they cross a piece's boundary, a part is
// hidden when the pieces on both sides of its middle (a hundredth of a pixel away) lie in front
// of it there (their planes' ζ beyond the part's by a relative 1e-5 plus 1e-6).
std::vector<ProjectedSegment> visible_segment_parts(std::span<const ProjectedSegment> segments, const VisibilityInput& in,
                                                    std::span<const VisiblePiece> pieces);

// The projected edges of `mesh` (the scene's world mesh) as the wireframe method draws them under
// `camera`; with options.hidden_lines, only their visible parts, the scene's surfaces rendered
// through the same camera by Weiler–Atherton (with `raster`'s culling and tessellation).
std::vector<ProjectedSegment> wireframe_segments(const Scene& scene, const Mesh& mesh, const Camera& camera, int width,
                                                 int height, const WireframeOptions& options, const RasterOptions& raster);
// The error of a Weiler–Atherton limit hit while removing hidden lines (`e`, about the field
// "visibility"), about --hidden-lines instead: that drawing takes no --visibility.  Other errors
// are returned as they are.
Error hidden_lines_limit_error(const Error& e);
// The segments drawn as the wireframe draws them (Bresenham lines of the pixels under their ends).
Image draw_segments(std::span<const ProjectedSegment> segments, const Camera& camera, int width, int height, Rgba background);

}  // namespace softgfx
