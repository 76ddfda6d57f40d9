// Triangle set-up for the tiles: each polygon of the list is fan-triangulated, given its fragment
// program, its edge functions and its attribute planes, and binned into the tiles it touches.
// Invariants: planes are set up against the whole viewport, so they do not depend on the bands
// or row ranges; a part's bins are written by one thread in polygon order.
#include <softgfx/raster/detail/rasterize_narrow.h>
#include <softgfx/raster/detail/triangle_setup.h>
#include <softgfx/render/detail/raster_impl.h>

#include <algorithm>
#include <limits>

namespace softgfx {

namespace {

using raster_detail::Program;

// The program of one polygon: per triangle, never per pixel.  `plain`: untextured and unshadowed;
// `curved`: the hybrid mode's choice of Phong.
Program choose_program(ShadingMode mode, bool plain, bool curved) {
  switch (mode) {
    case ShadingMode::Flat: return plain ? Program::Constant : Program::Terms;
    case ShadingMode::Gouraud: return plain ? Program::Gouraud : Program::Terms;
    case ShadingMode::Phong: return Program::Phong;
    case ShadingMode::Hybrid:
    default: return curved ? Program::Phong : (plain ? Program::Gouraud : Program::Terms);
  }
}

}  // namespace

// Fan-triangulates, sets up and bins the polygons of one part for the current band (its rows that
// the frame renders).  A triangle is counted in the band of its first row in the frame.
void RasterRenderer::Impl::setup_part(std::size_t p, const ScreenRect& band) {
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
  const bool whole_image = band.y0 == 0 && band.y1 == height;
  // The set-up reads each polygon's vertices and attributes from the shared arrays, which a frame
  // of a large mesh does not keep in the caches: it fetches those of the polygon kPrefetchAhead
  // places ahead, so that they arrive while the polygons before it are set up.
  constexpr std::size_t kPrefetchAhead = 8;
  const std::size_t shared = list.shared_count();
  const std::size_t attribute_bytes = static_cast<std::size_t>(list.attribute_count) * sizeof(float);
  const std::size_t polygon_count = part.polygons.size();
  TileRecord rec;  // (every field is set for each polygon and triangle before it is binned)
  // What the program choice reads of a polygon's mesh, looked up once for a run of polygons of one
  // mesh (a part's polygons all come from one).
  struct MeshFacts {
    std::uint32_t material = 0;
    bool plain = false, textured = false;
    ReflectionModel model = ReflectionModel::Phong;
  } facts;
  std::uint32_t facts_mesh = std::numeric_limits<std::uint32_t>::max();
  const bool hybrid = options.shading == ShadingMode::Hybrid;
  const bool gouraud = options.shading == ShadingMode::Gouraud;
  for (const ScreenPolygon& poly : part.polygons) {
    if (const std::size_t ahead = static_cast<std::size_t>(&poly - part.polygons.data()) + kPrefetchAhead; ahead < polygon_count) {
      const ScreenPolygon& next = part.polygons[ahead];
      const std::uint32_t* c = part.corners.data() + next.first;
      for (int k = 0; k < 3; ++k)
        if (c[k] < shared) {
          __builtin_prefetch(&list.vertices[c[k]].x);  // x, y, depth: what the set-up reads
          if (attribute_bytes > 0) {
            const float* a = list.attributes.data() + static_cast<std::size_t>(c[k]) * static_cast<std::size_t>(list.attribute_count);
            __builtin_prefetch(a);
            __builtin_prefetch(reinterpret_cast<const char*>(a) + attribute_bytes - 1);
          }
        }
    }
    // A polygon whose rows (with a pixel to spare for snapping) miss the band has no triangle in it.
    if (!whole_image) {
      float y_min = std::numeric_limits<float>::infinity(), y_max = -y_min;
      for (int k = 0; k < poly.count; ++k) {
        const float y = list.vertex(part, part.corners[poly.first + static_cast<std::uint32_t>(k)]).y;
        y_min = std::min(y_min, y), y_max = std::max(y_max, y);
      }
      if (!(y_max + 1.0f >= static_cast<float>(band.y0) && y_min - 1.0f <= static_cast<float>(band.y1))) continue;
    }
    // The polygon's program and planes, worked out when its first triangle turns out to cover a
    // pixel centre: a polygon none of whose triangles does (many, in a dense mesh) never needs them.
    bool prepared = false;
    std::uint32_t id = 0;
    Program program = Program::Constant;
    Vec3f extra;
    const int* index = nullptr;
    int n_attr = 0, n_const = 0, side = 0, uv_planes = 0, tangent_planes = 0;

    // Set up against the whole viewport, so that a triangle's planes do not depend on the bands.
    // The polygon fanned into triangles (corner 0, k, k + 1) as for_each_fan_triangle does, with
    // the barycentric basis computed once per triangle for its depth and attribute planes.
    const std::uint32_t* fan = part.corners.data() + poly.first;
    const ScreenVertex& v0 = list.vertex(part, fan[0]);
    const float* a0 = list.attributes_of(part, fan[0]);
    const float z0 = persp ? v0.depth : 1.0f;
    for (int k = 1; k + 1 < poly.count; ++k) {
      const ScreenVertex& v1 = list.vertex(part, fan[k]);
      const ScreenVertex& v2 = list.vertex(part, fan[k + 1]);
      const Vec2f xy[3] = {{v0.x, v0.y}, {v1.x, v1.y}, {v2.x, v2.y}};
      RasterTriangle tri;
      if (!detail::setup_edges(xy, viewport, tri)) continue;
      if (tri.bounds.intersect(band).empty()) continue;
      if (std::max(tri.bounds.y0, row_begin) >= band.y0) ++rasterized;
      // (Counted as set up all the same, so that the statistics do not depend on this shortcut.)
      if (!detail::covers_a_centre(tri)) continue;
      if (!prepared && gouraud && poly.mesh == facts_mesh && facts.plain) {
        // Gouraud shading, another polygon of the mesh last prepared, untextured and unshadowed:
        // the record's material, program and model are those the last one left in `rec`, and
        // only the side is the polygon's own (what the general preparation below would find).
        prepared = true;
        id = with_ids ? poly_base[p] + static_cast<std::uint32_t>(&poly - part.polygons.data()) : 0;
        program = Program::Gouraud;
        side = poly.flags & ScreenPolygon::kBackFacing ? 1 : 0;
      }
      if (!prepared) {
        prepared = true;
        id = with_ids ? poly_base[p] + static_cast<std::uint32_t>(&poly - part.polygons.data()) : 0;
        const MeshData& md = meshes[poly.mesh];
        if (poly.mesh != facts_mesh) {
          facts_mesh = poly.mesh;
          facts = {md.material, plain(md.material), !samplers[md.material].empty(), shading->model(md.material)};
        }
        const std::uint32_t material = facts.material;
        const bool back = poly.flags & ScreenPolygon::kBackFacing;
        const bool textured = facts.textured;
        // (The curved flag only where the hybrid mode reads it: a byte per triangle not fetched.)
        program = choose_program(options.shading, facts.plain, hybrid && md.curved[poly.triangle] != 0);
        const bool flat = options.shading == ShadingMode::Flat;
        rec.material = static_cast<std::uint16_t>(material);
        rec.program = program;
        rec.model = facts.model;
        // The face normal (the extra plane, or flat shading's): Gouraud's program has no use for it.
        if (program != Program::Gouraud) extra = back ? -md.face_normals[poly.triangle] : md.face_normals[poly.triangle];
        // Flat shading: the model once per face, at the centroid of its source triangle.
        if (flat) {
          const auto& t = md.triangles[poly.triangle];
          const Vec3f centroid = (md.positions[t[0]] + md.positions[t[1]] + md.positions[t[2]]) * (1.0f / 3.0f);
          const Vec3f n = extra;
          const Vec3f tangent = md.tangents.empty() ? Vec3f{} : md.tangents[t[0]] + md.tangents[t[1]] + md.tangents[t[2]];
          with_reflection_model(rec.model, [&](auto model) {
            constexpr ReflectionModel M = decltype(model)::value;
            if (program == Program::Constant)
              extra = shading->color<M>(material, centroid, n, tangent);
            else
              shading->terms<M>(material, centroid, n, face_terms, tangent);
          });
        }
        // Which attributes become planes.
        side = back ? 1 : 0;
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
        uv_planes = (program == Program::Terms || program == Program::Phong) && textured ? 2 : 0;
        // Phong on an anisotropic UV mesh: its u direction too, after the uvs (fragment_programs.cpp).
        tangent_planes = program == Program::Phong && layout.tangent >= 0 && !md.tangents.empty() ? 3 : 0;
      }
      const detail::PlaneBasis basis = detail::plane_basis(tri);
      const float* a1 = list.attributes_of(part, fan[k]);
      const float* a2 = list.attributes_of(part, fan[k + 1]);
      // Attribute planes: a·ζ under perspective (divided by ζ = 1/w per pixel: perspective-correct),
      // a itself under a parallel projection (w = 1).
      int n = 0;
      const float z1 = persp ? v1.depth : 1.0f, z2 = persp ? v2.depth : 1.0f;
      if (program == Program::Gouraud) {
        // The common case on its own: the depth and the three colour channels, no other plane,
        // set up together (basis_planes4).
        const int* g = gouraud_index[side];
        va[0] = v0.depth, vb[0] = v1.depth, vc[0] = v2.depth;
        for (int c = 0; c < 3; ++c) va[c + 1] = a0[g[c]] * z0, vb[c + 1] = a1[g[c]] * z1, vc[c + 1] = a2[g[c]] * z2;
        ScreenPlane planes4[4];
        detail::basis_planes4(basis, va, vb, vc, planes4);
        tri.depth = planes4[0];
        for (int c = 0; c < 3; ++c) pl[c] = planes4[c + 1];
        rec.edges = tri;
        rec.plane_count = 3;
        rec.narrow = detail::narrow_walk(tri);
        record_bins.add(p, tri.bounds, rec);
        plane_bins.add(p, tri.bounds, pl, 3);
        if (with_ids) id_bins.add(p, tri.bounds, id);
        continue;
      }
      {
        const float depth[3] = {v0.depth, v1.depth, v2.depth};
        detail::basis_planes(basis, depth, depth + 1, depth + 2, 1, &tri.depth);
      }
      for (int c = 0; c < n_const; ++c, ++n) va[n] = face_terms[c] * z0, vb[n] = face_terms[c] * z1, vc[n] = face_terms[c] * z2;
      for (int c = 0; c < n_attr; ++c, ++n) va[n] = a0[index[c]] * z0, vb[n] = a1[index[c]] * z1, vc[n] = a2[index[c]] * z2;
      for (int c = 0; c < uv_planes; ++c, ++n)
        va[n] = a0[layout.uv + c] * z0, vb[n] = a1[layout.uv + c] * z1, vc[n] = a2[layout.uv + c] * z2;
      for (int c = 0; c < tangent_planes; ++c, ++n)
        va[n] = a0[layout.tangent + c] * z0, vb[n] = a1[layout.tangent + c] * z1, vc[n] = a2[layout.tangent + c] * z2;
      detail::basis_planes(basis, va, vb, vc, n, pl);
      if (program != Program::Gouraud) pl[n++] = {extra.x, extra.y, extra.z};
      rec.edges = tri;
      rec.plane_count = static_cast<std::uint8_t>(n);
      rec.narrow = detail::narrow_walk(tri);
      record_bins.add(p, tri.bounds, rec);
      plane_bins.add(p, tri.bounds, pl, static_cast<std::size_t>(n));
      if (with_ids) id_bins.add(p, tri.bounds, id);
    }
  }
  part_rasterized[p] += rasterized;
}

}  // namespace softgfx
