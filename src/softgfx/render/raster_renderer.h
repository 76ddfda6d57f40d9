// The z-buffer raster renderer: the classical pipeline of the notes, multi-threaded.
//   scene → tessellation (world-space triangles with vertex normals)
//         → geometry stage (world → view → clip, back-face culling, clipping, projection: the
//           screen-space polygon list, geometry_stage.h)
//         → binning into screen tiles (64 × 64 pixels)
//         → per tile, in parallel: rasterization with edge functions (rasterizer.h) into a
//           tile-local z-buffer and colour buffer, shading flat / Gouraud / Phong / hybrid
//           (shading.h), textures (texture.h), shadow maps (shadow_map.h)
//         → the image and, on request, the view depths.
// The visibility method is a choice (RasterOptions::visibility, visibility.h): the z-buffer
// decides while drawing; the A-buffer keeps per-pixel fragment lists per tile; painter's, BSP,
// scan-line and Warnock first write an id buffer of visible polygons, which the tiles then shade
// with the z-buffer's own programs ("visibility separate from shading").
// RasterOptions::rows renders a range of rows only (band by band into a streamed file, or one
// piece per machine): the tiles cover just those rows, and the frame equals those rows of the
// whole frame.
// Invariants: the image and depths are identical for any thread count, band height and row range
// (tiles are independent and each draws its triangles in scene order); every pixel whose centre a
// visible triangle covers is written once per frame; every method shades a visible polygon with
// the same code, so opaque scenes render the same under all six.
// Files: raster_renderer.cpp (preparation, frame loop), raster_layout.cpp (meshes, vertex
// attributes), raster_setup.cpp (set-up, program choice, binning), fragment_programs.cpp,
// abuffer_pass.cpp, tile_resolve.cpp; their shared internals in render/detail/.
#pragma once

#include <cstddef>
#include <functional>
#include <memory>
#include <span>
#include <string>
#include <vector>

#include <softgfx/image/image.h>
#include <softgfx/raster/zbuffer.h>
#include <softgfx/shading/cull.h>
#include <softgfx/util/enum_names.h>
#include <softgfx/visibility/visibility.h>

namespace softgfx {

struct Scene;
struct StageImage;
struct VisiblePiece;
class Camera;
enum class RasterStage;
enum class StageFormat;

// Where lighting is evaluated (the contract's --shading flat|gouraud|phong, plus hybrid).
enum class ShadingMode {
  Flat,     // once per face, at its centroid with the face normal
  Gouraud,  // at the vertices, intensities interpolated along edges and spans
  Phong,    // normals interpolated and renormalised per pixel, the model evaluated per pixel
  Hybrid,   // Gouraud on flat regions, Phong on curved ones (RasterOptions::hybrid_crease_deg)
};
inline constexpr EnumName<ShadingMode> kShadingModeNames[] = {
    {ShadingMode::Flat, "flat"}, {ShadingMode::Gouraud, "gouraud"}, {ShadingMode::Phong, "phong"}, {ShadingMode::Hybrid, "hybrid"}};
// A name of kShadingModeNames; anything else is an Error about the field `what`
// ("<what>: unknown shading 'x' (expected flat, gouraud, phong or hybrid)").
ShadingMode parse_shading_mode(const std::string& text, const std::string& what = "shading");
const char* to_string(ShadingMode m);
// A name of kCullModeNames (cull.h): "auto", "on", "off".
CullMode parse_cull_mode(const std::string& text, const std::string& what = "cull");
const char* to_string(CullMode m);

struct RasterOptions {
  int width = 0, height = 0;  // image size; 0 = the scene's
  ShadingMode shading = ShadingMode::Phong;
  CullMode cull = CullMode::Auto;
  DepthTest depth_test = DepthTest::Less;
  int threads = 0;  // 0 = all hardware threads
  // The visible-surface method (visibility.h).  Methods other than the z-buffer accept neither
  // depth_in / color_in nor a depth test other than Less (those are z-buffer features).
  Visibility visibility = Visibility::ZBuffer;
  // A-buffer: fragments kept per pixel (1 … 65535); beyond it the farthest are dropped.
  int abuffer_max_fragments = 64;
  // Render the image in horizontal bands of this many rows (rounded up to whole tiles), each band
  // binning only the polygons that reach it: bounds the binning memory for huge scenes, as the
  // notes' z-buffer in strips.  0 = the whole image at once.  Same image either way.
  int band_height = 0;
  // Render only rows [rows.begin, rows.end) of the image (RowRange, image.h; end 0 = to the
  // bottom): the frame has end − begin rows, byte for byte those rows of the whole frame, for every
  // method and option.  The tiles cover only those rows (rounded out to whole 64-row tiles) and
  // bin only the polygons that reach them, so an image rendered as N ranges costs about one frame
  // plus N − 1 geometry stages (and, for painter's, scan-line and Warnock, N − 1 visibility
  // passes, which decide the whole image).  depth_in and color_in stay whole-image inputs (the
  // rows are read from them).  Invalid ranges are Errors about the field "rows".
  RowRange rows;

