// Object → world-space triangles (see tessellate.h).  Normals transform by the inverse transpose
// of the object's linear part; a mirroring transform (det < 0) reverses the windings so that the
// fronts still face the side the normals point to.
#include <softgfx/scene/tessellate.h>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <optional>
#include <span>
#include <unordered_map>

#include <softgfx/geometry/bezier_surface.h>
#include <softgfx/geometry/mesh_primitives.h>
#include <softgfx/geometry/normals.h>
#include <softgfx/geometry/teapot.h>
#include <softgfx/util/error.h>

namespace softgfx {
namespace {

template <class... F> struct Overloaded : F... { using F::operator()...; };
template <class... F> Overloaded(F...) -> Overloaded<F...>;

// Appends vertices given in object space to a TriangleMesh, in world space.
class Builder {
 public:
  Builder(TriangleMesh& out, const Mat4& transform)
      : out_(out), m_(transform), normal_m_(transpose(inverse_or_identity(transform))),
        mirrored_(determinant(transform) < 0) {}

  std::uint32_t vertex(Vec3 p, Vec3 n) {
    out_.positions.push_back(to_float(apply_affine(m_, p)));
    const Vec3 wn = apply_normal(normal_m_, n);
    out_.normals.push_back(to_float(length_squared(wn) > 0 ? normalize(wn) : Vec3{}));
    return static_cast<std::uint32_t>(out_.positions.size() - 1);
  }
  std::uint32_t vertex(Vec3 p, Vec3 n, Vec2 uv) {
    out_.uvs.push_back({float(uv.x), float(uv.y)});
    return vertex(p, n);
  }
  // a, b, c counterclockwise seen from the front in object space.
  void triangle(std::uint32_t a, std::uint32_t b, std::uint32_t c) {
    if (a == b || b == c || a == c) return;
    if (mirrored_) std::swap(b, c);
    out_.triangles.push_back({a, b, c});
  }

