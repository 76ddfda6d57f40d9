#include <softgfx/render/raster_renderer.h>

#include <algorithm>
#include <bit>
#include <chrono>
#include <cmath>
#include <cstdint>

#include <softgfx/math/angle.h>
#include <softgfx/math/camera.h>
#include <softgfx/raster/detail/depth_lanes.h>
#include <softgfx/raster/detail/rasterize.h>
#include <softgfx/raster/detail/simd.h>
#include <softgfx/raster/detail/tile_binner.h>
#include <softgfx/raster/geometry_stage.h>
#include <softgfx/raster/rasterizer.h>
#include <softgfx/raster/shadow_map.h>
#include <softgfx/scene/scene.h>
#include <softgfx/scene/tessellate.h>
#include <softgfx/shading/shading.h>
#include <softgfx/shading/texture.h>
#include <softgfx/util/error.h>
#include <softgfx/util/parallel.h>
#include <softgfx/visibility/abuffer.h>
#include <softgfx/visibility/bsp_tree.h>
#include <softgfx/visibility/painters.h>
#include <softgfx/visibility/scanline_visibility.h>
#include <softgfx/visibility/warnock.h>

namespace softgfx {

namespace {

// The fragment programs, chosen per triangle (never per pixel).
enum class Program : std::uint8_t {
  Constant,  // flat, untextured, unshadowed: one colour
  Gouraud,   // interpolated colour
  Terms,     // flat or Gouraud with textures or shadows: interpolated (D, S) per light group
  Phong,     // per-pixel model
};

// Where each kind of vertex attribute sits in a vertex's attribute array (−1: absent).  The
// attributes that depend on the side of the surface (colour, terms, normal) come first; when some
// surface is seen from both sides they are followed by a second copy for the back side (normal
// reversed), at `back` floats further on, and a back-facing polygon reads that copy.
struct Layout {
  int count = 0;
  int color = -1;     // 3: Gouraud colour
  int terms = -1;     // 6 per light group: (D, S), Gouraud with textures or shadows
  int normal = -1;    // 3: Phong / hybrid
  int back = 0;       // offset of the back side's copy (0: one side only)
  int position = -1;  // 3: world position (Phong, shadows)
  int uv = -1;        // 2: texture coordinates
  int add(int n) {
    const int at = count;
    count += n;
    return at;
  }
};

// A triangle ready for its tiles, copied into each tile bin it touches: the rasterizer's edges,
// the program, and (in the plane bins, in the same order) its plane_count attribute planes.
struct TileRecord {
  RasterEdges edges;
  std::uint16_t material = 0;
  Program program = Program::Constant;
  ReflectionModel model = ReflectionModel::Phong;
  // Planes in the plane bin after this record's: its attribute planes, then for Constant the face's
  // colour and for Terms and Phong the unit face normal on the shaded side, as one extra plane
  // (c, dx, dy) = (x, y, z).
  std::uint8_t plane_count = 0;
};

// A world-space mesh in floats, as the frame loop reads it.
struct MeshData {
  std::vector<Vec3f> positions, normals;
  std::vector<Vec2f> uvs;
  std::vector<Vec3f> colors;  // baked radiance (MeshShape::baked_radiance): Gouraud draws it unshaded
  std::vector<std::array<std::uint32_t, 3>> triangles;
  std::vector<Vec3f> face_normals;  // unit outward (zero for degenerate triangles)
  std::vector<std::uint8_t> curved; // hybrid: Phong for this triangle
  std::uint32_t material = 0;
  bool closed = false;
};

// One worker's tile-local buffers.
struct TileTarget {
  ZBuffer depth;
  std::vector<float> rgb;  // three planes of kTileSize² (+ 8 floats of padding each)
  static constexpr std::size_t kPlane = static_cast<std::size_t>(kTileSize) * kTileSize + 8;
  float* r() { return rgb.data(); }
  float* g() { return rgb.data() + kPlane; }
  float* b() { return rgb.data() + 2 * kPlane; }
  std::size_t fragments = 0;
  ABufferTile abuffer;     // DrawMode::Layers
  VisibilityStats visibility;
  // One pixel's shadow-map visibilities, one per shadowed light: sized from the scene (Phong
  // carries no per-light attributes, so every light may cast a shadow), never a fixed array.
  std::vector<float> light_visibility;
};

// How a tile decides which fragments it shades: by the depth test (the z-buffer, with the fast
// `less` path), by the id buffer an id-buffer method wrote (Ids), or by the A-buffer's resolved
// layers, adding each visible fragment's colour with its compositing weight (Layers).
enum class DrawMode { Less, Test, Ids, Layers };

// What the Ids and Layers modes read.
struct VisibleSurfaces {
  const std::uint32_t* ids = nullptr;  // the image's id buffer, row-major
  int width = 0;
  const ABufferTile* layers = nullptr;
};

// The lanes of `mask` that pass the depth test (0: none); their keys are then written, and
// `lanes` is the pass mask expanded for the colour writes.  The buffers are tile-local.
template <DrawMode M>
inline unsigned depth_test(ZBuffer& zb, int x, int y, unsigned mask, simd::F8 z, DepthTest test, simd::LaneMask& lanes) {
  float* p = zb.at(x, y);
  const simd::F8 stored = simd::load(p);
  const unsigned pass = mask & (M == DrawMode::Less ? simd::gt_mask(z, stored) : depth_pass_mask(test, z, stored));
  if (pass) {
    lanes = simd::lane_mask(pass);
    simd::blend_store(p, z, lanes);
  }
  return pass;
}

// The lanes where polygon `id` is the visible surface (Ids), or one of the visible layers (Layers:
// `weight` receives each lane's compositing weight).  The depth key of the nearest surface is
// written for --depth-out.
template <DrawMode M>
inline unsigned visible_lanes(ZBuffer& zb, const VisibleSurfaces& vs, std::uint32_t id, int x, int y, unsigned mask,
                              simd::F8 z, float* weight, simd::LaneMask& lanes) {
  unsigned pass = 0, nearest = 0;
  if constexpr (M == DrawMode::Ids) {
    const std::uint32_t* row = vs.ids + static_cast<std::size_t>(y) * static_cast<std::size_t>(vs.width) + static_cast<std::size_t>(x);
    for (unsigned m = mask; m; m &= m - 1) {
      const int lane = std::countr_zero(m);
      if (row[lane] == id) pass |= 1u << lane;
    }
    nearest = pass;
  } else {
    for (unsigned m = mask; m; m &= m - 1) {
      const int lane = std::countr_zero(m);
      int count = 0;
      const ABufferTile::Layer* l = vs.layers->layers(x + lane, y, count);
      for (int i = 0; i < count; ++i)
        if (l[i].id == id) {
          pass |= 1u << lane;
          weight[lane] = l[i].weight;
          if (l[i].nearest) nearest |= 1u << lane;
          break;
        }
    }
  }
  if (nearest) simd::blend_store(zb.at(x, y), z, simd::lane_mask(nearest));
  if (pass) lanes = simd::lane_mask(pass);
  return pass;
}

// Colour writes: replace (every mode but Layers) or add weight · colour (Layers).
template <DrawMode M>
inline void put(float* p, simd::F8 v, simd::LaneMask lanes, const float* weight) {
  if constexpr (M == DrawMode::Layers)
    simd::blend_store(p, simd::load(p) + v * simd::load(weight), lanes);
  else
    simd::blend_store(p, v, lanes);
}
template <DrawMode M>
inline void put(float& p, float v, float weight) {
  if constexpr (M == DrawMode::Layers)
    p += weight * v;
  else
    p = v;
}

}  // namespace

struct RasterRenderer::Impl {
  RasterOptions options;
  int width = 0, height = 0;
  Color background;
  ThreadPool pool;
  ViewTransform view;
  std::vector<MeshData> meshes;
  std::vector<GeometryMesh> geometry;
  std::vector<TextureSampler> samplers;  // per material (empty: untextured)
  std::vector<ShadowMap> shadow_maps;
  int shadow_resolution = 0;  // texels per side of every map, after the budget (0: no maps)
  std::vector<int> light_shadow_map;     // per light
  std::unique_ptr<ShadingContext> shading;
  Layout layout;
  std::size_t triangle_total = 0;