  // Shadows from point, spot and directional lights (and area lights at their centre) by shadow
  // maps: a depth image rendered from each light (a cube of six faces for point and area lights
  // and for spots wider than 60°).  They depend on the scene only, so they are rendered once, when
  // the renderer prepares the scene.
  bool shadows = true;
  // Texels per side of each map (of each cube face), at most: lowered to 4 × the image's longer
  // side (not below 256) and so that all maps together fit kShadowTexelBudget (shadow_map.h).
  int shadow_resolution = 2048;
  // Against shadow acne: the lookup point is moved along the surface normal by shadow_bias
  // texels of the map (normal offset) and compared with a tolerance of shadow_bias texels.
  double shadow_bias = 1.5;

  // Hybrid shading: a triangle whose vertex normals differ from its face normal by more than
  // this angle (degrees) is curved and gets Phong shading; the others Gouraud.
  double hybrid_crease_deg = 5.0;
  // Tessellation of analytic shapes (spheres, patches, the teapot): 0 = the defaults.
  int sphere_segments = 0;
  int patch_steps = 0;

  // Keep the view depths z_v of the result (RasterFrame::depth), for --depth-out.
  bool keep_depth = false;
  // --depth-in: draw the scene into an earlier result instead of the background: view depths z_v
  // (row 0 at the top, +∞ where empty, as --depth-out writes them) and, optionally, the colours of
  // that image.  Both must have the whole image's size (also when `rows` renders a part of it).
  // Not owned; must outlive render().
  const std::vector<float>* depth_in = nullptr;
  const Image* color_in = nullptr;
  // Render through this camera instead of the scene's (a wireframe projection's, for hidden-line
  // removal).  Not owned; must outlive the renderer's construction.
  const Camera* camera = nullptr;

