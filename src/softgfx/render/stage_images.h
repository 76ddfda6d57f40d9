// The raster pipeline's stages as pictures: what one stage sees, drawn from the data the stage
// already computes (the geometry stage's polygon list, the z-buffer, the shadow maps, and the
// visibility methods' own records: Warnock's windows, the painter's order, the BSP tree, the
// A-buffer's lists), for teaching how the stages and the six visibility methods differ.
// Invariants: a stage picture comes from one ordinary frame of the whole image (the same
// statistics); the overdraw replays the z-buffer's own triangles, order and depth test, so its
// counts add up to RasterStats::fragments; every value mapped onto a colour is also returned as
// data (StageImage::values), so a picture can be checked number by number.
#pragma once

#include <cstddef>
#include <optional>
#include <string>
#include <vector>

#include <softgfx/color/color.h>
#include <softgfx/image/image.h>
#include <softgfx/render/raster_renderer.h>
#include <softgfx/util/enum_names.h>
#include <softgfx/visibility/visibility.h>
#include <softgfx/visibility/warnock.h>

namespace softgfx {

// A stage picture is made of the whole image at once: at most this many pixels (4096²).
inline constexpr long long kMaxStagePixels = 4096LL * 4096LL;

// The stages a picture can show (the CLI's render --stage NAME).
enum class RasterStage { Depth, Normals, ShadowMap, Clip, Overdraw, Warnock, Painter, Bsp, ABufferCount };
inline constexpr EnumName<RasterStage> kRasterStageNames[] = {
    {RasterStage::Depth, "depth"},       {RasterStage::Normals, "normals"},   {RasterStage::ShadowMap, "shadow-map"},
    {RasterStage::Clip, "clip"},         {RasterStage::Overdraw, "overdraw"}, {RasterStage::Warnock, "warnock"},
    {RasterStage::Painter, "painter"},   {RasterStage::Bsp, "bsp"},           {RasterStage::ABufferCount, "abuffer-count"}};
// A name of kRasterStageNames; anything else is an Error about the field `what`.
RasterStage parse_raster_stage(const std::string& text, const std::string& what = "stage");
const char* to_string(RasterStage s);

// A picture (an image) or, for the BSP tree, also a diagram of the tree (SVG).
enum class StageFormat { Image, Svg };

// The visibility method a stage belongs to (Warnock's windows need Warnock's method, the overdraw
// the z-buffer, ...), or none when every method has it.
std::optional<Visibility> stage_visibility(RasterStage stage);
// Whether the stage can be drawn as `format` (only the BSP tree has an SVG diagram).
bool stage_supports(RasterStage stage, StageFormat format);
// The raster options a stage renders with: `options` with what the stage needs switched on (the
// view depths for `depth`; for `normals` under Gouraud shading, Phong's interpolated normals).
RasterOptions stage_raster_options(RasterOptions options, RasterStage stage);

struct StageImage {
  RasterStage stage = RasterStage::Depth;
  Image image;  // linear RGB, alpha 1: what the PNG shows (for Svg too: the BSP nodes' picture)
  std::string svg;  // StageFormat::Svg: the diagram
  // Per pixel of `image` (row-major) the quantity shown, NaN where there is none: depth z_v (depth),
  // depth along the light's axis (shadow-map), fragments (overdraw, abuffer-count), the position
  // in the painting order (painter), the BSP node (bsp), the deciding case of Warnock's window
  // (warnock: WarnockCase), 1 on an outline of a triangle the geometry stage passed on whole and 2
  // on one the clipper made (clip); empty for normals.
  std::vector<float> values;
  double min = 0, max = 0;  // the range of `values` mapped onto colours (over the pixels that have one)
  // What was drawn: polygons (clip), windows (warnock), pieces (painter), nodes (bsp), faces
  // (shadow-map), and of them the marked ones: made by the clipper, split, ...
  std::size_t items = 0, marked = 0;
  std::vector<WarnockWindow> windows;  // warnock: every window examined, in order
  std::string legend;  // one line: what the picture shows and how values map onto colours
};

// The heat map of the overdraw and A-buffer pictures: t ∈ [0, 1] through black (0), red (1/3),
// yellow (2/3) to white (1); count c of a picture whose largest is m shows heat(c / m).
Color heat_color(double t);

}  // namespace softgfx
