// Object → world-space triangles (see tessellate.h).  Normals transform by the inverse transpose
// of the object's linear part; a mirroring transform (det < 0) reverses the windings so that the
// fronts still face the side the normals point to.
#include <softgfx/scene/tessellate.h>

#include <algorithm>
#include <bit>
#include <cmath>
#include <optional>
#include <span>
#include <unordered_map>
#include <utility>

#include <softgfx/geometry/bezier_surface.h>
#include <softgfx/geometry/closed_surface.h>
#include <softgfx/geometry/mesh_primitives.h>
#include <softgfx/geometry/mesh_tangents.h>
#include <softgfx/geometry/normals.h>
#include <softgfx/geometry/shape_u_directions.h>
#include <softgfx/geometry/teapot.h>
#include <softgfx/geometry/uv_tangent_terms.h>
#include <softgfx/math/detail/unit_vectors4.h>
#include <softgfx/scene/shape_meshes.h>
#include <softgfx/util/error.h>
#include <softgfx/util/overloaded.h>
#include <softgfx/util/prefault.h>

namespace softgfx {
namespace {


// A generated shape's u directions in object space (shape_u_directions.h), per output vertex key:
// by its texture coordinate (spheres, quads, patches) or, for a box, by its face's normal.
struct UDirections {
  std::vector<Vec3> per_texcoord;
  bool by_face_normal = false;
  Vec3 at(Vec3 normal, std::uint32_t texcoord) const {
    if (by_face_normal) return box_face_u_direction(normal);
    return texcoord < per_texcoord.size() ? per_texcoord[texcoord] : Vec3{};
  }
};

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
  // The last vertex's u direction, given in object space (that of the vertex of object-space
  // normal n and texture coordinate `texcoord`): ∂(Mp)/∂u = M·∂p/∂u (the linear part), made
  // orthogonal to the vertex normal (Gram–Schmidt) and unit, or zero where none is left.
  void tangent(const UDirections& u, Vec3 n, std::uint32_t texcoord) {
    const Vec3 wt = apply_direction(m_, u.at(n, texcoord));
    Vec3 wn = apply_normal(normal_m_, n);  // the vertex normal, as vertex() made it
    if (length_squared(wn) > 0) wn = normalize(wn);
    const Vec3 o = wt - wn * dot(wn, wt);
    const double len = length(o);
    out_.tangents.push_back(len > 0 && len > 1e-9 * length(wt) ? to_float(o / len) : Vec3f{});
  }
  // Room for `count` more vertices, each then set by vertex_at; returns the first one's index.
  std::uint32_t grow(std::size_t count) {
    const std::size_t first = out_.positions.size();
    // Fresh arrays: their pages mapped in one call each (util/prefault.h), then zeroed and set.
    out_.positions.reserve(first + count);
    out_.normals.reserve(first + count);
    prefault_pages(out_.positions.data() + first, count * sizeof(Vec3f));
    prefault_pages(out_.normals.data() + first, count * sizeof(Vec3f));
    out_.positions.resize(first + count);
    out_.normals.resize(first + count);
    return static_cast<std::uint32_t>(first);
  }
  // Vertex v (made room for by grow) as vertex(p, n) makes it: apply_affine, and apply_normal's
  // products and sums in its order, inline.
  void vertex_at(std::uint32_t v, Vec3 p, Vec3 n) {
    out_.positions[v] = to_float(apply_affine(m_, p));
    const Mat4& it = normal_m_;
    const Vec3 wn{it.m[0][0] * n.x + it.m[0][1] * n.y + it.m[0][2] * n.z,
                  it.m[1][0] * n.x + it.m[1][1] * n.y + it.m[1][2] * n.z,
                  it.m[2][0] * n.x + it.m[2][1] * n.y + it.m[2][2] * n.z};
    out_.normals[v] = to_float(length_squared(wn) > 0 ? normalize(wn) : Vec3{});
  }
  // vertex_at for four vertices, their normals made unit together (detail/unit_vectors4.h: the
  // same bits as vertex_at's scalar normalize).
  void vertices_at(const std::uint32_t (&v)[4], const Vec3 (&p)[4], const Vec3 (&n)[4]) {
    const Mat4& it = normal_m_;
    detail::Vec3Lanes4 wn;
    for (int k = 0; k < 4; ++k) {
      out_.positions[v[k]] = to_float(apply_affine(m_, p[k]));
      wn.x[k] = it.m[0][0] * n[k].x + it.m[0][1] * n[k].y + it.m[0][2] * n[k].z;
      wn.y[k] = it.m[1][0] * n[k].x + it.m[1][1] * n[k].y + it.m[1][2] * n[k].z;
      wn.z[k] = it.m[2][0] * n[k].x + it.m[2][1] * n[k].y + it.m[2][2] * n[k].z;
    }
    detail::make_unit4<detail::NotUnit::Zero>(wn);
    for (int k = 0; k < 4; ++k) out_.normals[v[k]] = to_float(Vec3{wn.x[k], wn.y[k], wn.z[k]});
  }
  void reserve(std::size_t vertices, bool uvs, bool colors) {
    out_.positions.reserve(vertices);
    out_.normals.reserve(vertices);
    if (uvs) out_.uvs.reserve(vertices);
    if (colors) out_.colors.reserve(vertices);
  }
  std::uint32_t vertex(Vec3 p, Vec3 n, Vec2 uv) {
    out_.uvs.push_back({float(uv.x), float(uv.y)});
    return vertex(p, n);
  }
  // A position as vertex() stores it, and whether triangle() reverses the windings.
  Vec3f world_position(Vec3 p) const { return to_float(apply_affine(m_, p)); }
  bool mirrored() const { return mirrored_; }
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

// The output vertex of each corner key (position, normal, texcoord), numbered in the order the
// keys first occur.  Flat: per position the chain of the output vertices made from it (almost
// always one), so a lookup is a few array reads, not a hash of the key.  O(positions) to set up:
// for a range of triangles that uses few of the mesh's positions (a part of a split mesh) a hash
// map sized by the range is used instead — the same numbering either way.
class CornerVertexMap {
 public:
  // `by_position`: the caller's n and t are functions of p (normals indexed per position, no
  // texture coordinates), so head_ maps a position straight to its one vertex.
  CornerVertexMap(std::size_t positions, std::size_t corners, bool by_position)
      : flat_(is_flat(positions, corners)), by_position_(flat_ && by_position) {
    if (flat_) {
      head_.assign(positions, kNoIndex);
      if (!by_position_) entries_.reserve(std::min(positions, corners));  // one vertex per position is usual
    } else {
      hashed_.reserve(corners);
    }
  }
  bool flat() const { return flat_; }
  // Whether a map for `corners` corners over `positions` positions is the flat one.
  static bool is_flat(std::size_t positions, std::size_t corners) { return positions <= 8 * corners + 64; }
  // The vertex of key (p, n, t): found, or made by make() and remembered.
  template <class Make> std::uint32_t get(std::uint32_t p, std::uint32_t n, std::uint32_t t, Make make) {
    if (!flat_) {
      auto [it, inserted] = hashed_.try_emplace(Key{p, n, t}, 0);
      if (inserted) it->second = make();
      return it->second;
    }
    if (by_position_) {
      if (head_[p] == kNoIndex) head_[p] = make();
      return head_[p];
    }
    for (std::uint32_t e = head_[p]; e != kNoIndex; e = entries_[e].next)
      if (entries_[e].n == n && entries_[e].t == t) return entries_[e].vertex;
    const std::uint32_t vertex = make();
    entries_.push_back({n, t, vertex, head_[p]});
    head_[p] = static_cast<std::uint32_t>(entries_.size() - 1);
    return vertex;
  }