  // Per-frame storage, reused.
  ScreenPolygonList list;
  TileBins<TileRecord> record_bins;
  TileBins<ScreenPlane> plane_bins;
  std::vector<std::size_t> part_rasterized;
  std::vector<TileTarget> targets;
  RasterStats stats;

  // Visibility methods other than the z-buffer.
  std::vector<float> opacity;                  // per material: 1 − transmit (A-buffer)
  TileBins<std::uint32_t> id_bins;             // beside record_bins: each record's polygon id
  std::vector<std::uint32_t> poly_base;        // per part: the id of its first polygon
  std::vector<std::uint32_t> ids;              // the id buffer (painter's, BSP, scan-line, Warnock)
  VisibilityInput vis_input;
  // BSP: the tree of the world-space triangles (built once) and the map from a source triangle
  // to its polygon in this frame's list.
  BspTree bsp;
  std::vector<std::uint32_t> source_base;      // per mesh: its first triangle's source index
  std::vector<std::uint32_t> source_polygon;   // per source triangle: its polygon id this frame
  std::vector<std::uint32_t> bsp_order;

  Impl(const Scene& scene, const RasterOptions& opt);
  void prepare_meshes(const Scene& scene);
  void vertex_attributes(std::size_t mesh, std::size_t first, std::size_t count, float* out) const;
  bool plain(std::uint32_t material) const { return samplers[material].empty() && shading->groups() == 1; }
  void setup_part(std::size_t part, const ScreenRect& band, bool count);
  void draw_tile(int tile, int worker, RasterFrame& frame);
  template <DrawMode D>
  void draw_triangles(const ScreenRect& rect, int tile, TileTarget& tt, const VisibleSurfaces& vs);
  void collect_fragments(const ScreenRect& rect, int tile, TileTarget& tt);
  void prepare_bsp();
  void run_visibility();
  void render(RasterFrame& frame);
};

RasterRenderer::Impl::Impl(const Scene& scene_in, const RasterOptions& opt) : options(opt), pool(opt.threads) {
  width = opt.width > 0 ? opt.width : scene_in.image.width;
  height = opt.height > 0 ? opt.height : scene_in.image.height;
  Image::check_size(width, height);
  if (opt.shadow_resolution < 1 || opt.shadow_resolution > Image::kMaxSide)
    fail("shadow resolution " + std::to_string(opt.shadow_resolution) + " is out of range (1..16384)");
  if (!(opt.shadow_bias >= 0) || !std::isfinite(opt.shadow_bias)) fail("shadow bias must be a finite number ≥ 0");
  if (opt.band_height < 0) fail("band height must be ≥ 0");
  if (!(opt.hybrid_crease_deg >= 0 && opt.hybrid_crease_deg <= 180)) fail("hybrid crease angle must lie in [0, 180] degrees");
  background = scene_in.image.background;

  // (camera_for fits near, far and an orthographic window where the scene left them out.)
  const Scene* scene = &scene_in;
  view = view_transform(camera_for(scene_in, width, height), width, height);

  prepare_meshes(*scene);

  samplers.resize(scene->materials.size());
  for (std::size_t m = 0; m < scene->materials.size(); ++m) {
    const Material& mat = scene->materials[m];
    if (mat.texture >= 0 && static_cast<std::size_t>(mat.texture) < scene->textures.size() &&
        !scene->textures[static_cast<std::size_t>(mat.texture)].image.empty())
      samplers[m] = TextureSampler(scene->textures[static_cast<std::size_t>(mat.texture)].image, mat.wrap);
  }
  for (const MeshData& md : meshes)
    if (md.material >= scene->materials.size()) fail("mesh material index out of range");
  if (scene->materials.size() > 65535) fail("too many materials for the raster renderer (at most 65535)");

  // The vertex attributes the shading mode needs, for G light groups (1 + the shadowed lights).
  bool any_texture = false;
  for (const TextureSampler& s : samplers) any_texture |= !s.empty();
  bool two_sided = false;
  for (const GeometryMesh& g : geometry) two_sided |= !g.cull_back_faces;
  const ShadingMode mode = opt.shading;
  const bool gouraud = mode == ShadingMode::Gouraud || mode == ShadingMode::Hybrid;
  const bool phong = mode == ShadingMode::Phong || mode == ShadingMode::Hybrid;
  auto make_layout = [&](int groups) {
    Layout l;
    const bool shadows = groups > 1;
    if (gouraud) {
      if (any_texture || shadows)
        l.terms = l.add(6 * groups);  // Gouraud must interpolate (D, S) per light group
      else
        l.color = l.add(3);
    }
    if (phong) l.normal = l.add(3);
    if (two_sided && l.count > 0) l.back = l.add(l.count);
    if (phong || shadows) l.position = l.add(3);
    if (any_texture) l.uv = l.add(2);
    return l;
  };
  // Every light casts shadows, as far as the interpolated attributes allow (Gouraud carries two
  // colours per shadowed light): beyond that the remaining lights light without shadows.
  // (Flat shading's per-face terms become constant planes: 6 per group, plus position and uv.)
  auto fits = [&](int groups) {
    const int flat_planes = 6 * groups + (groups > 1 ? 3 : 0) + (any_texture ? 2 : 0);
    return make_layout(groups).count <= kMaxClipStride - 4 && (mode != ShadingMode::Flat || flat_planes <= kMaxClipStride - 4);
  };
  int shadowed = opt.shadows && !meshes.empty() ? static_cast<int>(scene->lights.size()) : 0;
  while (shadowed > 0 && !fits(1 + shadowed)) --shadowed;
  layout = make_layout(1 + shadowed);

  light_shadow_map.assign(scene->lights.size(), -1);
  if (shadowed > 0) {
    const MeshBounds bounds = world_bounds(*scene);
    // One resolution for every map, within the image's needs and the shadow-map budget
    // (shadow_map.h): a thousand lights do not get a thousand 2048² cubes.
    std::size_t faces = 0;
    for (std::size_t l = 0; l < static_cast<std::size_t>(shadowed); ++l)
      faces += static_cast<std::size_t>(shadow_face_count(scene->lights[l]));
    shadow_resolution = budget_shadow_resolution(opt.shadow_resolution, width, height, faces);
    shadow_maps.reserve(static_cast<std::size_t>(shadowed));
    for (std::size_t l = 0; l < static_cast<std::size_t>(shadowed); ++l) {
      light_shadow_map[l] = static_cast<int>(shadow_maps.size());
      shadow_maps.emplace_back(scene->lights[l], bounds, shadow_resolution, opt.shadow_bias);
    }
  }
  shading = std::make_unique<ShadingContext>(*scene, view, light_shadow_map);
  // Shadow maps depend on the scene and its lights only, not on the camera: rendered once, here.
  for (ShadowMap& sm : shadow_maps) sm.render(geometry, pool);

  targets.resize(static_cast<std::size_t>(pool.size()));
  for (TileTarget& t : targets) {
    t.rgb.assign(3 * TileTarget::kPlane, 0.0f);
    t.light_visibility.assign(static_cast<std::size_t>(std::max(shading->groups() - 1, 1)), 0.0f);
  }

  if (opt.visibility != Visibility::ZBuffer) {
    const char* method = to_string(opt.visibility);
    if (opt.depth_in || opt.color_in) fail_field_value("visibility", method, "depth_in and color_in need the z-buffer");
    if (opt.depth_test != DepthTest::Less) fail_field_value("visibility", method, "depth_test needs the z-buffer");
  }
  if (opt.abuffer_max_fragments < 1 || opt.abuffer_max_fragments > 65535)
    fail("A-buffer fragments per pixel must lie in 1..65535");
  opacity.resize(scene->materials.size());
  for (std::size_t m = 0; m < scene->materials.size(); ++m)
    opacity[m] = static_cast<float>(std::clamp(1.0 - scene->materials[m].transmit, 0.0, 1.0));
  if (opt.visibility == Visibility::Bsp) prepare_bsp();
}

// The BSP tree is built once, from the world-space triangles (before any view transform).
void RasterRenderer::Impl::prepare_bsp() {
  source_base.assign(meshes.size() + 1, 0);
  std::size_t sources = 0;
  for (std::size_t m = 0; m < meshes.size(); ++m) {
    source_base[m] = static_cast<std::uint32_t>(sources);
    sources += meshes[m].triangles.size();
  }
  source_base[meshes.size()] = static_cast<std::uint32_t>(sources);
  if (sources >= 0xffffffffu) fail("bsp: too many triangles");
  std::vector<std::pair<std::uint32_t, std::uint32_t>> at(sources);  // source → (mesh, triangle)
  for (std::size_t m = 0; m < meshes.size(); ++m)
    for (std::size_t t = 0; t < meshes[m].triangles.size(); ++t)
      at[source_base[m] + t] = {static_cast<std::uint32_t>(m), static_cast<std::uint32_t>(t)};
  bsp.build(sources, [&](std::size_t i) {
    const MeshData& md = meshes[at[i].first];
    const auto& tri = md.triangles[at[i].second];
    return std::array<Vec3, 3>{to_double(md.positions[tri[0]]), to_double(md.positions[tri[1]]), to_double(md.positions[tri[2]])};
  });
}

void RasterRenderer::Impl::prepare_meshes(const Scene& scene) {
  TessellationLevels levels;
  if (options.sphere_segments > 0) levels.sphere_segments = options.sphere_segments;
  if (options.patch_steps > 0) levels.patch_steps = options.patch_steps;
  std::vector<TriangleMesh> tess = tessellate(scene, levels);
  const float cos_crease = static_cast<float>(std::cos(radians(options.hybrid_crease_deg)));
  meshes.resize(tess.size());
  pool.parallel_for(tess.size(), [&](std::size_t i, int) {
    MeshData& md = meshes[i];
    md.material = tess[i].material;
    md.closed = tess[i].closed;
    md.positions = std::move(tess[i].positions);
    md.normals = std::move(tess[i].normals);
    md.uvs = std::move(tess[i].uvs);
    md.colors = std::move(tess[i].colors);
    md.triangles = std::move(tess[i].triangles);
    const std::size_t nv = md.positions.size();
    md.normals.resize(nv);  // (the tessellation gives one per position; be safe)
    if (!md.uvs.empty()) md.uvs.resize(nv);
    if (!md.colors.empty()) md.colors.resize(nv);
    md.face_normals.reserve(md.triangles.size());
    md.curved.reserve(md.triangles.size());
    for (const auto& tri : md.triangles) {
      if (tri[0] >= nv || tri[1] >= nv || tri[2] >= nv) fail("tessellation produced a vertex index out of range");
      // The face normal in double: thin triangles lose it in float.
      const Vec3 n = normalize(outward_normal(to_double(md.positions[tri[0]]), to_double(md.positions[tri[1]]),
                                              to_double(md.positions[tri[2]])));
      const Vec3f nf = to_float(n);
      md.face_normals.push_back(nf);
      md.curved.push_back(is_curved(nf, md.normals[tri[0]], md.normals[tri[1]], md.normals[tri[2]], cos_crease) ? 1 : 0);
    }
  });
  geometry.clear();
  for (const MeshData& md : meshes) {
    geometry.push_back({md.positions, md.triangles, culls_back_faces(options.cull, md.closed)});
    triangle_total += md.triangles.size();
  }
}

void RasterRenderer::Impl::vertex_attributes(std::size_t mesh, std::size_t first, std::size_t count, float* out) const {
  const MeshData& md = meshes[mesh];
  const std::size_t k = static_cast<std::size_t>(layout.count);
  const Vec3f* pos = md.positions.data() + first;
  const Vec3f* nrm = md.normals.data() + first;
  auto put3 = [&](int at, auto value_of) {
    if (at < 0) return;
    for (std::size_t i = 0; i < count; ++i) {
      const Vec3f v = value_of(i);
      float* a = out + i * k + at;
      a[0] = v.x, a[1] = v.y, a[2] = v.z;
    }
  };
  // The side-dependent attributes for the front (normal n) and, where the mesh is seen from both
  // sides, for the back (−n).
  const int sides = layout.back > 0 && !geometry[mesh].cull_back_faces ? 2 : 1;
  for (int side = 0; side < sides; ++side) {
    const float sign = side == 0 ? 1.0f : -1.0f;
    const int shift = side == 0 ? 0 : layout.back;
    with_reflection_model(shading->model(md.material), [&](auto model) {
      constexpr ReflectionModel M = decltype(model)::value;
      if (layout.color >= 0 && !md.colors.empty())
        put3(layout.color + shift, [&](std::size_t i) { return md.colors[first + i]; });
      else if (layout.color >= 0)
        put3(layout.color + shift, [&](std::size_t i) { return shading->color<M>(md.material, pos[i], nrm[i] * sign); });
      if (layout.terms >= 0)
        for (std::size_t i = 0; i < count; ++i)
          shading->terms<M>(md.material, pos[i], nrm[i] * sign, out + i * k + static_cast<std::size_t>(layout.terms + shift));
    });
    if (layout.normal >= 0) put3(layout.normal + shift, [&](std::size_t i) { return nrm[i] * sign; });
  }
  put3(layout.position, [&](std::size_t i) { return pos[i]; });
  if (layout.uv >= 0)
    for (std::size_t i = 0; i < count; ++i) {
      const Vec2f uv = md.uvs.empty() ? Vec2f{} : md.uvs[first + i];
      out[i * k + static_cast<std::size_t>(layout.uv)] = uv.x;
      out[i * k + static_cast<std::size_t>(layout.uv) + 1] = uv.y;
    }
}

// Fan-triangulates, sets up and bins the polygons of one part for the current band.
void RasterRenderer::Impl::setup_part(std::size_t p, const ScreenRect& band, bool count) {
  const ScreenPolygonList::Part& part = list.parts[p];
  std::size_t rasterized = 0;
  const ScreenRect viewport{0, 0, width, height};
  const bool persp = view.perspective;
  const int groups = shading->groups();
  float face_terms[kMaxClipStride];
  // Scratch for one triangle's plane values at its vertices and its planes (+1: the extra plane).
  float va[kMaxClipStride], vb[kMaxClipStride], vc[kMaxClipStride];
  ScreenPlane pl[kMaxClipStride + 1];
  // The attribute indices each program interpolates, in the order the programs read them, for a
  // front-facing [0] and a back-facing [1] polygon.
  // Terms: Gouraud's interpolated (D, S) per group then the world position (with shadows); flat
  // shading has its terms per face and interpolates only the position.
  int gouraud_index[2][3], terms_index[2][kMaxClipStride], phong_index[2][8];
  const int position_index[3] = {layout.position, layout.position + 1, layout.position + 2};
  const int position_count = groups > 1 ? 3 : 0;
  int terms_count = 0, phong_count = 0;
  for (int side = 0; side < 2; ++side) {
    const int shift = side == 0 ? 0 : layout.back;
    terms_count = phong_count = 0;
    for (int c = 0; c < 3; ++c) gouraud_index[side][c] = layout.color + shift + c;
    if (layout.terms >= 0) {
      for (int c = 0; c < 6 * groups; ++c) terms_index[side][terms_count++] = layout.terms + shift + c;
      for (int c = 0; c < position_count; ++c) terms_index[side][terms_count++] = position_index[c];
    }
    for (int c = 0; c < 3; ++c) phong_index[side][phong_count++] = layout.normal + shift + c;
    for (int c = 0; c < 3; ++c) phong_index[side][phong_count++] = layout.position + c;
  }

  const bool with_ids = options.visibility != Visibility::ZBuffer;
  for (const ScreenPolygon& poly : part.polygons) {
    const std::uint32_t id = with_ids ? poly_base[p] + static_cast<std::uint32_t>(&poly - part.polygons.data()) : 0;
    const MeshData& md = meshes[poly.mesh];
    const std::uint32_t material = md.material;
    const bool back = poly.flags & ScreenPolygon::kBackFacing;
    const bool is_plain = plain(material);
    const bool textured = !samplers[material].empty();
    Program program;
    switch (options.shading) {
      case ShadingMode::Flat: program = is_plain ? Program::Constant : Program::Terms; break;
      case ShadingMode::Gouraud: program = is_plain ? Program::Gouraud : Program::Terms; break;
      case ShadingMode::Phong: program = Program::Phong; break;
      case ShadingMode::Hybrid:
      default:
        program = md.curved[poly.triangle] ? Program::Phong : (is_plain ? Program::Gouraud : Program::Terms);
        break;
    }
    const bool flat = options.shading == ShadingMode::Flat;
    TileRecord rec;
    rec.material = static_cast<std::uint16_t>(material);
    rec.program = program;
    rec.model = shading->model(material);
    Vec3f extra = back ? -md.face_normals[poly.triangle] : md.face_normals[poly.triangle];
    // Flat shading: the model once per face, at the centroid of its source triangle.
    if (flat) {
      const auto& t = md.triangles[poly.triangle];
      const Vec3f centroid = (md.positions[t[0]] + md.positions[t[1]] + md.positions[t[2]]) * (1.0f / 3.0f);
      const Vec3f n = extra;
      with_reflection_model(rec.model, [&](auto model) {
        constexpr ReflectionModel M = decltype(model)::value;
        if (program == Program::Constant)
          extra = shading->color<M>(material, centroid, n);
        else
          shading->terms<M>(material, centroid, n, face_terms);
      });
    }
    // Which attributes become planes.
    const int* index = nullptr;
    int n_attr = 0, n_const = 0;
    const int side = back ? 1 : 0;
    switch (program) {
      case Program::Constant: break;
      case Program::Gouraud: index = gouraud_index[side], n_attr = 3; break;
      case Program::Terms:
        if (flat) {
          n_const = 6 * groups;  // the face's terms, constant over it
          index = position_index, n_attr = position_count;
        } else {
          index = terms_index[side], n_attr = terms_count;
        }
        break;
      case Program::Phong: index = phong_index[side], n_attr = phong_count; break;
    }
    const int uv_planes = (program == Program::Terms || program == Program::Phong) && textured ? 2 : 0;

    // Set up against the whole viewport, so that a triangle's planes do not depend on the bands.
    for_each_fan_triangle(list, part, poly, viewport, [&](const RasterTriangle& tri, const std::uint32_t* corner) {
      ++rasterized;
      if (tri.bounds.intersect(band).empty()) return;
      const float* a0 = list.attributes_of(part, corner[0]);
      const float* a1 = list.attributes_of(part, corner[1]);
      const float* a2 = list.attributes_of(part, corner[2]);
      const float z[3] = {list.vertex(part, corner[0]).depth, list.vertex(part, corner[1]).depth,
                          list.vertex(part, corner[2]).depth};
      // Attribute planes: a·ζ under perspective (divided by ζ = 1/w per pixel: perspective-correct),
      // a itself under a parallel projection (w = 1).
      int n = 0;
      const float z0 = persp ? z[0] : 1.0f, z1 = persp ? z[1] : 1.0f, z2 = persp ? z[2] : 1.0f;
      for (int c = 0; c < n_const; ++c, ++n) va[n] = face_terms[c] * z0, vb[n] = face_terms[c] * z1, vc[n] = face_terms[c] * z2;
      for (int c = 0; c < n_attr; ++c, ++n) va[n] = a0[index[c]] * z0, vb[n] = a1[index[c]] * z1, vc[n] = a2[index[c]] * z2;
      for (int c = 0; c < uv_planes; ++c, ++n)
        va[n] = a0[layout.uv + c] * z0, vb[n] = a1[layout.uv + c] * z1, vc[n] = a2[layout.uv + c] * z2;
      tri.planes(va, vb, vc, n, pl);
      if (program != Program::Gouraud) pl[n++] = {extra.x, extra.y, extra.z};
      rec.edges = tri;
      rec.plane_count = static_cast<std::uint8_t>(n);
      record_bins.add(p, tri.bounds, rec);
      plane_bins.add(p, tri.bounds, pl, static_cast<std::size_t>(n));
      if (with_ids) id_bins.add(p, tri.bounds, id);
    });
  }
  if (count) part_rasterized[p] = rasterized;
}

namespace {

// The planes of a record evaluated at eight pixels (x .. x+7, y), divided by ζ under perspective:
// out[j][lane].
inline void eval_planes(const RasterEdges& t, const ScreenPlane* pl, int n, int x, int y, simd::F8 z, bool persp,
                        float (*out)[8]) {
  using namespace simd;
  const F8 u = splat(static_cast<float>(x - t.bounds.x0)) + lane_index();
  const float v = static_cast<float>(y - t.bounds.y0);
  const F8 inv = persp ? rcp(z) : splat(1.0f);
  for (int j = 0; j < n; ++j) store(out[j], fma(splat(pl[j].dx), u, splat(pl[j].c + pl[j].dy * v)) * inv);
}

}  // namespace

template <DrawMode D>
void RasterRenderer::Impl::draw_triangles(const ScreenRect& rect, int tile, TileTarget& tt, const VisibleSurfaces& vs) {
  using namespace simd;
  const int stride = rect.width();
  float* R = tt.r();
  float* G = tt.g();
  float* B = tt.b();
  const DepthTest test = options.depth_test;
  const bool persp = view.perspective;
  std::size_t fragments = 0;
  auto offset = [&](int x, int y) { return static_cast<std::size_t>(y - rect.y0) * static_cast<std::size_t>(stride) + static_cast<std::size_t>(x - rect.x0); };

  constexpr bool kById = D == DrawMode::Ids || D == DrawMode::Layers;
  // Which fragments a record shades: the depth test, or the visibility method's decision.
  std::uint32_t id = 0;
  float weight[8] = {1, 1, 1, 1, 1, 1, 1, 1};
  auto test_lanes = [&](int x, int y, unsigned mask, F8 z, LaneMask& lanes) {
    if constexpr (kById)
      return visible_lanes<D>(tt.depth, vs, id, x, y, mask, z, weight, lanes);
    else
      return depth_test<D>(tt.depth, x, y, mask, z, test, lanes);
  };
  for (std::size_t p = 0; p < record_bins.parts(); ++p) {
    const std::span<const ScreenPlane> part_planes = plane_bins.get(p, tile);
    std::span<const std::uint32_t> part_ids;
    if constexpr (kById) part_ids = id_bins.get(p, tile);
    std::size_t next_plane = 0;
    std::size_t next_record = 0;
    for (const TileRecord& rec : record_bins.get(p, tile)) {
      if constexpr (kById) id = part_ids[next_record];
      ++next_record;
      const RasterEdges& t = rec.edges;
      const ScreenPlane* pl = part_planes.data() + next_plane;
      next_plane += rec.plane_count;
      switch (rec.program) {
        case Program::Constant: {
          const F8 cr = splat(pl[0].c), cg = splat(pl[0].dx), cb = splat(pl[0].dy);
          rasterize(t, rect, [&](int x, int y, unsigned mask, F8 z) {
            LaneMask lanes;
            const unsigned pass = test_lanes(x, y, mask, z, lanes);
            if (!pass) return;
            const std::size_t o = offset(x, y);
            put<D>(R + o, cr, lanes, weight);
            put<D>(G + o, cg, lanes, weight);
            put<D>(B + o, cb, lanes, weight);
            fragments += static_cast<std::size_t>(std::popcount(pass));
          });
          break;
        }
        case Program::Gouraud: {
          // Intensities interpolated along the span, perspective-correct: (i·ζ)/ζ.
          const ScreenPlane pr = pl[0], pg = pl[1], pb = pl[2];
          rasterize(t, rect, [&](int x, int y, unsigned mask, F8 z) {
            LaneMask lanes;
            const unsigned pass = test_lanes(x, y, mask, z, lanes);
            if (!pass) return;
            const F8 u = splat(static_cast<float>(x - t.bounds.x0)) + lane_index();
            const float v = static_cast<float>(y - t.bounds.y0);
            const F8 inv = persp ? rcp(z) : splat(1.0f);
            const std::size_t o = offset(x, y);
            put<D>(R + o, fma(splat(pr.dx), u, splat(pr.c + pr.dy * v)) * inv, lanes, weight);
            put<D>(G + o, fma(splat(pg.dx), u, splat(pg.c + pg.dy * v)) * inv, lanes, weight);
            put<D>(B + o, fma(splat(pb.dx), u, splat(pb.c + pb.dy * v)) * inv, lanes, weight);
            fragments += static_cast<std::size_t>(std::popcount(pass));
          });
          break;
        }
        case Program::Terms: {
          const int groups = shading->groups();
          const int nterms = 6 * groups;
          const bool shadowed = groups > 1;
          const TextureSampler& tex = samplers[rec.material];
          const int n_planes = rec.plane_count - 1;
          const Vec3f face_normal{pl[n_planes].c, pl[n_planes].dx, pl[n_planes].dy};
          rasterize(t, rect, [&](int x, int y, unsigned mask, F8 z) {
            LaneMask lanes;
            const unsigned pass = test_lanes(x, y, mask, z, lanes);
            if (!pass) return;
            float a[kMaxClipStride][8];
            eval_planes(t, pl, n_planes, x, y, z, persp, a);
            const std::size_t o = offset(x, y);
            for (unsigned m = pass; m; m &= m - 1) {
              const int lane = std::countr_zero(m);
              float terms[kMaxClipStride];
              for (int j = 0; j < nterms; ++j) terms[j] = a[j][lane];
              int next = nterms;
              float* vis = tt.light_visibility.data();
              if (shadowed) {
                const Vec3f pos{a[next][lane], a[next + 1][lane], a[next + 2][lane]};
                next += 3;
                for (int g = 1; g < groups; ++g)
                  vis[g - 1] = shadow_maps[static_cast<std::size_t>(shading->group_shadow_map(g))].visibility(pos, face_normal);
              }
              const Vec3f texel = tex.empty() ? Vec3f{1, 1, 1} : tex.sample(a[next][lane], a[next + 1][lane]);
              const Vec3f c = shading->combine(terms, texel, vis);
              put<D>(R[o + static_cast<std::size_t>(lane)], c.x, weight[lane]);
              put<D>(G[o + static_cast<std::size_t>(lane)], c.y, weight[lane]);
              put<D>(B[o + static_cast<std::size_t>(lane)], c.z, weight[lane]);
            }
            fragments += static_cast<std::size_t>(std::popcount(pass));
          });
          break;
        }
        case Program::Phong: {
          const int groups = shading->groups();
          const TextureSampler& tex = samplers[rec.material];
          const int n_planes = rec.plane_count - 1;
          const Vec3f face_normal{pl[n_planes].c, pl[n_planes].dx, pl[n_planes].dy};
          // (Kept out of line so that the per-pixel model is inlined into it.  Without it GCC merges
          // this into each of the four draw modes and calls the model out of line: measured with
          // callgrind, 4% more instructions per Phong frame of the bunny.)
          with_reflection_model(rec.model, [&](auto model) __attribute__((noinline)) {
            constexpr ReflectionModel M = decltype(model)::value;
            rasterize(t, rect, [&](int x, int y, unsigned mask, F8 z) {
              LaneMask lanes;
              const unsigned pass = test_lanes(x, y, mask, z, lanes);
              if (!pass) return;
              float a[8][8];
              eval_planes(t, pl, n_planes, x, y, z, persp, a);
              const std::size_t o = offset(x, y);
              for (unsigned m = pass; m; m &= m - 1) {
                const int lane = std::countr_zero(m);
                // The interpolated normal, renormalised (the face's where it vanishes).
                Vec3f n{a[0][lane], a[1][lane], a[2][lane]};
                const float len2 = dot(n, n);
                n = len2 > 1e-20f ? n * (1.0f / std::sqrt(len2)) : face_normal;
                const Vec3f pos{a[3][lane], a[4][lane], a[5][lane]};
                float* vis = tt.light_visibility.data();
                for (int g = 1; g < groups; ++g)
                  vis[g - 1] = shadow_maps[static_cast<std::size_t>(shading->group_shadow_map(g))].visibility(pos, face_normal);
                const Vec3f texel = tex.empty() ? Vec3f{1, 1, 1} : tex.sample(a[6][lane], a[7][lane]);
                const Vec3f c = shading->pixel<M>(rec.material, pos, n, texel, vis);
                put<D>(R[o + static_cast<std::size_t>(lane)], c.x, weight[lane]);
                put<D>(G[o + static_cast<std::size_t>(lane)], c.y, weight[lane]);
                put<D>(B[o + static_cast<std::size_t>(lane)], c.z, weight[lane]);
              }
              fragments += static_cast<std::size_t>(std::popcount(pass));
            });
          });
          break;
        }
      }
    }
  }
  tt.fragments += fragments;
}

// The A-buffer's first pass over a tile: every covered pixel centre of every triangle binned to
// the tile becomes a fragment of its pixel's list (the rasterizer's own depth key, the
// material's opacity), then the lists are sorted and the compositing weights computed.
void RasterRenderer::Impl::collect_fragments(const ScreenRect& rect, int tile, TileTarget& tt) {
  ABufferTile& ab = tt.abuffer;
  ab.reset(rect, options.abuffer_max_fragments);
  for (std::size_t p = 0; p < record_bins.parts(); ++p) {
    const std::span<const TileRecord> records = record_bins.get(p, tile);
    const std::span<const std::uint32_t> part_ids = id_bins.get(p, tile);
    for (std::size_t i = 0; i < records.size(); ++i) {
      const std::uint32_t id = part_ids[i];
      const float alpha = opacity[records[i].material];
      rasterize(records[i].edges, rect, [&](int x, int y, unsigned mask, simd::F8 z) {
        float key[8];
        simd::store(key, z);
        for (unsigned m = mask; m; m &= m - 1) {
          const int lane = std::countr_zero(m);
          ab.add(x + lane, y, key[lane], id, alpha);
        }
      });
    }
  }
  ab.resolve();
  VisibilityStats& v = tt.visibility;
  v.fragments += ab.fragments();
  v.max_fragments = std::max(v.max_fragments, ab.max_fragments());
  v.dropped += ab.dropped();
  v.translucent += ab.translucent();
}

// The id-buffer methods: the visible polygon of every pixel, before the tiles shade them.
void RasterRenderer::Impl::run_visibility() {
  VisibilityStats& v = stats.visibility;
  switch (options.visibility) {
    case Visibility::Painter:
      gather_visibility_input(list, width, height, vis_input);
      painters_visibility(vis_input, ids, v);
      break;
    case Visibility::ScanLine:
      gather_visibility_input(list, width, height, vis_input);
      scanline_visibility(vis_input, ids, v);
      break;
    case Visibility::Warnock:
      gather_visibility_input(list, width, height, vis_input);
      warnock_visibility(vis_input, ids, v);
      break;
    case Visibility::Bsp: {
      // The polygon of each source triangle this frame (none where culled or outside the view).
      source_polygon.assign(source_base.back(), kNoPolygon);
      for (std::size_t p = 0; p < list.parts.size(); ++p)
        for (std::size_t i = 0; i < list.parts[p].polygons.size(); ++i) {
          const ScreenPolygon& poly = list.parts[p].polygons[i];
          source_polygon[source_base[poly.mesh] + poly.triangle] = poly_base[p] + static_cast<std::uint32_t>(i);
        }
      // The polygons' fan triangles, so that a fragment covers exactly the pixels its polygon
      // covers under the z-buffer (its own rounded outline would not).
      gather_visibility_input(list, width, height, vis_input);
      std::vector<std::uint32_t> first_triangle(vis_input.polygon_count() + 1, 0);
      for (std::uint32_t o : vis_input.owner) ++first_triangle[o + 1];
      for (std::size_t i = 0; i + 1 < first_triangle.size(); ++i) first_triangle[i + 1] += first_triangle[i];
      // Pixel centre → world-space ray (through the near and far planes), to tell which fragment
      // of a split polygon a pixel belongs to.
      // M·(x_ndc, y_ndc, z_ndc, 1) = x_ndc·M₀ + y_ndc·M₁ + z_ndc·M₂ + M₃, the columns of M.
      const Mat4 clip_to_world = inverse(view.view_to_clip * view.world_to_view);
      Vec4 column[4];
      for (std::size_t c = 0; c < 4; ++c)
        column[c] = {clip_to_world.m[0][c], clip_to_world.m[1][c], clip_to_world.m[2][c], clip_to_world.m[3][c]};
      const ScreenRect viewport{0, 0, width, height};
      const std::size_t stride = static_cast<std::size_t>(width);
      // Back to front for this eye: each fragment painted under its polygon's id.
      bsp.back_to_front(view.eye, view.perspective, view.direction, bsp_order);
      ids.assign(stride * static_cast<std::size_t>(height), kNoPolygon);
      for (std::uint32_t f : bsp_order) {
        const std::uint32_t id = source_polygon[bsp.fragments()[f].source];
        if (id == kNoPolygon) continue;
        const std::span<const BspTree::Cut> cuts = bsp.cuts(f);
        const Vec4 pl = bsp.plane(f);
        auto inside = [&](int x, int y) {
          if (cuts.empty()) return true;
          const double nx = 2.0 * (x + 0.5) / width - 1, ny = 1 - 2.0 * (y + 0.5) / height;
          const Vec4 ha = column[0] * nx + column[1] * ny + column[3], hb = ha + column[2];
          const Vec3 a = Vec3{ha.x, ha.y, ha.z} * (1 / ha.w), b = Vec3{hb.x, hb.y, hb.z} * (1 / hb.w);
          const Vec3 d = b - a;
          const double den = pl.x * d.x + pl.y * d.y + pl.z * d.z;
          if (den == 0) return true;
          const double t = -(pl.x * a.x + pl.y * a.y + pl.z * a.z + pl.w) / den;
          const Vec3 p = a + d * t;  // where the pixel's ray meets the polygon's plane
          for (const BspTree::Cut& c : cuts)
            if (!c.contains(p)) return false;
          return true;
        };
        for (std::uint32_t k = first_triangle[id]; k < first_triangle[id + 1]; ++k)
          rasterize(vis_input.triangles[k], viewport, [&](int x, int y, unsigned mask, simd::F8) {
            std::uint32_t* row = ids.data() + static_cast<std::size_t>(y) * stride;
            for (unsigned m = mask; m; m &= m - 1) {
              const int px = x + std::countr_zero(m);
              if (inside(px, y)) row[px] = id;
            }
          });
      }
      v.polygons = source_base.back();
      v.pieces = bsp.drawn_fragments().size();
      v.splits = bsp.splits();
      v.nodes = bsp.nodes().size();
      v.depth = bsp.depth();
      break;
    }
    default: break;
  }
}

void RasterRenderer::Impl::draw_tile(int tile, int worker, RasterFrame& frame) {
  TileTarget& tt = targets[static_cast<std::size_t>(worker)];
  const ScreenRect rect = record_bins.grid().tile(tile);
  const std::size_t stride = static_cast<std::size_t>(rect.width());
  const std::size_t count = stride * static_cast<std::size_t>(rect.height());
  tt.depth.reset(rect);
  const DepthKey key = view.depth_key();
  if (options.depth_in) load_view_depths(tt.depth, *options.depth_in, width, key);
  // The colour buffer starts as the background (or the earlier image).
  if (options.color_in) {
    for (int y = rect.y0; y < rect.y1; ++y) {
      const std::size_t o = static_cast<std::size_t>(y - rect.y0) * stride;
      const Rgba* src = options.color_in->row(y) + rect.x0;
      for (std::size_t i = 0; i < stride; ++i) tt.r()[o + i] = src[i].r, tt.g()[o + i] = src[i].g, tt.b()[o + i] = src[i].b;
    }
  } else {
    std::fill_n(tt.r(), count, static_cast<float>(background.r));
    std::fill_n(tt.g(), count, static_cast<float>(background.g));
    std::fill_n(tt.b(), count, static_cast<float>(background.b));
  }
  VisibleSurfaces vs{ids.data(), width, &tt.abuffer};
  switch (options.visibility) {
    case Visibility::ZBuffer:
      if (options.depth_test == DepthTest::Less)
        draw_triangles<DrawMode::Less>(rect, tile, tt, vs);
      else
        draw_triangles<DrawMode::Test>(rect, tile, tt, vs);
      break;
    case Visibility::ABuffer: {
      collect_fragments(rect, tile, tt);
      // The background shows through what the layers leave: T · background.
      for (int y = rect.y0; y < rect.y1; ++y)
        for (int x = rect.x0; x < rect.x1; ++x) {
          const std::size_t o = static_cast<std::size_t>(y - rect.y0) * stride + static_cast<std::size_t>(x - rect.x0);
          const float T = tt.abuffer.transmittance(x, y);
          tt.r()[o] *= T, tt.g()[o] *= T, tt.b()[o] *= T;
        }
      draw_triangles<DrawMode::Layers>(rect, tile, tt, vs);
      break;
    }
    default: draw_triangles<DrawMode::Ids>(rect, tile, tt, vs); break;
  }
  // Resolve the tile into the image (and the view depths): planar → RGBA rows.  The image is
  // written once per frame and not read back, so the stores bypass the caches.
  for (int y = rect.y0; y < rect.y1; ++y) {
    const std::size_t o = static_cast<std::size_t>(y - rect.y0) * stride;
    const float* r = tt.r() + o;
    const float* g = tt.g() + o;
    const float* b = tt.b() + o;
    Rgba* row = frame.color.row(y) + rect.x0;
    std::size_t i = 0;
#if SOFTGFX_SIMD_AVX2
    if (reinterpret_cast<std::uintptr_t>(row) % 16 == 0) {
      const __m128 one = _mm_set1_ps(1.0f);
      for (; i + 4 <= stride; i += 4) {
        __m128 c0 = _mm_loadu_ps(r + i), c1 = _mm_loadu_ps(g + i), c2 = _mm_loadu_ps(b + i), c3 = one;
        _MM_TRANSPOSE4_PS(c0, c1, c2, c3);
        float* dst = reinterpret_cast<float*>(row + i);
        _mm_stream_ps(dst, c0);
        _mm_stream_ps(dst + 4, c1);
        _mm_stream_ps(dst + 8, c2);
        _mm_stream_ps(dst + 12, c3);
      }
    }
#endif
    for (; i < stride; ++i) row[i] = Rgba{r[i], g[i], b[i], 1.0f};
  }
#if SOFTGFX_SIMD_AVX2
  _mm_sfence();
#endif
  if (options.keep_depth) store_view_depths(tt.depth, frame.depth, width, key);
}

void RasterRenderer::Impl::render(RasterFrame& frame) {
  const std::size_t pixels = static_cast<std::size_t>(width) * static_cast<std::size_t>(height);
  if (options.depth_in && options.depth_in->size() != pixels)
    fail_field("depth_in", "the depth image does not have the output's size " + std::to_string(width) + "x" + std::to_string(height));
  if (options.color_in && (options.color_in->width() != width || options.color_in->height() != height))
    fail("the input image does not have the output's size " + std::to_string(width) + "x" + std::to_string(height));
  if (frame.color.width() != width || frame.color.height() != height) frame.color = Image(width, height);
  if (options.keep_depth)
    frame.depth.resize(pixels);
  else
    frame.depth.clear();

  stats = {};
  for (const ShadowMap& sm : shadow_maps) stats.shadow_maps += sm.faces().size();
  stats.shadow_resolution = shadow_resolution;

  // Geometry stage: the screen-space polygon list.
  GeometryOptions gopt;
  gopt.attribute_count = layout.count;
  VertexProgram vp;
  if (layout.count > 0)
    vp = [this](std::size_t mesh, std::size_t first, std::size_t count, float* out) {
      vertex_attributes(mesh, first, count, out);
    };
  using Clock = std::chrono::steady_clock;
  auto ms = [](Clock::time_point a, Clock::time_point b) { return std::chrono::duration<double, std::milli>(b - a).count(); };
  const Clock::time_point t0 = Clock::now();
  run_geometry_stage(geometry, view, gopt, vp, pool, list);
  stats.geometry_ms = ms(t0, Clock::now());

  const std::size_t parts = list.parts.size();
  part_rasterized.assign(parts, 0);
  for (TileTarget& t : targets) t.fragments = 0, t.visibility = {};

  // Polygon ids (parts in order) and, for the id-buffer methods, the visibility pass.
  poly_base.assign(parts + 1, 0);
  for (std::size_t p = 0; p < parts; ++p)
    poly_base[p + 1] = poly_base[p] + static_cast<std::uint32_t>(list.parts[p].polygons.size());
  if (options.visibility != Visibility::ZBuffer && options.visibility != Visibility::ABuffer) {
    const Clock::time_point tv = Clock::now();
    run_visibility();
    stats.visibility_ms = ms(tv, Clock::now());
  }

  // Bands of whole tile rows (the whole image when band_height is 0).
  const int band = options.band_height > 0 ? ((options.band_height + kTileSize - 1) / kTileSize) * kTileSize : height;
  int bands = 0;
  for (int y0 = 0; y0 < height; y0 += band, ++bands) {
    const ScreenRect band_rect{0, y0, width, std::min(height, y0 + band)};
    record_bins.reset(TileGrid(band_rect), parts);
    plane_bins.reset(TileGrid(band_rect), parts);
    if (options.visibility != Visibility::ZBuffer) id_bins.reset(TileGrid(band_rect), parts);
    const bool first = y0 == 0;
    const Clock::time_point t1 = Clock::now();
    pool.parallel_for(parts, [&](std::size_t p, int) { setup_part(p, band_rect, first); });
    const Clock::time_point t2 = Clock::now();
    pool.parallel_for(static_cast<std::size_t>(record_bins.grid().count()),
                      [&](std::size_t tile, int worker) { draw_tile(static_cast<int>(tile), worker, frame); });
    stats.binning_ms += ms(t1, t2);
    stats.tiles_ms += ms(t2, Clock::now());
    stats.tiles += record_bins.grid().count();
  }

  const GeometryStats g = list.stats();
  stats.triangles = g.triangles;
  stats.culled = g.culled;
  stats.outside = g.outside;
  stats.clipped = g.clipped;
  stats.polygons = g.polygons;
  for (std::size_t r : part_rasterized) stats.rasterized += r;
  for (const TileTarget& t : targets) stats.fragments += t.fragments;
  if (options.visibility == Visibility::ABuffer) {
    VisibilityStats& v = stats.visibility;
    v.polygons = g.polygons;
    for (const TileTarget& t : targets) {
      v.fragments += t.visibility.fragments;
      v.max_fragments = std::max(v.max_fragments, t.visibility.max_fragments);
      v.dropped += t.visibility.dropped;
      v.translucent += t.visibility.translucent;
    }
  }
  stats.bands = bands;
  stats.threads = pool.size();
}

RasterRenderer::RasterRenderer(const Scene& scene, const RasterOptions& options)
    : impl_(std::make_unique<Impl>(scene, options)) {}
RasterRenderer::~RasterRenderer() = default;
RasterRenderer::RasterRenderer(RasterRenderer&&) noexcept = default;
RasterRenderer& RasterRenderer::operator=(RasterRenderer&&) noexcept = default;

void RasterRenderer::render(RasterFrame& frame) { impl_->render(frame); }
RasterFrame RasterRenderer::render() {
  RasterFrame f;
  impl_->render(f);
  return f;
}
const RasterStats& RasterRenderer::stats() const { return impl_->stats; }
std::size_t RasterRenderer::triangle_count() const { return impl_->triangle_total; }
int RasterRenderer::width() const { return impl_->width; }
int RasterRenderer::height() const { return impl_->height; }

RasterFrame render_raster(const Scene& scene, const RasterOptions& options) {
  return RasterRenderer(scene, options).render();
}

}  // namespace softgfx