  // Sort-last rendering, one share of the scene per process: of the tessellated scene's T
  // triangles in scene order only share s of `shares`, [⌊s·T/shares⌋, ⌊(s+1)·T/shares⌋), is drawn,
  // and only it is prepared (render/detail/draw_share.h).  The camera's fit (from the scene's
  // bounds), the vertex normals (a mesh's, from every face around a vertex) and the shadow maps
  // are still the whole scene's, so a pixel where the share's nearest triangle is the whole
  // scene's nearest gets the whole frame's colour, bit for bit.  z-buffer only.
  int share = 0, shares = 1;
  // With shares > 1 and shadows: each share renders its shadow maps from its own triangles and
  // this turns each map face's depth keys (resolution² floats, nearer = larger) into the
  // per-texel maximum over every share's — a shadow map is a z-buffer from the light, so the
  // maximum is the whole scene's map, exactly.  Every share calls it for the same faces in the
  // same order.  Without it, the whole scene is prepared for the shadow maps, then cut to the share.
  std::function<void(std::span<float>)> merge_shadow_keys;
  // Keep the z-buffer's keys (RasterFrame::depth_keys): what the depth test compared, so that
  // frames of shares composite exactly as one z-buffer would have decided.
  bool keep_depth_keys = false;
};

// A visible polygon of a frame as a vector drawing shows it (render/vector_drawing.h): its outline
// in raster coordinates (pixels, x right, y down) and its face's flat-shaded colour (the
// `--shading flat` colour: the model once at the source triangle's centroid with the face
// normal; without textures and shadows, which vary over a face).
struct VectorPolygon {
  std::vector<Vec2> outline;
  Rgba color;
  std::uint32_t id = 0;  // the polygon's id in the frame (visibility.h)
};

// What a frame did (the same for any thread count).  With RasterOptions::rows, the pixel counts
// (fragments; the A-buffer's fragments, dropped, translucent) are the range's own and add up over
// the ranges of an image; the geometry figures (triangles … polygons) are the whole view's, and
// rasterized counts the triangles that reach the range.
struct RasterStats {
  std::size_t triangles = 0;   // after tessellation
  std::size_t culled = 0;      // back faces removed
  std::size_t outside = 0;     // wholly outside the view volume
  std::size_t clipped = 0;     // clipped against near / far / the guard band
  std::size_t polygons = 0;    // in the screen-space polygon list
  std::size_t rasterized = 0;  // triangles that reached the rasterizer (after fan triangulation)
  std::size_t fragments = 0;   // pixels that passed the depth test (overdraw included)
  std::size_t shadow_maps = 0; // shadow-map faces rendered
  int shadow_resolution = 0;   // texels per side of each face after the budget (shadow_map.h)
  int tiles = 0;
  int bands = 0;
  int threads = 0;
  // Wall-clock milliseconds of the frame's phases: the geometry stage, setup and binning, the tiles,
  // and an id-buffer method's visibility pass (before the tiles).
  double geometry_ms = 0, binning_ms = 0, tiles_ms = 0, visibility_ms = 0;
  VisibilityStats visibility;  // the method's own figures
};

// The rows RasterOptions::rows asked for (the whole image by default): row 0 is image row
// rows.begin.
struct RasterFrame {
  Image color;               // linear RGBA, alpha 1 where something was drawn (or color_in's)
  std::vector<float> depth;  // with keep_depth: view z_v per pixel, row 0 at the top, +∞ where empty
  // With keep_depth_keys: the z-buffer's key per pixel (DepthKey, raster/zbuffer.h: larger is
  // nearer, kEmptyDepth where empty), row 0 at the top.
  std::vector<float> depth_keys;
  int width() const { return color.width(); }
  int height() const { return color.height(); }
};

// Prepares a scene once (tessellation, world-space float copies, materials, lights, textures:
// the "build" time) and renders it as often as asked.  Options are fixed at construction.
class RasterRenderer {
 public:
  RasterRenderer(const Scene& scene, const RasterOptions& options);
  ~RasterRenderer();
  RasterRenderer(RasterRenderer&&) noexcept;
  RasterRenderer& operator=(RasterRenderer&&) noexcept;

  // Renders one frame into `frame`, reusing its storage when the size matches.
  void render(RasterFrame& frame);
  RasterFrame render();
  // Renders rows [begin, end) of the image (as RasterOptions::rows) with the scene as prepared, and
  // keeps that range for later frames: an image in bands is prepared (shadow maps, BSP) only once.
  void render_rows(RasterFrame& frame, RowRange rows);

  // Renders one frame of the whole image and returns what one stage of it saw instead of the shaded
  // image (stage_images.h, which defines the types); stats() are that frame's.
  StageImage render_stage(RasterStage stage, StageFormat format);

  // The last frame's visible polygons back to front: under Weiler–Atherton its exact visible
  // pieces; under the other methods every polygon of the screen-space list, whole, sorted by its
  // farthest depth (farthest first; scene order on ties), which is exact only where that order
  // is a painting order (no cyclic overlaps, no interpenetration).
  std::vector<VectorPolygon> vector_polygons() const;
  // Weiler–Atherton: the last frame's screen-space polygons and visible pieces (empty otherwise).
  const VisibilityInput& visibility_input() const;
  const std::vector<VisiblePiece>& visible_pieces() const;
  bool perspective() const;  // the frame's projection

  const RasterStats& stats() const;      // of the last frame
  std::size_t triangle_count() const;    // after tessellation
  // Bytes of the world-space geometry kept for drawing (positions, normals, uvs, colours, index
  // triangles and per-triangle data): with shares > 1, only the share's.
  std::size_t geometry_bytes() const;
  int width() const;
  int height() const;                    // of the whole image (a frame has options.rows' rows)

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

// One frame: RasterRenderer(scene, options).render().
RasterFrame render_raster(const Scene& scene, const RasterOptions& options);

}  // namespace softgfx
