// The ray tracer ("metoda Ray-Tracing" of the notes; Whitted, "An Improved Illumination Model for
// Shaded Display", 1980): a primary ray from the eye through each pixel centre, the nearest
// intersection with the scene (one BVH over all its primitives), the local reflection model there
// (shading/reflection.h, the rasterizer's own code), a shadow ray toward every light sample (an
// occluded one contributes nothing), and for materials with `reflect` / `transmit` the mirror and
// the refracted ray (Snell's law with `ior`, the mirror ray instead under total internal
// reflection), recursively up to max_depth:
//   I = I_local + reflect · I(reflected ray) + transmit · I(transmitted ray).
// Beyond the notes (distribution ray tracing, Cook, Porter & Carpenter 1984): `samples` stratified
// rays per pixel, area lights sampled over their rectangle for soft shadows.
// A mesh with baked radiance (MeshShape::baked_radiance: a radiosity display, radiosity/display.h)
// is not lit: a hit shows its vertex radiance interpolated over the triangle, plus the mirror and
// refracted rays of its material (Wallace, Cohen & Greenberg's two-pass method, 1987, in its
// simplest form: the diffuse light from the radiosity solution, the specular from the ray tracer).
// Invariants: every random number is a function of (pixel, sample, bounce, light), so the image
// is identical for any thread count; with samples = 1 the primary ray goes exactly through the
// pixel centre; primary rays count only hits with near ≤ z_v ≤ far.
#pragma once

#include <cstdint>
#include <functional>
#include <memory>
#include <vector>

#include <softgfx/image/image.h>
#include <softgfx/shading/cull.h>
#include <softgfx/trace/bvh.h>

namespace softgfx {

struct Scene;

struct RayTraceOptions {
  int width = 0, height = 0;  // image size; 0 = the scene's
  int max_depth = 5;          // secondary-ray recursion; 0 = primary rays with direct light only
  bool shadows = true;        // shadow rays (off: every light reaches every surface facing it)
  int samples = 1;            // primary rays per pixel (1 = through the centre; more = stratified)
  int threads = 0;            // 0 = all hardware threads
  CullMode cull = CullMode::Auto;  // back-face culling of primary rays (as the rasterizer's)
  // Area lights: shadow rays per shading point, spread stratified over the rectangle (a light's
  // own `samples`² when 0).
  int area_samples = 0;
  // Weight the transmitted ray by the Fresnel reflectance F of the interface: transmit·((1 − F)·I_t
  // + F·I_r).  Off by default: the contract's sum is transmit·I_t.
  bool fresnel = false;
  bool keep_depth = false;  // keep the view depth z_v per pixel (RayTraceFrame::depth)
  // Only these rows of the image (image.h): the frame has end − begin rows, each equal to that
  // row of the whole image (every ray is a function of the pixel's place in the whole image).
  RowRange rows;
  trace::BvhConfig bvh;
  // Primary rays from Camera::ray_through per pixel and sample, in the general per-sample loop:
  // the scalar twin of the default path (rays made incrementally a tile row at a time, shading
  // only hits), which gives the identical image; tests compare the two.
  bool reference_primary_rays = false;
  // Every ray through the binary BVH, its leaves' triangles tested one at a time: the scalar twin
  // of the default traversal (4-wide BVH, four triangles at a time), which gives the identical
  // hits and image; tests compare the two.
  bool reference_traversal = false;
  // Called as tiles finish with the number of pixels just done (width × height per frame in
  // all), concurrently from the worker threads: it must be thread-safe (ProgressBar::add is).
  std::function<void(std::size_t)> progress;
};

struct RayTraceStats {
  double bvh_build_ms = 0;  // the BVH alone (tessellation and the rest of the preparation excluded)
  std::size_t bvh_nodes = 0, bvh_leaves = 0;
  int bvh_depth = 0;
  std::size_t primitives = 0;  // in the BVH
  std::size_t triangles = 0;   // of which triangles
  // Rays of the last frame.
  std::uint64_t primary_rays = 0, shadow_rays = 0, secondary_rays = 0;
  std::uint64_t batched_hits = 0;  // primary hits shaded eight at a time (trace/batch_shading.h)
  int threads = 0;
  int tiles = 0;
  std::uint64_t rays() const { return primary_rays + shadow_rays + secondary_rays; }
};

struct RayTraceFrame {
  Image color;               // linear RGBA; alpha 1 where a primary ray hit something
  std::vector<float> depth;  // with keep_depth: z_v per pixel, row 0 at the top, +inf where nothing is hit
  int first_row = 0;         // the image row of the frame's row 0 (RayTraceOptions::rows)
};

// Prepares a scene once (tessellation of meshes and patches, the BVH: the "build" time) and
// renders it as often as asked.
class RayTracer {
 public:
  RayTracer(const Scene& scene, const RayTraceOptions& options);
  ~RayTracer();
  RayTracer(RayTracer&&) noexcept;
  RayTracer& operator=(RayTracer&&) noexcept;

  void render(RayTraceFrame& frame);
  RayTraceFrame render();
  // The frame of other rows than options.rows, with the same preparation (rendering an image in
  // bands builds the BVH once).  An Error unless 0 ≤ begin < end ≤ height (end 0: the bottom).
  void render_rows(RayTraceFrame& frame, RowRange rows);
  const RayTraceStats& stats() const;
  int width() const;
  int height() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

// One frame: RayTracer(scene, options).render(), its statistics in *stats when given.
RayTraceFrame render_raytrace(const Scene& scene, const RayTraceOptions& options, RayTraceStats* stats = nullptr);

}  // namespace softgfx
