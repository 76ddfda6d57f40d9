// The streaming share reader (see mesh_share.h): the window of faces, the closedness facts, the
// in-place assembly and the five passes over a source (detail/mesh_share_sources.h: OBJ lines,
// binary PLY elements); anything a source does not take is read whole and the share cut from it.
#include <softgfx/geometry/mesh_share.h>

#include <algorithm>
#include <cstdio>
#include <memory>
#include <optional>
#include <span>

#include <softgfx/geometry/detail/mesh_share_sources.h>
#include <softgfx/geometry/mesh_io.h>
#include <softgfx/geometry/obj_io.h>
#include <softgfx/util/error.h>
#include <softgfx/util/input_file.h>

namespace softgfx {
namespace {

using share_detail::face_triangles;
using share_detail::FaceCorners;
using share_detail::KeptElements;
using share_detail::ObjShareSource;
using share_detail::PlyShareSource;
using share_detail::ShareLines;
using share_detail::stream_summary;


// Which faces a share keeps: those that hold triangles of [first, end), and those it owns.
// Every face is owned by exactly one share — the one whose range holds the face's first
// triangle position `at` (the triangles before it), the last share also the faces at the end —
// so that the shares' closedness facts (a face's edges and volume) add up to the whole mesh's.
// Both sets are runs of consecutive faces, and so is their union [first_face, end_face).
struct FaceWindow {
  std::size_t first, end, total;
  std::size_t first_face = SIZE_MAX, end_face = 0, first_triangle = 0;
  std::size_t owned_first = SIZE_MAX, owned_end = 0;
  // Face f with triangles [at, at + t), in face order.
  void visit(std::size_t f, std::size_t at, std::size_t t) {
    const bool owned = (at >= first && at < end) || (at == end && end == total && first < end);
    if (owned) {
      if (owned_first == SIZE_MAX) owned_first = f;
      owned_end = f + 1;
    }
    if (!owned && (t == 0 || at + t <= first || at >= end)) return;
    if (first_face == SIZE_MAX) {
      first_face = f;
      first_triangle = at;
    }
    end_face = f + 1;
  }
  void finish() {
    if (first_face == SIZE_MAX) first_face = end_face = 0;
    if (owned_first == SIZE_MAX) owned_first = owned_end = first_face;
  }
  bool holds(std::size_t f) const { return f >= first_face && f < end_face; }
};

// A position's value as the closedness test welds it (operator==: −0 is 0).
Vec3 weld_key(Vec3 p) { return {p.x == 0 ? 0.0 : p.x, p.y == 0 ? 0.0 : p.y, p.z == 0 ? 0.0 : p.z}; }
bool weld_key_less(const Vec3& a, const Vec3& b) {
  if (a.x != b.x) return a.x < b.x;
  if (a.y != b.y) return a.y < b.y;
  return a.z < b.z;
}
bool position_has_nan(const Vec3& p) { return p.x != p.x || p.y != p.y || p.z != p.z; }

// The share's part of is_closed_surface (closed_surface.h): over equal positions welded, every
// directed edge a → b of the faces it owns must occur exactly once among `src`'s faces and so
// must b → a, and its faces' fans add their signed volume.  `src` holds every face with a corner
// at a position equal to one of the owned faces' (the whole mesh, or the streaming reader's
// ring), so the counts are the whole mesh's.
ShareClosure closure_of(const Mesh& src, std::span<const std::uint32_t> owned) {
  // Weld classes: positions sorted by value, a run of equal ones one class (a NaN its own).
  std::vector<std::uint32_t> order;
  order.reserve(src.positions.size());
  for (std::uint32_t i = 0; i < src.positions.size(); ++i)
    if (!position_has_nan(src.positions[i])) order.push_back(i);
  std::sort(order.begin(), order.end(), [&](std::uint32_t a, std::uint32_t b) {
    return weld_key_less(weld_key(src.positions[a]), weld_key(src.positions[b]));
  });
  std::vector<std::uint32_t> cls(src.positions.size());
  for (std::uint32_t i = 0; i < cls.size(); ++i) cls[i] = i;
  for (std::size_t k = 1; k < order.size(); ++k)
    if (!weld_key_less(weld_key(src.positions[order[k - 1]]), weld_key(src.positions[order[k]])))
      cls[order[k]] = cls[order[k - 1]];
  // The directed edges a → b of src's faces bucketed by a (a counting sort: 4 bytes an edge),
  // each bucket sorted, so that counting b in a's bucket is a binary search.
  auto for_each_edge = [&](std::uint32_t f, auto visit) {
    const auto face = src.face(f);
    for (std::size_t k = 0; k < face.size(); ++k) {
      const std::uint32_t a = cls[face[k]], b = cls[face[(k + 1) % face.size()]];
      if (a != b) visit(a, b);
    }
  };
  std::vector<std::uint32_t> run(src.positions.size() + 1, 0);
  for (std::uint32_t f = 0; f < src.face_count(); ++f) for_each_edge(f, [&](std::uint32_t a, std::uint32_t) { ++run[a + 1]; });
  for (std::size_t v = 0; v + 1 < run.size(); ++v) run[v + 1] += run[v];
  std::vector<std::uint32_t> target(run.back());
  {
    std::vector<std::uint32_t> next(run.begin(), run.end() - 1);
    for (std::uint32_t f = 0; f < src.face_count(); ++f)
      for_each_edge(f, [&](std::uint32_t a, std::uint32_t b) { target[next[a]++] = b; });
  }
  for (std::size_t v = 0; v + 1 < run.size(); ++v) std::sort(target.begin() + run[v], target.begin() + run[v + 1]);
  auto count = [&](std::uint32_t a, std::uint32_t b) {
    const auto [lo, hi] = std::equal_range(target.begin() + run[a], target.begin() + run[a + 1], b);
    return hi - lo;
  };
  ShareClosure c;
  for (std::uint32_t f : owned) {
    for_each_edge(f, [&](std::uint32_t a, std::uint32_t b) {
      ++c.edges;
      if (count(a, b) != 1 || count(b, a) != 1) c.edges_paired = false;
    });
    const auto face = src.face(f);
    for (std::size_t k = 1; k + 1 < face.size(); ++k)
      c.volume += dot(src.positions[face[0]], cross(src.positions[face[k]], src.positions[face[k + 1]]));
  }
  return c;
}

// The share's mesh from a source mesh (a copy of the whole mesh, or the faces the streaming
// reader kept), in place: its faces [first, end) (the share's, consecutive in both sources) over
// the positions they use ascending (file_of maps a source position to the file's; the order is
// the file's in both sources), texture coordinates and file normals likewise, computed normals
// (`some`, of `src`) renumbered in first use.  The one assembly of both paths.  Each array is
// compacted where it lies (every new index is at most the old one), then trimmed.
Mesh assemble_share(Mesh src, std::size_t first, std::size_t end, const SomeCornerNormals* some, bool uvs, bool colors,
                    const std::vector<std::uint32_t>& file_of, std::vector<std::uint32_t>& file_position) {
  const std::uint32_t c0 = src.face_offsets[first], c1 = src.face_offsets[end];
  auto compact = [](std::vector<std::uint32_t>& map) {  // used marks (non-zero) → ascending new indices
    std::uint32_t next = 0;
    for (std::uint32_t& m : map) m = m ? next++ : kNoIndex;
  };
  std::vector<std::uint32_t> pos(src.positions.size(), 0), tex(uvs ? src.texcoords.size() : 0, 0),
      nor(some ? 0 : src.normals.size(), 0);
  for (std::uint32_t c = c0; c < c1; ++c) {
    pos[src.position_indices[c]] = 1;
    if (uvs) tex[src.texcoord_indices[c]] = 1;
    if (!some) nor[src.normal_indices[c]] = 1;
  }
  compact(pos);
  compact(tex);
  compact(nor);
  // Computed normals: each corner's entry (read before the positions are renumbered), in first use.
  std::vector<Vec3> normals;
  std::vector<std::uint32_t> corner_normal;
  if (some) {
    std::vector<std::uint32_t> renumbered(some->normals.size(), kNoIndex);
    corner_normal.resize(c1 - c0);
    for (std::uint32_t c = c0; c < c1; ++c) {
      const std::uint32_t k = some->index_of(src, c);
      if (renumbered[k] == kNoIndex) {
        renumbered[k] = static_cast<std::uint32_t>(normals.size());
        normals.push_back(some->normals[k]);
      }
      corner_normal[c - c0] = renumbered[k];
    }
  }
  auto keep_used = [](auto& values, const std::vector<std::uint32_t>& map) {
    std::size_t n = 0;
    for (std::size_t i = 0; i < map.size(); ++i)
      if (map[i] != kNoIndex) values[n++] = values[i];
    values.resize(n);
    values.shrink_to_fit();
  };
  file_position.clear();
  for (std::size_t p = 0; p < pos.size(); ++p)
    if (pos[p] != kNoIndex) file_position.push_back(file_of.empty() ? static_cast<std::uint32_t>(p) : file_of[p]);
  if (colors && src.colors.empty()) src.colors.assign(src.positions.size(), Vec3{1, 1, 1});
  keep_used(src.positions, pos);
  if (colors) keep_used(src.colors, pos);
  else src.colors = {};
  if (uvs) keep_used(src.texcoords, tex);
  else src.texcoords = {};
  if (!some) keep_used(src.normals, nor);
  else src.normals = std::move(normals);
  for (std::uint32_t c = c0; c < c1; ++c) src.position_indices[c - c0] = pos[src.position_indices[c]];
  src.position_indices.resize(c1 - c0);
  src.position_indices.shrink_to_fit();
  if (uvs) {
    for (std::uint32_t c = c0; c < c1; ++c) src.texcoord_indices[c - c0] = tex[src.texcoord_indices[c]];
    src.texcoord_indices.resize(c1 - c0);
    src.texcoord_indices.shrink_to_fit();
  } else {
    src.texcoord_indices = {};
  }
  if (some) {
    src.normal_indices = std::move(corner_normal);
  } else {
    for (std::uint32_t c = c0; c < c1; ++c) src.normal_indices[c - c0] = nor[src.normal_indices[c]];
    src.normal_indices.resize(c1 - c0);
    src.normal_indices.shrink_to_fit();
  }
  for (std::size_t f = first; f <= end; ++f) src.face_offsets[f - first] = src.face_offsets[f] - c0;
  src.face_offsets.resize(end - first + 1);
  src.face_offsets.shrink_to_fit();
  src.face_materials = {};
  src.materials = {};
  src.objects = {};
  src.groups = {};
  return src;
}

// The computed normals of the corners of `faces` of `src` (corner_normals_of at their positions).
SomeCornerNormals share_normals(const Mesh& src, std::span<const std::uint32_t> faces, const VertexNormalOptions& options) {
  std::vector<bool> used(src.positions.size(), false);
  for (std::uint32_t f : faces)
    for (std::uint32_t p : src.face(f)) used[p] = true;
  std::vector<std::uint32_t> vertices;
  for (std::size_t p = 0; p < used.size(); ++p)
    if (used[p]) vertices.push_back(static_cast<std::uint32_t>(p));
  return corner_normals_of(src, vertices, options);
}

// Per face of m, its triangles that the tessellation draws (drawn_face_triangles; a polygon that
// repeats a position counts triangulate's triangles, the tessellation's own).
std::vector<std::uint32_t> drawn_triangles_per_face(const Mesh& m) {
  auto every = [](const std::vector<std::uint32_t>& idx) {
    return !idx.empty() && std::find(idx.begin(), idx.end(), kNoIndex) == idx.end();
  };
  const bool uvs = every(m.texcoord_indices), own = every(m.normal_indices);
  std::vector<std::uint32_t> per_face(m.face_count(), 0);
  bool clipped = false;
  for (std::size_t f = 0; f < m.face_count(); ++f) {
    const std::uint32_t b = m.face_begin(f), n = m.face_size(f);
    auto corners = [&](const std::vector<std::uint32_t>& idx) {
      return idx.empty() ? std::span<const std::uint32_t>() : std::span<const std::uint32_t>(idx.data() + b, n);
    };
    const std::size_t d = share_detail::drawn_face_triangles(corners(m.position_indices), corners(m.texcoord_indices),
                                                             corners(m.normal_indices), uvs, own);
    clipped = clipped || d == SIZE_MAX;
    per_face[f] = d == SIZE_MAX ? 0 : static_cast<std::uint32_t>(d);
  }
  if (!clipped) return per_face;
  // Two corners are one vertex: the tessellation's key (position, texture coordinate, file normal).
  auto same = [&](std::uint32_t a, std::uint32_t b) {
    return m.position_indices[a] == m.position_indices[b] && (!uvs || m.texcoord_indices[a] == m.texcoord_indices[b]) &&
           (!own || m.normal_indices[a] == m.normal_indices[b]);
  };
  std::fill(per_face.begin(), per_face.end(), 0);
  const Triangulation tri = triangulate(m);
  for (std::size_t i = 0; i < tri.corners.size(); ++i) {
    const auto& c = tri.corners[i];
    if (!same(c[0], c[1]) && !same(c[1], c[2]) && !same(c[0], c[2])) ++per_face[tri.faces[i]];
  }
  return per_face;
}

MeshFileSummary summary_of(const Mesh& m, const Mat4& transform) {
  MeshFileSummary s;
  s.positions = m.positions.size();
  s.texcoords = m.texcoords.size();
  s.normals = m.normals.size();
  s.faces = m.face_count();
  s.corners = m.corner_count();
  for (std::size_t f = 0; f < m.face_count(); ++f) s.triangles += face_triangles(m.face_size(f));
  s.bounds = bounds(m);
  for (const Vec3 p : m.positions) s.world_bounds.add(apply_affine(transform, p));
  auto every = [](const std::vector<std::uint32_t>& idx) {
    return !idx.empty() && std::find(idx.begin(), idx.end(), kNoIndex) == idx.end();
  };
  s.uvs = every(m.texcoord_indices);
  s.own_normals = every(m.normal_indices);
  s.colors = !m.colors.empty();
  s.materials = !m.face_materials.empty();
  s.drawn_triangles = drawn_triangle_count(m);
  return s;
}


void set_window(MeshShare& out, const FaceWindow& w) {
  out.first_face = w.first_face;
  out.end_face = w.end_face;
  out.first_triangle = w.first_triangle;
  out.owned_first_face = w.owned_first;
  out.owned_end_face = w.owned_end;
}


template <class Source>
std::optional<MeshShare> stream_share(Source& file, std::size_t first, std::size_t end, const VertexNormalOptions& options,
                                      TriangleCounting counting, const Mat4& transform) {
  std::optional<MeshFileSummary> summary = file.summary(transform);
  if (!summary) return std::nullopt;
  MeshShare out;
  out.whole = *summary;
  const MeshFileSummary& s = out.whole;
  const bool drawn = counting == TriangleCounting::Drawn;
  const std::size_t total = drawn ? s.drawn_triangles : s.triangles;
  FaceWindow window{first, std::min(end, total), total};
  // Pass 2: which faces the share keeps, and the positions they use.
  std::vector<bool> share_position(s.positions, false);
  std::size_t at = 0;
  file.faces([&](std::size_t f, const FaceCorners& fc) {
    // (The summary streamed no polygon whose drawn triangles only its ear clipping decides.)
    const std::size_t t = drawn ? std::min(share_detail::drawn_face_triangles(fc.v, fc.t, fc.n, s.uvs, s.own_normals),
                                           face_triangles(fc.v.size()))
                                : face_triangles(fc.v.size());
    window.visit(f, at, t);
    at += t;
    if (window.holds(f))
      for (std::uint32_t p : fc.v) share_position[p] = true;
  });
  window.finish();
  // Pass 3: the values of those positions (for the closedness test's welding).
  std::vector<Vec3> share_values;
  file.vertices([&](std::size_t p, Vec3 v) {
    if (share_position[p]) share_values.push_back(weld_key(v));
  });
  std::sort(share_values.begin(), share_values.end(), weld_key_less);
  // Pass 4: the ring: every face with a corner at a position equal to a share position (which
  // holds every face around a share vertex, for the normals, and every face with a share edge,
  // welded, for the closedness test).  A face's positions are visited before it.
  std::vector<bool> welded(s.positions, false);
  auto in_ring = [&](std::size_t f, const FaceCorners& fc) {
    return window.holds(f) || std::any_of(fc.v.begin(), fc.v.end(), [&](std::uint32_t p) { return welded[p]; });
  };
  // Per file element: kept (its new index, in file order) or kNoIndex.
  KeptElements keep{std::vector<std::uint32_t>(s.positions, kNoIndex),
                    std::vector<std::uint32_t>(s.uvs ? s.texcoords : 0, kNoIndex),
                    std::vector<std::uint32_t>(s.own_normals ? s.normals : 0, kNoIndex), s.colors};
  // (ring_face: pass 5 reads the ring from these marks, not again from `welded`.)
  std::vector<bool> ring_face(s.faces, false);
  std::size_t ring_faces = 0, ring_corners = 0;
  file.vertices_and_faces(
      [&](std::size_t p, Vec3 v) { welded[p] = std::binary_search(share_values.begin(), share_values.end(), weld_key(v), weld_key_less); },
      [&](std::size_t f, const FaceCorners& fc) {
        if (!in_ring(f, fc)) return;
        ring_face[f] = true;
        ++ring_faces;
        ring_corners += fc.v.size();
        for (std::size_t k = 0; k < fc.v.size(); ++k) {
          keep.positions[fc.v[k]] = 0;
          if (s.uvs) keep.texcoords[fc.t[k]] = 0;
          if (s.own_normals) keep.normals[fc.n[k]] = 0;
        }
      });
  std::vector<std::uint32_t> file_of;
  auto number = [](std::vector<std::uint32_t>& map, std::vector<std::uint32_t>* listed) {
    std::uint32_t next = 0;
    for (std::size_t i = 0; i < map.size(); ++i)
      if (map[i] != kNoIndex) {
        map[i] = next++;
        if (listed) listed->push_back(static_cast<std::uint32_t>(i));
      }
  };
  number(keep.positions, &file_of);
  number(keep.texcoords, nullptr);
  number(keep.normals, nullptr);
  // Pass 5: the kept positions, texture coordinates and normals (file order), the ring's faces.
  Mesh src;
  src.reserve(file_of.size(), ring_faces, ring_corners);
  if (s.uvs) src.texcoord_indices.reserve(ring_corners);
  if (s.own_normals) src.normal_indices.reserve(ring_corners);
  if (s.colors) src.colors.reserve(file_of.size());
  std::vector<std::uint32_t> share_faces, owned_faces, v, t, n;
  file.keep(
      keep, src,
      [&](std::size_t f, const FaceCorners& fc) {
        if (!ring_face[f]) return;
        if (window.holds(f)) share_faces.push_back(static_cast<std::uint32_t>(src.face_count()));
        if (f >= window.owned_first && f < window.owned_end) owned_faces.push_back(static_cast<std::uint32_t>(src.face_count()));
        v.clear();
        t.clear();
        n.clear();
        for (std::size_t k = 0; k < fc.v.size(); ++k) {
          v.push_back(keep.positions[fc.v[k]]);
          if (s.uvs) t.push_back(keep.texcoords[fc.t[k]]);
          if (s.own_normals) n.push_back(keep.normals[fc.n[k]]);
        }
        src.add_face(v, t, n);
      });
  std::optional<SomeCornerNormals> some;
  if (!s.own_normals) some = share_normals(src, share_faces, options);
  out.closure = closure_of(src, owned_faces);
  const std::size_t first_face = share_faces.empty() ? 0 : share_faces.front();
  out.mesh = assemble_share(std::move(src), first_face, first_face + share_faces.size(), some ? &*some : nullptr, s.uvs,
                            s.colors, file_of, out.file_position);
  set_window(out, window);
  return out;
}

}  // namespace

bool closed_from_shares(std::span<const ShareClosure> shares) {
  bool paired = true;
  std::uint64_t edges = 0;
  double volume = 0;
  for (const ShareClosure& c : shares) {
    paired = paired && c.edges_paired;
    edges += c.edges;
    volume += c.volume;
  }
  return paired && edges > 0 && volume > 0;
}

MeshShare mesh_share_of(const Mesh& whole, std::size_t first, std::size_t end, const VertexNormalOptions& normals,
                        TriangleCounting counting, const Mat4& transform) {
  MeshShare out;
  out.whole = summary_of(whole, transform);
  const bool drawn = counting == TriangleCounting::Drawn;
  const std::size_t total = drawn ? out.whole.drawn_triangles : out.whole.triangles;
  FaceWindow window{first, std::min(end, total), total};
  const std::vector<std::uint32_t> drawn_per_face = drawn ? drawn_triangles_per_face(whole) : std::vector<std::uint32_t>{};
  std::size_t at = 0;
  for (std::size_t f = 0; f < whole.face_count(); ++f) {
    const std::size_t t = drawn ? drawn_per_face[f] : face_triangles(whole.face_size(f));
    window.visit(f, at, t);
    at += t;
  }
  window.finish();
  std::vector<std::uint32_t> faces;
  for (std::size_t f = window.first_face; f < window.end_face; ++f) faces.push_back(static_cast<std::uint32_t>(f));
  std::optional<SomeCornerNormals> some;
  if (!out.whole.own_normals) some = share_normals(whole, faces, normals);
  std::vector<std::uint32_t> owned;
  for (std::size_t f = window.owned_first; f < window.owned_end; ++f) owned.push_back(static_cast<std::uint32_t>(f));
  out.closure = closure_of(whole, owned);
  out.mesh = assemble_share(whole, window.first_face, window.end_face, some ? &*some : nullptr, out.whole.uvs,
                            out.whole.colors, {}, out.file_position);
  set_window(out, window);
  return out;
}

namespace {

bool share_path_has_extension(const std::string& path, std::string_view want) {
  if (path.size() < 4) return false;
  std::string ext = path.substr(path.size() - 4);
  for (char& c : ext) c = static_cast<char>(c >= 'A' && c <= 'Z' ? c - 'A' + 'a' : c);
  return ext == want;
}

template <class Open>
std::optional<MeshShare> stream_share_of(Open open, std::size_t first, std::size_t end, const VertexNormalOptions& options,
                                         TriangleCounting counting, const Mat4& transform) {
  ObjShareSource<Open> source(open);
  return stream_share(source, first, end, options, counting, transform);
}

bool streamable_ply(const std::string& path) {
  if (!share_path_has_extension(path, ".ply")) return false;
  const InputFile f(path);
  return f.size() <= kMaxMeshFileBytes;
}

bool streamable_file(const std::string& path) {
  if (!share_path_has_extension(path, ".obj")) return false;
  const InputFile f(path);  // (an unreadable path: its Io error, as the whole read gives it)
  return f.size() <= kMaxMeshFileBytes;
}

}  // namespace

std::size_t drawn_triangle_count(const Mesh& m) {
  const std::vector<std::uint32_t> per_face = drawn_triangles_per_face(m);
  std::size_t drawn = 0;
  for (const std::uint32_t d : per_face) drawn += d;
  return drawn;
}

MeshFileSummary summarize_mesh_file(const std::string& path, const Mat4& transform) {
  if (streamable_file(path))
    if (std::optional<MeshFileSummary> s = stream_summary([&] { return ShareLines(path); }, transform)) return *s;
  if (streamable_ply(path)) {
    PlyShareSource source(path);
    if (std::optional<MeshFileSummary> s = source.summary(transform)) return *s;
  }
  return summary_of(load_mesh(path), transform);
}

MeshShare read_mesh_share(const std::string& path, std::size_t first, std::size_t end, const VertexNormalOptions& normals,
                          TriangleCounting counting, const Mat4& transform) {
  if (streamable_file(path))
    if (std::optional<MeshShare> s =
            stream_share_of([&] { return ShareLines(path); }, first, end, normals, counting, transform))
      return std::move(*s);
  if (streamable_ply(path)) {
    PlyShareSource source(path);
    if (std::optional<MeshShare> s = stream_share(source, first, end, normals, counting, transform)) return std::move(*s);
  }
  return mesh_share_of(load_mesh(path), first, end, normals, counting, transform);
}

MeshShare parse_obj_share(std::string_view text, const std::string& name, std::size_t first, std::size_t end,
                          const VertexNormalOptions& normals, TriangleCounting counting, const Mat4& transform) {
  if (std::optional<MeshShare> s =
          stream_share_of([&] { return ShareLines(text); }, first, end, normals, counting, transform))
    return std::move(*s);
  ObjReadOptions options;
  options.load_materials = false;
  return mesh_share_of(parse_obj(text, name, options), first, end, normals, counting, transform);
}

}  // namespace softgfx
