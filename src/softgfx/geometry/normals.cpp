// Polygon normals (cross product, Newell), plane equations and vertex normals with creases.
#include <softgfx/geometry/normals.h>

#include <algorithm>
#include <cmath>
#include <numbers>

#include <softgfx/math/detail/unit_vectors4.h>
#include <softgfx/math/portable_atan2.h>
#include <softgfx/math/portable_trig.h>
#include <softgfx/util/prefault.h>

namespace softgfx {

namespace {

// |a × b| below this fraction of |a||b| counts as collinear (sin of the angle ≈ 1e-12).
constexpr double kCollinear = 1e-12;

bool non_collinear(Vec3 n, Vec3 e1, Vec3 e2) {
  return length_squared(n) > kCollinear * kCollinear * length_squared(e1) * length_squared(e2) &&
         length_squared(n) > 0;
}

bool lex_less(Vec3 a, Vec3 b) {
  if (a.x != b.x) return a.x < b.x;
  if (a.y != b.y) return a.y < b.y;
  return a.z < b.z;
}

}  // namespace

Vec3 cross_product_normal(std::span<const Vec3> p) {
  const std::size_t n = p.size();
  if (n < 3) return {};
  // P1 = the extreme vertex: a vertex of the convex hull, hence a convex corner, so P1P2 × P1P3
  // (P2 the next distinct vertex, P3 the previous one) points to the front.
  std::size_t m = 0;
  for (std::size_t i = 1; i < n; ++i)
    if (lex_less(p[i], p[m])) m = i;
  std::size_t next = (m + 1) % n, prev = (m + n - 1) % n;
  while (next != m && p[next] == p[m]) next = (next + 1) % n;
  while (prev != m && p[prev] == p[m]) prev = (prev + n - 1) % n;
  if (next != m && prev != m) {
    const Vec3 e1 = p[next] - p[m], e2 = p[prev] - p[m];
    const Vec3 c = cross(e1, e2);
    if (non_collinear(c, e1, e2)) return normalize(c);
  }
  // The notes' rule when the product is null: choose other vertices.  P1 stays the first vertex
  // and P2, P3 run over the later ones in order until they span a plane.
  for (std::size_t j = 1; j < n; ++j)
    for (std::size_t k = j + 1; k < n; ++k) {
      const Vec3 e1 = p[j] - p[0], e2 = p[k] - p[0];
      const Vec3 c = cross(e1, e2);
      if (non_collinear(c, e1, e2)) return normalize(c);
    }
  return {};
}

Vec3 newell_vector(std::span<const Vec3> p) {
  const std::size_t n = p.size();
  if (n < 3) return {};
  // Coordinates relative to the first vertex: the sums are translation invariant, and small
  // relative coordinates keep them accurate far from the origin.
  const Vec3 o = p[0];
  Vec3 s{};
  Vec3 a = p[n - 1] - o;
  for (std::size_t i = 0; i < n; ++i) {
    const Vec3 b = p[i] - o;  // edge a → b, i.e. vertex i−1 → i
    s.x += (a.y - b.y) * (a.z + b.z);
    s.y += (a.z - b.z) * (a.x + b.x);
    s.z += (a.x - b.x) * (a.y + b.y);
    a = b;
  }
  return s;
}

Vec3 newell_normal(std::span<const Vec3> p) {
  const Vec3 s = newell_vector(p);
  return length_squared(s) > 0 ? normalize(s) : Vec3{};
}

PlaneEquation plane_equation(std::span<const Vec3> p) {
  PlaneEquation pl;
  pl.normal = newell_normal(p);
  if (p.empty()) return pl;
  Vec3 c{};
  for (Vec3 q : p) c += q;
  c = c / static_cast<double>(p.size());
  pl.d = -dot(pl.normal, c);
  return pl;
}

std::span<const Vec3> face_positions(const Mesh& mesh, std::size_t f, std::vector<Vec3>& scratch) {
  const auto face = mesh.face(f);
  scratch.resize(face.size());
  for (std::size_t k = 0; k < face.size(); ++k) scratch[k] = mesh.positions[face[k]];
  return scratch;
}

namespace {

// The unnormalised Newell vector of face f (a triangle's is (b − a) × (c − a) directly).
inline Vec3 face_vector(const Mesh& mesh, std::size_t f, std::vector<Vec3>& scratch) {
  const auto face = mesh.face(f);
  if (face.size() == 3) {
    const Vec3 a = mesh.positions[face[0]], b = mesh.positions[face[1]], c = mesh.positions[face[2]];
    return cross(b - a, c - a);
  }
  return newell_vector(face_positions(mesh, f, scratch));
}

// The unnormalised Newell vector of every face.
std::vector<Vec3> face_vectors(const Mesh& mesh) {
  std::vector<Vec3> out(mesh.face_count());
  std::vector<Vec3> scratch;
  for (std::size_t f = 0; f < mesh.face_count(); ++f) out[f] = face_vector(mesh, f, scratch);
  return out;
}

// The interior angle of face f at its local corner k (between the edges to the neighbouring
// distinct vertices); 0 when undefined.
double corner_angle(const Mesh& mesh, std::span<const std::uint32_t> face, std::size_t k) {
  const std::size_t n = face.size();
  const Vec3 v = mesh.positions[face[k]];
  std::size_t i = (k + 1) % n, j = (k + n - 1) % n;
  while (i != k && mesh.positions[face[i]] == v) i = (i + 1) % n;
  while (j != k && mesh.positions[face[j]] == v) j = (j + n - 1) % n;
  if (i == k || j == k) return 0.0;
  const Vec3 a = mesh.positions[face[i]] - v, b = mesh.positions[face[j]] - v;
  return portable_atan2(length(cross(a, b)), dot(a, b));
}

// Per corner: the weight of its face's normal at its vertex (area or corner angle).
std::vector<double> corner_weights(const Mesh& mesh, const std::vector<Vec3>& fvec, NormalWeighting w) {
  std::vector<double> out(mesh.corner_count(), 0.0);
  for (std::size_t f = 0; f < mesh.face_count(); ++f) {
    const auto face = mesh.face(f);
    const std::uint32_t b = mesh.face_begin(f);
    if (w == NormalWeighting::Area) {
      const double area = 0.5 * length(fvec[f]);
      for (std::size_t k = 0; k < face.size(); ++k) out[b + k] = area;
    } else {
      for (std::size_t k = 0; k < face.size(); ++k) out[b + k] = corner_angle(mesh, face, k);
    }
  }
  return out;
}

}  // namespace

std::vector<Vec3> face_normals(const Mesh& mesh) {
  std::vector<Vec3> v = face_vectors(mesh);
  for (Vec3& n : v) n = length_squared(n) > 0 ? normalize(n) : Vec3{};
  return v;
}

std::vector<Vec3> vertex_normals(const Mesh& mesh, NormalWeighting weighting) {
  const std::vector<Vec3> fn = face_normals(mesh);
  const std::vector<double> w = corner_weights(mesh, face_vectors(mesh), weighting);
  std::vector<Vec3> out(mesh.positions.size());
  for (std::size_t f = 0; f < mesh.face_count(); ++f) {
    const std::uint32_t b = mesh.face_begin(f), e = b + mesh.face_size(f);
    for (std::uint32_t c = b; c < e; ++c) out[mesh.position_indices[c]] += fn[f] * w[c];
  }
  for (Vec3& n : out) n = length_squared(n) > 0 ? normalize(n) : Vec3{};
  return out;
}

namespace {

// Every face a triangle (face f: corners 3f .. 3f+2).
bool mesh_is_triangle_list(const Mesh& m) {
  // (Without an early exit, so that the loop is vectorized: a few instructions per 4 faces.)
  const std::uint32_t* offsets = m.face_offsets.data();
  std::size_t differ = 0;
  for (std::size_t f = 0; f < m.face_count(); ++f) differ |= offsets[f + 1] ^ (3 * (f + 1));
  return differ == 0;
}

// s += v·w as the general loop's `sum += other * w` computes it: a rounded product, then a
// rounded sum (the build does not contract them into a fused multiply-add, and neither does
// WebAssembly), so that the two loops, and corner_normals_of, give the same bits.
void add_product(Vec3& s, Vec3 v, double w) { s += v * w; }

// corner_normals when every face of a vertex is within the crease angle of every other: each
// corner of vertex v gets normalize(Σ weight·unit face normal) over the corners of v, summed in
// corner order (the order of the general loop, so the same bits), and the vertices' normals are
// numbered in vertex order.  Scattered face by face: no per-corner arrays but the result.
// The indices are per position (CornerNormals::position_normal).  Returns false, leaving `out`
// to the general loop, when a used vertex's sum is zero (its corners
// then keep their own faces' normals).
bool smooth_corner_normals(const Mesh& mesh, NormalWeighting weighting, CornerNormals& out) {
  const std::size_t nv = mesh.positions.size();
  // The sums are accumulated in out.normals itself and then packed: used vertex v's normal
  // moves to its rank among the used vertices (≤ v), so nothing is overwritten before it is read.
  std::vector<Vec3>& sum = out.normals;
  sum.reserve(nv);
  prefault_pages(sum.data(), nv * sizeof(Vec3));  // a fresh array: its pages mapped in one call
  sum.assign(nv, Vec3{});
  std::vector<std::uint32_t> index(nv, kNoIndex);  // per vertex: used (0) or not, then its normal
  std::vector<Vec3> scratch;
  const bool triangle_list = weighting == NormalWeighting::Area && mesh_is_triangle_list(mesh);
  if (triangle_list) {
    // The loop below for faces 3f, 3f+1, 3f+2 (the same sums in the same order), without the
    // face spans and the per-face corner loop.
    // Four faces at a time: their four unit normals and lengths from one vector square root and
    // division per coordinate (detail/unit_vectors4.h: the scalar operations' bits), then added
    // to the sums face by face, in face order as before.
    const std::uint32_t* pi = mesh.position_indices.data();
    const Vec3* pos = mesh.positions.data();
    const std::size_t faces = mesh.corner_count() / 3;
    detail::Vec3Lanes4 lanes{};
    std::size_t f = 0;
    for (; f + 4 <= faces; f += 4) {
      for (std::size_t k = 0; k < 4; ++k) {
        const std::uint32_t* t = pi + 3 * (f + k);
        const Vec3 pa = pos[t[0]];
        const Vec3 fv = cross(pos[t[1]] - pa, pos[t[2]] - pa);
        lanes.x[k] = fv.x, lanes.y[k] = fv.y, lanes.z[k] = fv.z;
      }
      detail::make_unit4<detail::NotUnit::Zero>(lanes);
      for (std::size_t k = 0; k < 4; ++k) {
        const std::uint32_t* t = pi + 3 * (f + k);
        const Vec3 n{lanes.x[k], lanes.y[k], lanes.z[k]};
        const double area = 0.5 * lanes.length[k];
        add_product(sum[t[0]], n, area);
        add_product(sum[t[1]], n, area);
        add_product(sum[t[2]], n, area);
        index[t[0]] = index[t[1]] = index[t[2]] = 0;
      }
    }
    for (; f < faces; ++f) {
      const std::uint32_t a = pi[3 * f], b = pi[3 * f + 1], d = pi[3 * f + 2];
      const Vec3 pa = pos[a];
      const Vec3 fv = cross(pos[b] - pa, pos[d] - pa);
      const double l2 = length_squared(fv), len = std::sqrt(l2);
      const Vec3 n = l2 > 0 ? fv / len : Vec3{};
      const double area = 0.5 * len;
      add_product(sum[a], n, area);
      add_product(sum[b], n, area);
      add_product(sum[d], n, area);
      index[a] = index[b] = index[d] = 0;
    }
  }
  for (std::size_t f = 0; f < (triangle_list ? 0 : mesh.face_count()); ++f) {
    const auto face = mesh.face(f);
    const Vec3 fv = face_vector(mesh, f, scratch);
    // normalize(fv) and 0.5·length(fv) from one square root (l² > 0 ⇔ l > 0).
    const double l2 = length_squared(fv), len = std::sqrt(l2);
    const Vec3 n = l2 > 0 ? fv / len : Vec3{};
    if (weighting == NormalWeighting::Area) {
      const double area = 0.5 * len;
      for (const std::uint32_t v : face) {
        add_product(sum[v], n, area);
        index[v] = 0;
      }
      continue;
    }
    for (std::size_t k = 0; k < face.size(); ++k) {
      add_product(sum[face[k]], n, corner_angle(mesh, face, k));
      index[face[k]] = 0;
    }
  }
  // Every sum made unit in place, four at a time (an unused vertex's zero sum stays zero and is
  // dropped below), then the used ones packed.
  {
    detail::Vec3Lanes4 lanes{};
    std::size_t v = 0;
    for (; v + 4 <= nv; v += 4) {
      for (std::size_t k = 0; k < 4; ++k) lanes.x[k] = sum[v + k].x, lanes.y[k] = sum[v + k].y, lanes.z[k] = sum[v + k].z;
      detail::make_unit4<detail::NotUnit::Kept>(lanes);
      for (std::size_t k = 0; k < 4; ++k) {
        if (index[v + k] != kNoIndex && !(lanes.length[k] > 0)) return false;  // ⇔ !(length_squared > 0)
        sum[v + k] = {lanes.x[k], lanes.y[k], lanes.z[k]};
      }
    }
    for (; v < nv; ++v) {
      if (index[v] != kNoIndex && !(length_squared(sum[v]) > 0)) return false;
      sum[v] = normalize(sum[v]);
    }
  }
  std::size_t used = 0;
  for (std::size_t v = 0; v < nv; ++v) {
    if (index[v] == kNoIndex) continue;
    index[v] = static_cast<std::uint32_t>(used);
    sum[used++] = sum[v];
  }
  sum.resize(used);
  out.normal_indices.clear();
  out.position_normal = std::move(index);
  return true;
}

// Faces within the crease angle of each other are smoothed together: cos of the angle between
// their unit normals at least cos(crease).  A small slack keeps exactly-at-threshold pairs.
double cos_crease_of(const VertexNormalOptions& options) {
  const double crease = std::clamp(options.crease_angle_deg, 0.0, 180.0);
  return portable_cos(crease * std::numbers::pi / 180.0) - 1e-12;
}
// The dot of two unit (or zero) normals is at least −1 − 1e-15 after rounding: below this
// threshold every face of a vertex is within the crease angle of every other.
bool never_creased(double cos_crease) { return cos_crease < -1.0 - 1e-14; }

// The index of `n` among a vertex's normals (those from `first` on), appended if new: corners of
// one vertex with the same normal share one entry.
std::uint32_t vertex_normal_entry(std::vector<Vec3>& normals, std::size_t first, const Vec3& n) {
  for (std::size_t k = first; k < normals.size(); ++k)
    if (normals[k] == n) return static_cast<std::uint32_t>(k);
  normals.push_back(n);
  return static_cast<std::uint32_t>(normals.size() - 1);
}

}  // namespace

CornerNormals corner_normals(const Mesh& mesh, const VertexNormalOptions& options) {
  const double cos_crease = cos_crease_of(options);
  CornerNormals out;
  if (never_creased(cos_crease) && smooth_corner_normals(mesh, options.weighting, out)) return out;

  const std::size_t nv = mesh.positions.size(), nc = mesh.corner_count(), nf = mesh.face_count();
  // Per face its unit normal; per face (area) or per corner (angle) the weight; per corner its face.
  const bool by_area = options.weighting == NormalWeighting::Area;
  std::vector<Vec3> fn(nf), scratch;
  std::vector<double> w(by_area ? nf : nc);
  std::vector<std::uint32_t> corner_face(nc);
  for (std::size_t f = 0; f < nf; ++f) {
    const Vec3 fv = face_vector(mesh, f, scratch);
    fn[f] = length_squared(fv) > 0 ? normalize(fv) : Vec3{};
    const auto face = mesh.face(f);
    const std::uint32_t b = mesh.face_begin(f);
    if (by_area) w[f] = 0.5 * length(fv);
    for (std::size_t k = 0; k < face.size(); ++k) {
      if (!by_area) w[b + k] = corner_angle(mesh, face, k);
      corner_face[b + k] = static_cast<std::uint32_t>(f);
    }
  }
  auto weight = [&](std::uint32_t c) { return w[by_area ? corner_face[c] : c]; };

  // Per vertex its corners (counting sort, CSR).
  std::vector<std::uint32_t> start(nv + 1, 0), around(nc);
  for (std::uint32_t v : mesh.position_indices) ++start[v + 1];
  for (std::size_t v = 0; v < nv; ++v) start[v + 1] += start[v];
  {
    std::vector<std::uint32_t> fill(start.begin(), start.end() - 1);
    for (std::uint32_t c = 0; c < nc; ++c) around[fill[mesh.position_indices[c]]++] = c;
  }

  out.normals.clear();
  out.normals.reserve(nv);
  out.position_normal.clear();
  out.normal_indices.assign(nc, kNoIndex);
  for (std::size_t v = 0; v < nv; ++v) {
    const std::size_t first_normal = out.normals.size();
    for (std::uint32_t i = start[v]; i < start[v + 1]; ++i) {
      const std::uint32_t c = around[i];
      const Vec3 own = fn[corner_face[c]];
      const bool degenerate = length_squared(own) == 0;  // no normal: take the smooth one
      Vec3 sum{};
      for (std::uint32_t j = start[v]; j < start[v + 1]; ++j) {
        const std::uint32_t c2 = around[j];
        const Vec3 other = fn[corner_face[c2]];
        if (degenerate || c2 == c || dot(own, other) >= cos_crease) sum += other * weight(c2);
      }
      Vec3 result = length_squared(sum) > 0 ? normalize(sum) : own;
      out.normal_indices[c] = vertex_normal_entry(out.normals, first_normal, result);
    }
  }
  return out;
}

std::uint32_t SomeCornerNormals::index_of(const Mesh& mesh, std::uint32_t corner) const {
  const std::uint32_t v = slot[mesh.position_indices[corner]];
  if (vertex_normal[v] != kNoIndex) return vertex_normal[v];
  const auto first = corners.begin() + corner_start[v], last = corners.begin() + corner_start[v + 1];
  return corner_normal[static_cast<std::size_t>(std::lower_bound(first, last, corner) - corners.begin())];
}

SomeCornerNormals corner_normals_of(const Mesh& mesh, std::span<const std::uint32_t> vertices,
                                    const VertexNormalOptions& options) {
  SomeCornerNormals out;
  const double cos_crease = cos_crease_of(options);
  const bool by_area = options.weighting == NormalWeighting::Area;
  const std::size_t nv = vertices.size();
  // Per position its entry s (vertex s: vertices[s]), to pass over the other vertices' corners.
  std::vector<std::uint32_t>& slot = out.slot;
  slot.assign(mesh.positions.size(), kNoIndex);
  for (std::size_t s = 0; s < nv; ++s) slot[vertices[s]] = static_cast<std::uint32_t>(s);
  auto wanted = [&](std::uint32_t v) { return slot[v] != kNoIndex; };
  std::vector<Vec3> scratch;
  // Never creased: smooth_corner_normals' sums, face by face, for these vertices only; a vertex
  // whose sum is positive has that one normal at every corner (its entry is its s).
  std::vector<std::uint32_t>& vertex_normal = out.vertex_normal;
  vertex_normal.assign(nv, kNoIndex);
  if (never_creased(cos_crease)) {
    std::vector<Vec3>& sum = out.normals;
    sum.assign(nv, Vec3{});
    for (std::size_t f = 0; f < mesh.face_count(); ++f) {
      const auto face = mesh.face(f);
      if (std::none_of(face.begin(), face.end(), wanted)) continue;
      const Vec3 fv = face_vector(mesh, f, scratch);
      const double l2 = length_squared(fv), len = std::sqrt(l2);
      const Vec3 n = l2 > 0 ? fv / len : Vec3{};
      for (std::size_t k = 0; k < face.size(); ++k)
        if (wanted(face[k])) add_product(sum[slot[face[k]]], n, by_area ? 0.5 * len : corner_angle(mesh, face, k));
    }
    for (std::size_t v = 0; v < nv; ++v)
      if (length_squared(sum[v]) > 0) {
        sum[v] = normalize(sum[v]);
        vertex_normal[v] = static_cast<std::uint32_t>(v);
      }
  }
  // The other vertices (creased, or a smooth sum that is zero or NaN, where corner_normals takes
  // its general loop too): every corner of them, grouped by vertex in corner order (counted,
  // then placed), with its face's row of unit normals and its weight.
  auto per_corner = [&](std::uint32_t v) { return wanted(v) && vertex_normal[slot[v]] == kNoIndex; };
  std::vector<std::uint32_t>& start = out.corner_start;
  start.assign(nv + 1, 0);
  for (std::uint32_t v : mesh.position_indices)
    if (per_corner(v)) ++start[slot[v] + 1];
  for (std::size_t v = 0; v < nv; ++v) start[v + 1] += start[v];
  if (start.back() == 0) {  // every vertex has its one normal
    start.clear();
    return out;
  }
  struct AroundCorner {
    std::uint32_t face_row;
    double weight;
  };
  std::vector<AroundCorner> around(start.back());
  out.corners.resize(start.back());
  std::vector<Vec3> face_row;  // the unit normals of the faces around those vertices
  {
    std::vector<std::uint32_t> fill(start.begin(), start.end() - 1);
    for (std::size_t f = 0; f < mesh.face_count(); ++f) {
      const auto face = mesh.face(f);
      if (std::none_of(face.begin(), face.end(), per_corner)) continue;
      const Vec3 fv = face_vector(mesh, f, scratch);
      face_row.push_back(length_squared(fv) > 0 ? normalize(fv) : Vec3{});
      const auto row = static_cast<std::uint32_t>(face_row.size() - 1);
      const std::uint32_t b = mesh.face_begin(f);
      for (std::size_t k = 0; k < face.size(); ++k) {
        if (!per_corner(face[k])) continue;
        const std::uint32_t at = fill[slot[face[k]]]++;
        out.corners[at] = static_cast<std::uint32_t>(b + k);
        around[at] = {row, by_area ? 0.5 * length(fv) : corner_angle(mesh, face, k)};
      }
    }
  }
  // Each such corner by corner_normals' general loop, numbered as there: corners of one vertex
  // with equal normals share the first one's entry.
  out.corner_normal.resize(around.size());
  for (std::size_t v = 0; v < nv; ++v) {
    const std::size_t first_normal = out.normals.size();
    for (std::uint32_t i = start[v]; i < start[v + 1]; ++i) {
      const Vec3 own = face_row[around[i].face_row];
      const bool degenerate = length_squared(own) == 0;  // no normal: take the smooth one
      Vec3 sum{};
      for (std::uint32_t j = start[v]; j < start[v + 1]; ++j) {
        const Vec3 other = face_row[around[j].face_row];
        if (degenerate || j == i || dot(own, other) >= cos_crease) sum += other * around[j].weight;
      }
      const Vec3 result = length_squared(sum) > 0 ? normalize(sum) : own;
      out.corner_normal[i] = vertex_normal_entry(out.normals, first_normal, result);
    }
  }
  return out;
}

void compute_vertex_normals(Mesh& mesh, const VertexNormalOptions& options) {
  CornerNormals n = corner_normals(mesh, options);
  if (n.normal_indices.empty()) {
    n.normal_indices.resize(mesh.corner_count());
    for (std::size_t c = 0; c < mesh.corner_count(); ++c) n.normal_indices[c] = n.position_normal[mesh.position_indices[c]];
  }
  mesh.normals = std::move(n.normals);
  mesh.normal_indices = std::move(n.normal_indices);
}

}  // namespace softgfx