 private:
  static Mat4 inverse_or_identity(const Mat4& m) {
    try {
      return inverse(m);
    } catch (const Error&) {
      return Mat4::identity();  // a flattening transform: normals cannot follow it
    }
  }
  TriangleMesh& out_;
  Mat4 m_, normal_m_;
  bool mirrored_;
};

// A face whose corners use the same index for position, normal and texture coordinate.
void add_attributed_face(Mesh& m, std::initializer_list<std::uint32_t> v) {
  const std::span<const std::uint32_t> idx(v.begin(), v.size());
  m.add_face(idx, idx, idx);
}

// UV sphere: vertex (i, j) at polar angle θ = π·i/R from +y and azimuth φ = 2π·j/S, normal
// (p − c)/r exact; the seam column j = S repeats j = 0 with u = 1.  The band quads (i, j),
// (i+1, j), (i+1, j+1), (i, j+1) are counterclockwise seen from outside; at the poles they are
// triangles.
Mesh sphere_mesh(const SphereShape& s, int segments) {
  const int S = std::max(segments, 3), R = std::max(S / 2, 2);
  Mesh m;
  m.reserve(static_cast<std::size_t>((R + 1) * (S + 1)), static_cast<std::size_t>(R * S), static_cast<std::size_t>(4 * R * S));
  for (int i = 0; i <= R; ++i) {
    const double theta = std::numbers::pi * i / R;
    for (int j = 0; j <= S; ++j) {
      const double phi = 2 * std::numbers::pi * (j == S ? 0 : j) / S;
      const Vec3 dir{std::sin(theta) * std::cos(phi), std::cos(theta), -std::sin(theta) * std::sin(phi)};
      m.add_vertex(s.center + dir * s.radius);
      m.normals.push_back(dir);
      m.texcoords.push_back({double(j) / S, 1.0 - double(i) / R});
    }
  }
  auto at = [&](int i, int j) { return static_cast<std::uint32_t>(i * (S + 1) + j); };
  for (int i = 0; i < R; ++i)
    for (int j = 0; j < S; ++j) {
      const std::uint32_t p00 = at(i, j), p01 = at(i, j + 1), p10 = at(i + 1, j), p11 = at(i + 1, j + 1);
      if (i == 0) add_attributed_face(m, {p00, p10, p11});
      else if (i == R - 1) add_attributed_face(m, {p00, p11, p01});
      else add_attributed_face(m, {p00, p10, p11, p01});
    }
  return m;
}

// The parallelogram with its normal edge1 × edge2 and (u, v) from (0, 0) at the corner.
Mesh quad_mesh(const QuadShape& q) {
  Mesh m;
  for (Vec3 p : {q.corner, q.corner + q.edge1, q.corner + q.edge1 + q.edge2, q.corner + q.edge2}) m.add_vertex(p);
  const Vec3 n = normalize(cross(q.edge1, q.edge2));
  m.normals.assign(4, n);
  m.texcoords = {{0, 0}, {1, 0}, {1, 1}, {0, 1}};
  add_attributed_face(m, {0, 1, 2, 3});
  return m;
}

// An indexed mesh: corners with the same (position, normal, texcoord) share an output vertex.
// The faces drawn: all, or those of one MTL material (MeshShape::face_material).
struct FaceFilter {
  std::optional<std::uint32_t> material;
  bool keeps(const Mesh& m, std::uint32_t face) const {
    if (!material) return true;
    const std::uint32_t f = face < m.face_materials.size() ? m.face_materials[face] : kNoIndex;
    return f == *material || (*material == kNoIndex && f >= m.materials.size());
  }
};

// Every corner has an index (and the array is not empty).
bool every_corner(const std::vector<std::uint32_t>& idx) {
  return !idx.empty() && std::find(idx.begin(), idx.end(), kNoIndex) == idx.end();
}

// The mesh with vertex normals at every corner: its own, or area-weighted ones within the crease
// angle.  `storage` keeps a computed copy.
const Mesh& with_normals(const Mesh& source, double crease_angle_deg, Mesh& storage) {
  if (source.has_normals() && every_corner(source.normal_indices)) return source;
  storage = source;
  compute_vertex_normals(storage, {NormalWeighting::Area, crease_angle_deg});
  return storage;
}

// Triangles [begin, end) of `tri` (a triangulation of m, which has a normal at every corner) that
// the filter keeps.
void emit_triangles(const Mesh& m, const Triangulation& tri, std::size_t begin, std::size_t end, bool uvs,
                    const FaceFilter& filter, bool baked, Builder& b, TriangleMesh& out) {
  struct Key {
    std::uint32_t p, n, t;
    bool operator==(const Key&) const = default;
  };
  struct KeyHash {
    std::size_t operator()(const Key& k) const {
      return (std::size_t(k.p) * 0x9E3779B97F4A7C15ull) ^ (std::size_t(k.n) * 0xC2B2AE3D27D4EB4Full) ^ k.t;
    }
  };
  std::unordered_map<Key, std::uint32_t, KeyHash> vertex_of;
  // Sized by the triangles drawn, not the mesh: a part of a split mesh may be a single face.
  vertex_of.reserve(std::min(m.positions.size() * 2, 3 * (end - begin)));
  out.triangles.reserve(end - begin);
  auto corner_vertex = [&](std::uint32_t c) {
    const Key k{m.position_indices[c], m.normal_indices[c], uvs ? m.texcoord_indices[c] : kNoIndex};
    auto [it, inserted] = vertex_of.try_emplace(k, 0);
    if (inserted) {
      it->second = uvs ? b.vertex(m.positions[k.p], m.normals[k.n], m.texcoords[k.t])
                       : b.vertex(m.positions[k.p], m.normals[k.n]);
      if (baked) out.colors.push_back(to_float(m.colors[k.p]));
    }
    return it->second;
  };
  for (std::size_t i = begin; i < end; ++i) {
    if (!filter.keeps(m, tri.faces[i])) continue;
    const auto& t = tri.corners[i];
    const std::uint32_t a = corner_vertex(t[0]), bb = corner_vertex(t[1]), c = corner_vertex(t[2]);
    b.triangle(a, bb, c);
  }
}

void tessellate_mesh(const Mesh& source, double crease_angle_deg, const FaceFilter& filter, bool baked, Builder& b,
                     TriangleMesh& out) {
  Mesh storage;
  const Mesh& m = with_normals(source, crease_angle_deg, storage);
  const Triangulation tri = triangulate(m);
  emit_triangles(m, tri, 0, tri.corners.size(), m.has_texcoords() && every_corner(m.texcoord_indices), filter, baked,
                 b, out);
}

// The prepared parts of a split mesh, when `object` is one of them.
const MeshParts* parts_of(const SceneObject& object, std::uint32_t& part) {
  const auto* shape = std::get_if<MeshShape>(&object.shape);
  if (!shape || !shape->parts || !shape->face_material) return nullptr;
  part = shape->parts->part(*shape->face_material);
  return shape->parts.get();
}

// The object's polygons in object space: the MeshShape's own mesh, or a generated one kept in
// `storage`, and how to treat it.
struct ObjectPolygons {
  const Mesh* mesh = nullptr;
  double crease_angle_deg = 180;  // for meshes without normals
  enum Closed { Open, Solid, FromTopology } closed = Open;
  FaceFilter faces{};             // of `mesh`, the ones that belong to the object
};

// Whether a shape's surface is closed: solids always, quads never, the others by their topology.
ObjectPolygons::Closed shape_closure(const Shape& shape) {
  return std::visit(Overloaded{[](const SphereShape&) { return ObjectPolygons::Solid; },
                               [](const BoxShape&) { return ObjectPolygons::Solid; },
                               [](const QuadShape&) { return ObjectPolygons::Open; },
                               [](const auto&) { return ObjectPolygons::FromTopology; }},
                    shape);
}

ObjectPolygons object_polygons(const SceneObject& object, const TessellationLevels& levels, Mesh& storage) {
  const int steps = object.tessellation > 0 ? object.tessellation : levels.patch_steps;
  const int segments = object.tessellation > 0 ? object.tessellation : levels.sphere_segments;
  const ObjectPolygons::Closed closure = shape_closure(object.shape);
  auto generated = [&](Mesh m) {
    storage = std::move(m);
    return ObjectPolygons{&storage, 180, closure};
  };
  static const Mesh kEmpty;
  return std::visit(
      Overloaded{
          [&](const MeshShape& s) {
            return ObjectPolygons{s.mesh ? s.mesh.get() : &kEmpty, s.crease_angle_deg, closure, {s.face_material}};
          },
          [&](const SphereShape& s) { return generated(sphere_mesh(s, segments)); },
          [&](const QuadShape& s) { return generated(quad_mesh(s)); },
          // One normal per face (crease 0): no smoothing across the 90° edges.
          [&](const BoxShape& s) {
            ObjectPolygons p = generated(make_box(s.min, s.max));
            p.crease_angle_deg = 0;
            return p;
          },
          // Patches welded along shared borders, with the patches' exact normals.
          [&](const TeapotShape&) {
            return generated(tessellate(teapot_patches(), {steps, steps, true}));
          },
          [&](const BezierShape& s) {
            return generated(tessellate(std::span<const BezierPatch>(s.patches), {steps, steps, true}));
          }},
      object.shape);
}

struct PositionHash {
  std::size_t operator()(const Vec3& p) const {
    const std::hash<double> h;
    return h(p.x) * 73856093u ^ h(p.y) * 19349663u ^ h(p.z) * 83492791u;
  }
};

}  // namespace

std::uint32_t MeshParts::part(std::uint32_t m) const {
  const auto n = static_cast<std::uint32_t>(mesh->materials.size());
  return m < n ? m : n;
}

std::shared_ptr<const MeshParts> make_mesh_parts(std::shared_ptr<const Mesh> mesh, double crease_angle_deg) {
  auto p = std::make_shared<MeshParts>();
  Mesh storage;
  const Mesh& src = with_normals(*mesh, crease_angle_deg, storage);
  p->mesh = &src == mesh.get() ? std::move(mesh) : std::make_shared<const Mesh>(std::move(storage));
  const Mesh& m = *p->mesh;
  p->uvs = m.has_texcoords() && every_corner(m.texcoord_indices);
  p->closed = is_closed_surface(m);
  const std::uint32_t parts = p->part(kNoIndex) + 1;
  auto part_of_face = [&](std::uint32_t f) {
    return p->part(f < m.face_materials.size() ? m.face_materials[f] : kNoIndex);
  };
  // Counting sorts by part (stable: each part keeps the order in which the faces come).
  auto group = [&](std::size_t n, auto face_of, std::vector<std::uint32_t>& start, auto place) {
    start.assign(parts + 1, 0);
    for (std::size_t i = 0; i < n; ++i) ++start[part_of_face(face_of(i)) + 1];
    for (std::uint32_t k = 0; k < parts; ++k) start[k + 1] += start[k];
    std::vector<std::uint32_t> next(start.begin(), start.end() - 1);
    for (std::size_t i = 0; i < n; ++i) place(i, next[part_of_face(face_of(i))]++);
  };
  const auto nf = static_cast<std::uint32_t>(m.face_count());
  p->faces.resize(nf);
  group(nf, [](std::size_t f) { return static_cast<std::uint32_t>(f); }, p->face_start,
        [&](std::size_t f, std::uint32_t at) { p->faces[at] = static_cast<std::uint32_t>(f); });
  const Triangulation tri = triangulate(m);
  p->triangles.corners.resize(tri.corners.size());
  p->triangles.faces.resize(tri.faces.size());
  group(tri.corners.size(), [&](std::size_t i) { return tri.faces[i]; }, p->triangle_start,
        [&](std::size_t i, std::uint32_t at) {
          p->triangles.corners[at] = tri.corners[i];
          p->triangles.faces[at] = tri.faces[i];
        });
  return p;
}

bool is_closed_surface(const Mesh& mesh) {
  // Weld equal positions (files often split vertices along texture seams).
  std::unordered_map<Vec3, std::uint32_t, PositionHash> index_of;
  index_of.reserve(mesh.positions.size());
  std::vector<std::uint32_t> remap(mesh.positions.size());
  std::vector<Vec3> welded;
  for (std::size_t i = 0; i < mesh.positions.size(); ++i) {
    auto [it, inserted] = index_of.try_emplace(mesh.positions[i], static_cast<std::uint32_t>(welded.size()));
    if (inserted) welded.push_back(mesh.positions[i]);
    remap[i] = it->second;
  }
  // Watertight and consistently oriented ⇔ every directed edge a → b occurs exactly once and so
  // does its reverse b → a (each edge has two faces that traverse it in opposite directions).
  std::vector<std::uint64_t> edges;
  edges.reserve(mesh.corner_count());
  auto key = [](std::uint32_t a, std::uint32_t b) { return (std::uint64_t(a) << 32) | b; };
  for (std::size_t f = 0; f < mesh.face_count(); ++f) {
    const auto face = mesh.face(f);
    for (std::size_t k = 0; k < face.size(); ++k) {
      const std::uint32_t a = remap[face[k]], b = remap[face[(k + 1) % face.size()]];
      if (a != b) edges.push_back(key(a, b));  // a zero-length side is no edge
    }
  }
  if (edges.empty()) return false;
  std::sort(edges.begin(), edges.end());
  if (std::adjacent_find(edges.begin(), edges.end()) != edges.end()) return false;
  for (std::uint64_t e : edges) {
    const std::uint64_t reverse = key(static_cast<std::uint32_t>(e), static_cast<std::uint32_t>(e >> 32));
    if (!std::binary_search(edges.begin(), edges.end(), reverse)) return false;
  }
  // Outward: the signed volume Σ a·(b × c)/6 over a fan of every face is positive.
  double volume = 0;
  for (std::size_t f = 0; f < mesh.face_count(); ++f) {
    const auto face = mesh.face(f);
    const Vec3 a = welded[remap[face[0]]];
    for (std::size_t k = 1; k + 1 < face.size(); ++k)
      volume += dot(a, cross(welded[remap[face[k]]], welded[remap[face[k + 1]]]));
  }
  return volume > 0;
}

TriangleMesh tessellate(const SceneObject& object, const TessellationLevels& levels) {
  Mesh storage;
  const ObjectPolygons p = object_polygons(object, levels, storage);
  TriangleMesh out;
  out.material = object.material;
  Builder b(out, object.transform);
  const auto* shape = std::get_if<MeshShape>(&object.shape);
  const bool baked = shape && shape->baked_radiance && p.mesh->colors.size() == p.mesh->positions.size();
  std::uint32_t k = 0;
  if (const MeshParts* parts = parts_of(object, k)) {
    // One part of a split mesh: only its own triangles, from the work done once for the mesh.
    emit_triangles(*parts->mesh, parts->triangles, parts->triangle_start[k], parts->triangle_start[k + 1], parts->uvs,
                   {}, baked, b, out);
    out.closed = parts->closed;
    return out;
  }
  tessellate_mesh(*p.mesh, p.crease_angle_deg, p.faces, baked, b, out);
  out.closed = p.closed == ObjectPolygons::Solid || (p.closed == ObjectPolygons::FromTopology && is_closed_surface(*p.mesh));
  return out;
}

Mesh object_mesh(const SceneObject& object, const TessellationLevels& levels) {
  Mesh storage;
  const ObjectPolygons p = object_polygons(object, levels, storage);
  if (!p.faces.material) return p.mesh == &storage ? std::move(storage) : *p.mesh;
  std::uint32_t k = 0;
  if (const MeshParts* parts = parts_of(object, k)) {
    // One part of a split mesh: its faces over the positions they use (in their order in the
    // file), so that the parts of a mesh with many materials do not each copy all positions.
    const Mesh& m = *p.mesh;
    const std::span<const std::uint32_t> faces(parts->faces.data() + parts->face_start[k],
                                               parts->face_start[k + 1] - parts->face_start[k]);
    std::vector<std::uint32_t> used;
    for (std::uint32_t f : faces)
      for (std::uint32_t v : m.face(f)) used.push_back(v);
    std::sort(used.begin(), used.end());
    used.erase(std::unique(used.begin(), used.end()), used.end());
    Mesh part;
    part.positions.reserve(used.size());
    for (std::uint32_t v : used) part.positions.push_back(m.positions[v]);
    std::vector<std::uint32_t> face;
    for (std::uint32_t f : faces) {
      face.clear();
      for (std::uint32_t v : m.face(f))
        face.push_back(static_cast<std::uint32_t>(std::lower_bound(used.begin(), used.end(), v) - used.begin()));
      part.add_face(face);
    }
    return part;
  }
  // One material's faces: positions kept whole (indices stay valid), other attributes dropped.
  Mesh part;
  part.positions = p.mesh->positions;
  for (std::uint32_t f = 0; f < p.mesh->face_count(); ++f)
    if (p.faces.keeps(*p.mesh, f)) part.add_face(p.mesh->face(f));
  return part;
}

Mesh world_polygons(const SceneObject& object, const TessellationLevels& levels) {
  return transformed(object_mesh(object, levels), object.transform);
}

Mesh world_mesh(const Scene& scene, const TessellationLevels& levels) {
  Mesh all;
  for (const SceneObject& o : scene.objects) {
    const Mesh m = world_polygons(o, levels);
    const auto base = static_cast<std::uint32_t>(all.positions.size());
    all.positions.insert(all.positions.end(), m.positions.begin(), m.positions.end());
    std::vector<std::uint32_t> face;
    for (std::size_t f = 0; f < m.face_count(); ++f) {
      face.clear();
      for (std::uint32_t v : m.face(f)) face.push_back(base + v);
      all.add_face(face);
    }
  }
  return all;
}

bool is_analytic(const SceneObject& object) {
  return std::holds_alternative<SphereShape>(object.shape) || std::holds_alternative<QuadShape>(object.shape) ||
         std::holds_alternative<BoxShape>(object.shape);
}

TriangleMesh prepare_object(const SceneObject& object, const TessellationLevels& levels, AnalyticShapes analytic) {
  if (analytic == AnalyticShapes::Tessellate || !is_analytic(object)) return tessellate(object, levels);
  // Kept exact: no triangles; closed as its tessellation would be (solids closed, quads open).
  TriangleMesh out;
  out.material = object.material;
  out.closed = shape_closure(object.shape) == ObjectPolygons::Solid;
  return out;
}

PreparedScene prepare_scene(const Scene& scene, const TessellationLevels& levels, AnalyticShapes analytic) {
  PreparedScene prepared;
  prepared.meshes.reserve(scene.objects.size());
  for (std::size_t i = 0; i < scene.objects.size(); ++i) {
    prepared.meshes.push_back(prepare_object(scene.objects[i], levels, analytic));
    prepared.meshes.back().object = static_cast<std::uint32_t>(i);
  }
  return prepared;
}

std::vector<TriangleMesh> tessellate(const Scene& scene, const TessellationLevels& options) {
  return prepare_scene(scene, options).meshes;
}

std::size_t triangle_count(const std::vector<TriangleMesh>& meshes) {
  std::size_t n = 0;
  for (const TriangleMesh& m : meshes) n += m.triangles.size();
  return n;
}

}  // namespace softgfx