 private:
  struct Key {
    std::uint32_t p, n, t;
    bool operator==(const Key&) const = default;
  };
  struct KeyHash {
    std::size_t operator()(const Key& k) const {
      return (std::size_t(k.p) * 0x9E3779B97F4A7C15ull) ^ (std::size_t(k.n) * 0xC2B2AE3D27D4EB4Full) ^ k.t;
    }
  };
  struct Entry {
    std::uint32_t n, t, vertex, next;
  };
  bool flat_, by_position_;
  std::vector<std::uint32_t> head_;  // per position: its latest entry (by_position_: its vertex), or kNoIndex
  std::vector<Entry> entries_;
  std::unordered_map<Key, std::uint32_t, KeyHash> hashed_;
};

// Calls visit(c0, c1, c2) with the corners of each triangle of `tri` [begin, end) that the filter
// keeps (no `tri`: m is all triangles, face f = corners 3f, 3f+1, 3f+2) and, unless `whole`, that
// is an output triangle within `window`; returns the count of output triangles (unless `whole`).
// An output triangle is one whose three corners are three vertices: a corner's vertex is its key
// (position, normal, texture coordinate), and within one face two corners at one position get
// one computed normal (each corner's sum then takes the same faces: its own face is within the
// crease angle of itself), so comparing positions, texture coordinates and `key_normal` (the
// file's corner normals, or empty for computed ones) decides it without computing the normals.
template <class Visit>
std::size_t for_each_window_triangle(const Mesh& m, const Triangulation* tri, std::size_t begin, std::size_t end,
                                     bool uvs, const FaceFilter& filter, const TriangleWindow& window, bool whole,
                                     const std::vector<std::uint32_t>& key_normal, Visit visit) {
  auto same_vertex = [&](std::uint32_t ca, std::uint32_t cb) {
    return m.position_indices[ca] == m.position_indices[cb] &&
           (!uvs || m.texcoord_indices[ca] == m.texcoord_indices[cb]) &&
           (key_normal.empty() || key_normal[ca] == key_normal[cb]);
  };
  std::size_t output = 0;  // output triangles so far
  for (std::size_t i = begin; i < end; ++i) {
    const auto face = tri ? tri->faces[i] : static_cast<std::uint32_t>(i);
    if (!filter.keeps(m, face)) continue;
    const auto c0 = tri ? tri->corners[i][0] : static_cast<std::uint32_t>(3 * i);
    const auto c1 = tri ? tri->corners[i][1] : c0 + 1, c2 = tri ? tri->corners[i][2] : c0 + 2;
    if (!whole) {
      if (same_vertex(c0, c1) || same_vertex(c1, c2) || same_vertex(c0, c2)) continue;  // not output
      const std::size_t at = output++;
      if (at < window.begin || at >= window.end) continue;
    }
    visit(c0, c1, c2);
  }
  return output;
}

// The whole of a mesh of triangles [begin, end) (face f: corners 3f .. 3f+2) with one normal per
// position (normals[position_normal[p]]) and nothing else per corner, where CornerVertexMap is
// flat and keyed by position: the same vertices, numbered in the same first-use order, and the
// same triangles as emit_triangles_of's general loop.  Two passes instead of one: the corners are
// numbered first (a table per position, no call per corner), then the vertices are made in one
// loop over the positions.
void emit_whole_triangle_list(const Mesh& m, const std::vector<Vec3>& normals,
                              const std::vector<std::uint32_t>& position_normal, std::size_t begin, std::size_t end,
                              bool baked, Builder& b, TriangleMesh& out) {
  const auto first = static_cast<std::uint32_t>(out.positions.size());
  std::vector<std::uint32_t> vertex_of(m.positions.size(), kNoIndex);  // per position: its output vertex
  std::uint32_t next = first;
  out.triangles.reserve(out.triangles.size() + (end - begin));
  prefault_pages(out.triangles.data() + out.triangles.size(), (end - begin) * sizeof(out.triangles[0]));
  const std::uint32_t* pi = m.position_indices.data();
  auto at = [&](std::uint32_t p) {
    std::uint32_t& v = vertex_of[p];
    if (v == kNoIndex) v = next++;
    return v;
  };
  for (std::size_t i = begin; i < end; ++i) {
    const std::uint32_t a = at(pi[3 * i]), bb = at(pi[3 * i + 1]), c = at(pi[3 * i + 2]);
    b.triangle(a, bb, c);
  }
  // Each used position's vertex, in place (the numbering is done: the order of making them does
  // not matter).
  b.grow(next - first);
  if (baked) out.colors.resize(next);
  // (Four at a time: their normals made unit together; the rest one by one.)
  std::uint32_t v4[4]{};
  Vec3 p4[4]{}, n4[4]{};
  int pending = 0;
  for (std::size_t p = 0; p < vertex_of.size(); ++p) {
    const std::uint32_t v = vertex_of[p];
    if (v == kNoIndex) continue;
    if (baked) out.colors[v] = to_float(m.colors[p]);
    v4[pending] = v, p4[pending] = m.positions[p], n4[pending] = normals[position_normal[p]];
    if (++pending == 4) {
      b.vertices_at(v4, p4, n4);
      pending = 0;
    }
  }
  for (int k = 0; k < pending; ++k) b.vertex_at(v4[k], p4[k], n4[k]);
}

// The triangles of `tri` [begin, end) that the filter keeps (for_each_window_triangle), with the
// per-corner normals `normals`[index of the corner]: `corner_normal`[corner], or without it
// `position_normal`[position of the corner], or with `some` (a window's computed normals) its
// normals[index_of(corner)].
// With a window, only the output triangles [window.begin, window.end) are made (the vertices they
// use numbered in first-use order, as in the whole list) and `counted` gets the whole list's
// count.
// kTangents: each new vertex also gets its u direction from `u_directions` (a separate instance,
// so that the loop of the objects without tangents is the same code as before they existed).
template <bool kTangents>
void emit_triangles_of(const Mesh& m, const std::vector<Vec3>& normals, const std::vector<std::uint32_t>& corner_normal,
                       const std::vector<std::uint32_t>& position_normal, const Triangulation* tri, std::size_t begin,
                       std::size_t end, bool uvs, const FaceFilter& filter, bool baked, Builder& b, TriangleMesh& out,
                       const TriangleWindow& window, const std::vector<std::uint32_t>& key_normal, std::size_t* counted,
                       const SomeCornerNormals* some, const UDirections* u_directions) {
  // Sized by the triangles drawn, not the mesh: a part of a split mesh may be a single face.
  const std::size_t drawn = std::min(end - begin, window.end - std::min(window.begin, window.end));
  const bool whole = window.begin == 0 && window.end == TriangleWindow{}.end && !counted;
  if (!kTangents && whole && !tri && !filter.material && corner_normal.empty() && !uvs && !some &&
      CornerVertexMap::is_flat(m.positions.size(), 3 * drawn)) {
    emit_whole_triangle_list(m, normals, position_normal, begin, end, baked, b, out);
    return;
  }
  CornerVertexMap vertex_of(m.positions.size(), 3 * drawn, corner_normal.empty() && !uvs && (!some || some->per_vertex()));
  if (vertex_of.flat() && drawn > 0) b.reserve(std::min(m.positions.size(), 3 * drawn), uvs, baked);
  out.triangles.reserve(drawn);
  auto corner_vertex = [&](std::uint32_t c) {
    const std::uint32_t p = m.position_indices[c];
    const std::uint32_t n = some ? some->index_of(m, c) : corner_normal.empty() ? position_normal[p] : corner_normal[c];
    const std::uint32_t t = uvs ? m.texcoord_indices[c] : kNoIndex;
    // Inlined into get(): left to itself GCC makes it a call per corner once the template grows
    // (about 15 instructions a corner more, measured with callgrind).
    return vertex_of.get(p, n, t, [&]() __attribute__((always_inline)) {
      const Vec3 normal = some ? some->normals[n] : normals[n];
      const std::uint32_t v = uvs ? b.vertex(m.positions[p], normal, m.texcoords[t]) : b.vertex(m.positions[p], normal);
      if (baked) out.colors.push_back(to_float(m.colors[p]));
      if constexpr (kTangents) b.tangent(*u_directions, normal, t);
      return v;
    });
  };
  if (!kTangents && whole && !tri && !filter.material && corner_normal.empty() && !uvs && !some) {
    // The common case (the whole of a mesh of triangles, normals per position, nothing else per
    // corner) with the hashed map (far more positions than corners; else emit_whole_triangle_list
    // above): the same vertices in the same order as the general loop below, without its
    // per-corner tests.  (A window needs the loop's count of output triangles.)
    const std::uint32_t* pi = m.position_indices.data();
    auto at = [&](std::uint32_t p) {
      return vertex_of.get(p, position_normal[p], kNoIndex, [&] {
        const std::uint32_t v = b.vertex(m.positions[p], normals[position_normal[p]]);
        if (baked) out.colors.push_back(to_float(m.colors[p]));
        return v;
      });
    };
    for (std::size_t i = begin; i < end; ++i) {
      const std::uint32_t a = at(pi[3 * i]), bb = at(pi[3 * i + 1]), c = at(pi[3 * i + 2]);
      b.triangle(a, bb, c);
    }
    return;
  }
  const std::size_t output =
      for_each_window_triangle(m, tri, begin, end, uvs, filter, window, whole, key_normal,
                               [&](std::uint32_t c0, std::uint32_t c1, std::uint32_t c2) {
                                 const std::uint32_t a = corner_vertex(c0), bb = corner_vertex(c1), c = corner_vertex(c2);
                                 b.triangle(a, bb, c);
                               });
  if (counted) *counted = output;
}

void emit_triangles(const Mesh& m, const std::vector<Vec3>& normals, const std::vector<std::uint32_t>& corner_normal,
                    const std::vector<std::uint32_t>& position_normal, const Triangulation* tri, std::size_t begin,
                    std::size_t end, bool uvs, const FaceFilter& filter, bool baked, Builder& b, TriangleMesh& out,
                    const TriangleWindow& window = {}, const std::vector<std::uint32_t>& key_normal = {},
                    std::size_t* counted = nullptr, const SomeCornerNormals* some = nullptr,
                    const UDirections* u_directions = nullptr) {
  if (u_directions)
    emit_triangles_of<true>(m, normals, corner_normal, position_normal, tri, begin, end, uvs, filter, baked, b, out, window,
                            key_normal, counted, some, u_directions);
  else
    emit_triangles_of<false>(m, normals, corner_normal, position_normal, tri, begin, end, uvs, filter, baked, b, out,
                             window, key_normal, counted, some, nullptr);
}

// Every face a triangle (face f: corners 3f .. 3f+2).
bool all_triangles(const Mesh& m) {
  // (Without an early exit, so that the loop is vectorized: a few instructions per 4 faces.)
  const std::uint32_t* offsets = m.face_offsets.data();
  std::size_t differ = 0;
  for (std::size_t f = 0; f < m.face_count(); ++f) differ |= offsets[f + 1] ^ (3 * (f + 1));
  return differ == 0;
}

// A window's u directions without the whole tessellation (uv_tangents over the whole list, at
// the window's vertices): a vertex sums the T of every output triangle around it, so the whole
// mesh's output triangles are walked again (counted, not made) and each one with a corner at a
// window vertex — the same key (position, normal, texture coordinate) — adds its T, computed from
// the positions and uvs Builder gives its corners, in the whole list's order and corner order.
// False (out.tangents left empty) if the window's triangles do not line up with `out`'s.
bool window_u_tangents(const Mesh& m, const Triangulation* tri, std::size_t n, const FaceFilter& filter,
                       const TriangleWindow& window, const std::vector<std::uint32_t>& key_normal,
                       const SomeCornerNormals* some, const Builder& b, TriangleMesh& out) {
  struct KeyEntry {
    std::uint32_t normal, texcoord, vertex, next;
  };
  std::vector<std::uint32_t> head(m.positions.size(), kNoIndex);  // per position: its window vertices' chain
  std::vector<KeyEntry> entries;
  auto normal_of = [&](std::uint32_t c) { return some ? some->index_of(m, c) : m.normal_indices[c]; };
  auto vertex_at = [&](std::uint32_t c) {
    const std::uint32_t p = m.position_indices[c];
    if (head[p] == kNoIndex) return kNoIndex;
    const std::uint32_t nn = normal_of(c), tt = m.texcoord_indices[c];
    for (std::uint32_t e = head[p]; e != kNoIndex; e = entries[e].next)
      if (entries[e].normal == nn && entries[e].texcoord == tt) return entries[e].vertex;
    return kNoIndex;
  };
  // Output triangle corners in the order Builder::triangle stores them (b and c swapped when mirrored).
  auto stored = [&](std::uint32_t c0, std::uint32_t c1, std::uint32_t c2) {
    return std::array<std::uint32_t, 3>{c0, b.mirrored() ? c2 : c1, b.mirrored() ? c1 : c2};
  };
  std::size_t i = 0;
  bool aligned = true;
  for_each_window_triangle(m, tri, 0, n, true, filter, window, false, key_normal,
                           [&](std::uint32_t c0, std::uint32_t c1, std::uint32_t c2) {
                             if (i >= out.triangles.size()) {
                               aligned = false;
                               return;
                             }
                             const std::array<std::uint32_t, 3> cs = stored(c0, c1, c2), vs = out.triangles[i++];
                             for (std::size_t k = 0; k < 3; ++k) {
                               const std::uint32_t found = vertex_at(cs[k]);
                               if (found == vs[k]) continue;
                               if (found != kNoIndex) aligned = false;
                               const std::uint32_t p = m.position_indices[cs[k]];
                               entries.push_back({normal_of(cs[k]), m.texcoord_indices[cs[k]], vs[k], head[p]});
                               head[p] = static_cast<std::uint32_t>(entries.size() - 1);
                             }
                           });
  if (!aligned || i != out.triangles.size()) return false;
  std::vector<Vec3> sum(out.positions.size());
  auto uv_of = [&](std::uint32_t c) {
    const Vec2 t = m.texcoords[m.texcoord_indices[c]];
    return Vec2f{float(t.x), float(t.y)};
  };
  for_each_window_triangle(m, tri, 0, n, true, filter, TriangleWindow{}, false, key_normal,
                           [&](std::uint32_t c0, std::uint32_t c1, std::uint32_t c2) {
                             const std::array<std::uint32_t, 3> cs = stored(c0, c1, c2);
                             const std::array<std::uint32_t, 3> vs{vertex_at(cs[0]), vertex_at(cs[1]), vertex_at(cs[2])};
                             if (vs[0] == kNoIndex && vs[1] == kNoIndex && vs[2] == kNoIndex) return;
                             Vec3 tangent{};
                             if (!triangle_u_tangent(b.world_position(m.positions[m.position_indices[cs[0]]]),
                                                     b.world_position(m.positions[m.position_indices[cs[1]]]),
                                                     b.world_position(m.positions[m.position_indices[cs[2]]]),
                                                     uv_of(cs[0]), uv_of(cs[1]), uv_of(cs[2]), tangent))
                               return;
                             for (const std::uint32_t v : vs)
                               if (v != kNoIndex) sum[v] += tangent;
                           });
  out.tangents.resize(out.positions.size());
  for (std::size_t v = 0; v < out.positions.size(); ++v) out.tangents[v] = orthonormal_u_tangent(sum[v], out.normals[v]);
  return true;
}

void tessellate_mesh(const Mesh& m, double crease_angle_deg, const FaceFilter& filter, bool baked, Builder& b,
                     TriangleMesh& out, const TriangleWindow& window = {}, std::size_t* counted = nullptr,
                     const UDirections* u_directions = nullptr, bool window_tangents = false) {
  // The file's normals, or area-weighted ones within the crease angle, computed beside the mesh
  // (not into a copy of it) — not at all when the window is empty (counting only), and for a
  // window only at the corners of its triangles (corner_normals_of: still from every face around
  // their vertices, so the same bits, but not a whole mesh's worth of normals per share).
  const VertexNormalOptions options{NormalWeighting::Area, crease_angle_deg};
  CornerNormals computed;
  SomeCornerNormals some;
  const bool own = m.has_normals() && every_corner(m.normal_indices);
  const bool counting = counted && window.begin >= window.end;
  const bool part = window.begin != 0 || window.end != TriangleWindow{}.end;
  const std::vector<std::uint32_t> none;
  const std::vector<std::uint32_t>& key_normal = own ? m.normal_indices : none;
  const bool uvs = m.has_texcoords() && every_corner(m.texcoord_indices);
  // A mesh of triangles is its own triangulation: the copy of its corners is not made.
  const bool triangles = all_triangles(m);
  const Triangulation tri = triangles ? Triangulation{} : triangulate(m);
  const Triangulation* t = triangles ? nullptr : &tri;
  const std::size_t n = triangles ? m.face_count() : tri.corners.size();
  if (!own && !counting && part) {
    // The positions the window's triangles use, ascending (marked, then listed: no sort).
    std::vector<std::uint32_t> vertices;
    {
      std::vector<bool> used(m.positions.size(), false);
      for_each_window_triangle(m, t, 0, n, uvs, filter, window, false, key_normal,
                               [&](std::uint32_t c0, std::uint32_t c1, std::uint32_t c2) {
                                 for (std::uint32_t c : {c0, c1, c2}) used[m.position_indices[c]] = true;
                               });
      for (std::size_t p = 0; p < used.size(); ++p)
        if (used[p]) vertices.push_back(static_cast<std::uint32_t>(p));
    }
    some = corner_normals_of(m, vertices, options);
  } else if (!own && !counting) {
    computed = corner_normals(m, options);
  }
  const std::vector<Vec3>& normals = own ? m.normals : computed.normals;
  const std::vector<std::uint32_t>& corner_normal = own ? m.normal_indices : computed.normal_indices;
  emit_triangles(m, normals, corner_normal, computed.position_normal, t, 0, n, uvs, filter, baked, b, out, window,
                 key_normal, counted, !own && !counting && part ? &some : nullptr, u_directions);
  if (window_tangents && part && uvs && !counting && !out.triangles.empty() &&
      !window_u_tangents(m, t, n, filter, window, key_normal, own ? nullptr : &some, b, out))
    out.tangents.clear();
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
  // A generated shape's u directions, when the levels ask for tangents (none for a MeshShape,
  // whose come from its texture coordinates).
  std::optional<UDirections> u_directions{};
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
  auto generated = [&](Mesh m, auto u_directions) {
    storage = std::move(m);
    ObjectPolygons p{&storage, 180, closure};
    if (levels.tangents) p.u_directions = u_directions();
    return p;
  };
  auto by_texcoord = [](auto make) { return [make] { return UDirections{make(), false}; }; };
  static const Mesh kEmpty;
  return std::visit(
      Overloaded{
          [&](const MeshShape& s) {
            return ObjectPolygons{s.mesh ? s.mesh.get() : &kEmpty, s.crease_angle_deg, closure, {s.face_material}};
          },
          [&](const SphereShape& s) {
            return generated(sphere_mesh(s, segments), by_texcoord([&] { return sphere_u_directions(segments); }));
          },
          // u along edge1: the uv mapping puts (1, 0) at corner + edge1.
          [&](const QuadShape& s) {
            return generated(quad_mesh(s), by_texcoord([&] { return std::vector<Vec3>(4, s.edge1); }));
          },
          // One normal per face (crease 0): no smoothing across the 90° edges.
          [&](const BoxShape& s) {
            ObjectPolygons p = generated(make_box(s.min, s.max), [] { return UDirections{{}, true}; });
            p.crease_angle_deg = 0;
            return p;
          },
          // Patches welded along shared borders, with the patches' exact normals (and ∂P/∂u).
          [&](const TeapotShape&) {
            const std::vector<BezierPatch> patches = teapot_patches();
            const TessellationOptions grid{steps, steps, true};
            return generated(tessellate(patches, grid),
                             by_texcoord([&] { return tessellation_u_directions(patches, grid); }));
          },
          [&](const BezierShape& s) {
            const TessellationOptions grid{steps, steps, true};
            return generated(tessellate(std::span<const BezierPatch>(s.patches), grid),
                             by_texcoord([&] { return tessellation_u_directions(s.patches, grid); }));
          }},
      object.shape);
}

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

TriangleMesh tessellate(const SceneObject& object, const TessellationLevels& levels) {
  return tessellate_window(object, levels, {}, nullptr);
}

namespace {

// tessellate_window, and whether to decide `closed` (a count needs no closedness test, which
// walks the whole mesh's edges).
TriangleMesh object_window(const SceneObject& object, const TessellationLevels& levels, const TriangleWindow& window,
                           std::size_t* total, bool decide_closed) {
  Mesh storage;
  const ObjectPolygons p = object_polygons(object, levels, storage);
  TriangleMesh out;
  out.material = object.material;
  Builder b(out, object.transform);
  const auto* shape = std::get_if<MeshShape>(&object.shape);
  const bool baked = shape && shape->baked_radiance && p.mesh->colors.size() == p.mesh->positions.size();
  std::uint32_t k = 0;
  if (shape && shape->share) {
    // A share of the mesh file (MeshShape::share): the window counts the whole object's drawn
    // triangles, and the loaded faces start at the share's first; closedness is the whole mesh's.
    const MeshFileShare& share = *shape->share;
    out.closed = share.closed;
    if (total) *total = share.object_triangles;
    if (window.begin >= window.end || window.begin >= share.object_triangles) return out;
    const std::size_t end = std::min(window.end, share.object_triangles);
    if (window.begin < share.first) fail(object.name + ": a window begins before the share of the mesh that was read");
    const TriangleWindow local{window.begin - share.first, end - share.first};
    std::size_t loaded = 0;
    tessellate_mesh(*p.mesh, p.crease_angle_deg, p.faces, baked, b, out, local, &loaded);
    if (local.end > loaded) fail(object.name + ": a window ends after the share of the mesh that was read");
    return out;
  }
  if (const MeshParts* parts = parts_of(object, k)) {
    // One part of a split mesh: only its own triangles, from the work done once for the mesh.
    emit_triangles(*parts->mesh, parts->mesh->normals, parts->mesh->normal_indices, {}, &parts->triangles,
                   parts->triangle_start[k], parts->triangle_start[k + 1], parts->uvs, {}, baked, b, out, window,
                   parts->mesh->normal_indices, total);
    out.closed = parts->closed;
  } else {
    tessellate_mesh(*p.mesh, p.crease_angle_deg, p.faces, baked, b, out, window, total,
                    p.u_directions ? &*p.u_directions : nullptr, levels.tangents && shape != nullptr);
    out.closed = p.closed == ObjectPolygons::Solid ||
                 (decide_closed && p.closed == ObjectPolygons::FromTopology && is_closed_surface(*p.mesh));
  }
  // A mesh's u direction is its anisotropy's default x axis (world space: after the transform).
  // A vertex's tangent sums the triangles around it: a window of a mesh has its own
  // (window_u_tangents, above); a part of a split mesh takes its vertices' from the whole
  // tessellation's (only anisotropic meshes with texture coordinates pay for that).
  if (levels.tangents && shape && out.uvs.size() == out.positions.size() && !out.uvs.empty() &&
      out.tangents.size() != out.positions.size()) {
    if (window.begin == 0 && (window.end == SIZE_MAX || (total != nullptr && window.end >= *total))) {
      out.tangents = uv_tangents(out.positions, out.normals, out.uvs, out.triangles);
    } else {
      const TriangleMesh whole = tessellate_window(object, levels, {}, nullptr);
      if (!whole.tangents.empty()) {
        out.tangents.assign(out.positions.size(), Vec3f{});
        for (std::size_t i = 0; i < out.triangles.size(); ++i)
          for (std::size_t c = 0; c < 3; ++c)
            out.tangents[out.triangles[i][c]] = whole.tangents[whole.triangles[window.begin + i][c]];
      }
    }
  }
  return out;
}

}  // namespace

TriangleMesh tessellate_window(const SceneObject& object, const TessellationLevels& levels, const TriangleWindow& window,
                               std::size_t* total) {
  return object_window(object, levels, window, total, true);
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

bool needs_tangents(const Scene& scene, const SceneObject& object) {
  if (scene.materials.empty()) return false;
  const Material& m = scene.materials[object.material < scene.materials.size() ? object.material : 0];
  return (m.model == ReflectionModel::Ward || m.model == ReflectionModel::AshikhminShirley) && m.tangent == Vec3{};
}

TessellationLevels object_levels(const Scene& scene, const SceneObject& object, TessellationLevels levels) {
  levels.tangents = levels.tangents || needs_tangents(scene, object);
  return levels;
}

PreparedScene prepare_scene(const Scene& scene, const TessellationLevels& levels, AnalyticShapes analytic) {
  PreparedScene prepared;
  prepared.meshes.reserve(scene.objects.size());
  for (std::size_t i = 0; i < scene.objects.size(); ++i) {
    prepared.meshes.push_back(prepare_object(scene.objects[i], object_levels(scene, scene.objects[i], levels), analytic));
    prepared.meshes.back().object = static_cast<std::uint32_t>(i);
  }
  return prepared;
}

std::vector<TriangleMesh> tessellate(const Scene& scene, const TessellationLevels& options) {
  return prepare_scene(scene, options).meshes;
}

std::size_t tessellated_triangle_count(const SceneObject& object, const TessellationLevels& levels) {
  std::size_t n = 0;
  TessellationLevels counting = levels;
  counting.tangents = false;  // (no vertices are made)
  object_window(object, counting, {0, 0}, &n, false);
  return n;
}

std::size_t triangle_count(const std::vector<TriangleMesh>& meshes) {
  std::size_t n = 0;
  for (const TriangleMesh& m : meshes) n += m.triangles.size();
  return n;
}

}  // namespace softgfx
