// The indexed face set: building, validation, bounds, transformation and triangulation (fan for
// convex polygons, ear clipping in the Newell plane for non-convex ones).
#include <softgfx/geometry/mesh.h>

#include <algorithm>
#include <cmath>
#include <string>

#include <softgfx/geometry/normals.h>
#include <softgfx/util/error.h>

namespace softgfx {

void Mesh::add_face(std::span<const std::uint32_t> vertices) { add_face(vertices, {}, {}); }

void Mesh::add_face(std::span<const std::uint32_t> vertices, std::span<const std::uint32_t> texcoords_idx,
                    std::span<const std::uint32_t> normals_idx) {
  const std::size_t before = position_indices.size();
  position_indices.insert(position_indices.end(), vertices.begin(), vertices.end());
  // Keep the per-corner arrays aligned with position_indices: start them (filled with kNoIndex
  // for the earlier corners) the first time a face brings them.
  auto extend = [&](std::vector<std::uint32_t>& idx, std::span<const std::uint32_t> given) {
    if (given.empty() && idx.empty()) return;
    if (idx.empty()) idx.assign(before, kNoIndex);
    if (given.empty()) idx.resize(before + vertices.size(), kNoIndex);
    else {
      if (given.size() != vertices.size()) fail("mesh face: attribute index count differs from vertex count");
      idx.insert(idx.end(), given.begin(), given.end());
    }
  };
  extend(texcoord_indices, texcoords_idx);
  extend(normal_indices, normals_idx);
  face_offsets.push_back(static_cast<std::uint32_t>(position_indices.size()));
  if (!face_materials.empty()) face_materials.push_back(kNoIndex);
}

void Mesh::reserve(std::size_t vertices, std::size_t faces, std::size_t corners) {
  positions.reserve(vertices);
  face_offsets.reserve(faces + 1);
  position_indices.reserve(corners);
}

void Mesh::validate() const {
  if (face_offsets.empty() || face_offsets.front() != 0) fail("mesh: face offsets must start at 0");
  if (face_offsets.back() != position_indices.size()) fail("mesh: face offsets do not end at the corner count");
  for (std::size_t f = 0; f + 1 < face_offsets.size(); ++f)
    if (face_offsets[f + 1] < face_offsets[f]) fail("mesh: face " + std::to_string(f) + " has negative size");
  auto check = [&](const std::vector<std::uint32_t>& idx, std::size_t n, const char* what, bool allow_none) {
    for (std::size_t c = 0; c < idx.size(); ++c) {
      if (idx[c] == kNoIndex && allow_none) continue;
      if (idx[c] >= n)
        fail(std::string("mesh: corner ") + std::to_string(c) + " " + what + " index " + std::to_string(idx[c]) +
             " out of range (" + std::to_string(n) + ")");
    }
  };
  check(position_indices, positions.size(), "position", false);
  if (!texcoord_indices.empty() && texcoord_indices.size() != position_indices.size())
    fail("mesh: texcoord indices do not match the corners");
  if (!normal_indices.empty() && normal_indices.size() != position_indices.size())
    fail("mesh: normal indices do not match the corners");
  check(texcoord_indices, texcoords.size(), "texcoord", true);
  check(normal_indices, normals.size(), "normal", true);
  if (!face_materials.empty() && face_materials.size() != face_count()) fail("mesh: face materials do not match the faces");
  check(face_materials, materials.size(), "material", true);
  if (!colors.empty() && colors.size() != positions.size()) fail("mesh: colours do not match the positions");
}

MeshBounds bounds(const Mesh& mesh) {
  MeshBounds b;
  for (Vec3 p : mesh.positions) b.add(p);
  return b;
}

std::size_t triangle_count(const Mesh& mesh) {
  std::size_t n = 0;
  for (std::size_t f = 0; f < mesh.face_count(); ++f) {
    const std::uint32_t s = mesh.face_size(f);
    if (s >= 3) n += s - 2;
  }
  return n;
}

void transform(Mesh& mesh, const Mat4& m) {
  const bool affine = m.m[3][0] == 0 && m.m[3][1] == 0 && m.m[3][2] == 0 && m.m[3][3] == 1;
  if (affine)
    for (Vec3& p : mesh.positions) p = apply_affine(m, p);
  else
    for (Vec3& p : mesh.positions) p = apply_point(m, p);

  Mat3 linear;
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c < 3; ++c) linear.m[r][c] = m.m[r][c];
  if (!mesh.normals.empty()) {
    // n' = (M⁻¹)ᵀ n keeps n' perpendicular to every transformed tangent: (Mt)·n' = t·n = 0.
    const Mat3 it = transpose(inverse(linear));
    for (Vec3& n : mesh.normals) n = normalize(it * n);
  }
  if (determinant(linear) < 0) {
    // A mirror turns counterclockwise faces clockwise; reverse each face to keep fronts outward.
    auto reverse_faces = [&](std::vector<std::uint32_t>& idx) {
      if (idx.empty()) return;
      for (std::size_t f = 0; f < mesh.face_count(); ++f)
        std::reverse(idx.begin() + mesh.face_offsets[f], idx.begin() + mesh.face_offsets[f + 1]);
    };
    reverse_faces(mesh.position_indices);
    reverse_faces(mesh.texcoord_indices);
    reverse_faces(mesh.normal_indices);
  }
}

Mesh transformed(Mesh mesh, const Mat4& m) {
  transform(mesh, m);
  return mesh;
}

namespace {

// Ear clipping of one simple polygon given in 2D, counterclockwise (Meisters' two-ears theorem:
// a simple polygon with n > 3 vertices has an ear, a convex corner whose triangle holds no
// other vertex; cutting it leaves a simple polygon).  Emits local corner indices.
// Near-linear for the polygons of real files rather than O(n²) per pass: the ring is a linked
// list (cutting an ear is O(1)), and only the corners that are reflex are tested against a
// candidate ear, looked up in a uniform grid of about one cell per reflex corner over the
// polygon's bounds.  That suffices: a triangle abc of a simple polygon that holds any other vertex
// holds a reflex one, and cutting ears only shrinks the interior angles of the remaining corners,
// so no corner turns reflex later (and one that turns convex leaves the test).  Once none is left
// the rest is convex and every corner an ear.  (Thin ears spanning many cells can still cost more
// than their share; the polygons of real files are far from that.)
void ear_clip(const std::vector<Vec2>& pts, std::vector<std::array<std::uint32_t, 3>>& out) {
  const auto n = static_cast<std::uint32_t>(pts.size());
  auto cross3 = [](Vec2 a, Vec2 b, Vec2 c) { return cross(b - a, c - a); };
  auto inside = [&](Vec2 p, Vec2 a, Vec2 b, Vec2 c) {
    // Closed triangle test: a vertex on the ear's boundary also blocks it.
    return cross3(a, b, p) >= 0 && cross3(b, c, p) >= 0 && cross3(c, a, p) >= 0;
  };
  std::vector<std::uint32_t> prev(n), next(n);
  for (std::uint32_t k = 0; k < n; ++k) prev[k] = (k + n - 1) % n, next[k] = (k + 1) % n;
  // The corners that can block an ear: reflex ones that are still on the ring (a reflex corner
  // turns convex as ears are cut beside it, and then blocks nothing any more).
  std::vector<char> blocks(n, 0);
  std::size_t live = 0;

  // The grid of the reflex corners (cells in compressed rows: cell_start, members).
  std::vector<std::uint32_t> blockers;
  Vec2 lo = pts[0], hi = pts[0];
  for (std::uint32_t k = 0; k < n; ++k) {
    lo = {std::min(lo.x, pts[k].x), std::min(lo.y, pts[k].y)};
    hi = {std::max(hi.x, pts[k].x), std::max(hi.y, pts[k].y)};
    if (cross3(pts[prev[k]], pts[k], pts[next[k]]) < 0) blockers.push_back(k), blocks[k] = 1, ++live;
  }
  // (Rebuilt from the live reflex corners whenever half of them have turned convex, so that a
  // query never wades through dead members: O(n) in all, since each rebuild halves the count.)
  int side = 1;
  double sx = 0, sy = 0;
  std::vector<std::uint32_t> cell_start, members;
  std::size_t built = 0;
  auto cell_x = [&](double x) { return std::clamp(static_cast<int>((x - lo.x) * sx), 0, side - 1); };
  auto cell_y = [&](double y) { return std::clamp(static_cast<int>((y - lo.y) * sy), 0, side - 1); };
  auto cell_of = [&](std::uint32_t k) {
    return static_cast<std::size_t>(cell_y(pts[k].y)) * static_cast<std::size_t>(side) + static_cast<std::size_t>(cell_x(pts[k].x));
  };
  auto build_grid = [&] {
    std::erase_if(blockers, [&](std::uint32_t k) { return !blocks[k]; });
    built = blockers.size();
    side = std::max(1, static_cast<int>(std::ceil(std::sqrt(static_cast<double>(built)))));
    sx = hi.x > lo.x ? side / (hi.x - lo.x) : 0.0;
    sy = hi.y > lo.y ? side / (hi.y - lo.y) : 0.0;
    const std::size_t cells = static_cast<std::size_t>(side) * static_cast<std::size_t>(side);
    cell_start.assign(cells + 1, 0);
    members.resize(built);
    for (std::uint32_t k : blockers) ++cell_start[cell_of(k) + 1];
    for (std::size_t c = 0; c < cells; ++c) cell_start[c + 1] += cell_start[c];
    std::vector<std::uint32_t> fill(cell_start.begin(), cell_start.end() - 1);
    for (std::uint32_t k : blockers) members[fill[cell_of(k)]++] = k;
  };
  build_grid();

  auto is_ear = [&](std::uint32_t ia, std::uint32_t ib, std::uint32_t ic) {
    const Vec2 a = pts[ia], b = pts[ib], c = pts[ic];
    // A straight corner (cross = 0) is clipped too: its triangle has no area and removing it
    // leaves the polygon's region unchanged.
    if (cross3(a, b, c) < 0) return false;
    if (live == 0) return true;  // a ring without reflex corners is convex: every corner is an ear
    if (2 * live < built) build_grid();
    const int x0 = cell_x(std::min({a.x, b.x, c.x})), x1 = cell_x(std::max({a.x, b.x, c.x}));
    const int y0 = cell_y(std::min({a.y, b.y, c.y})), y1 = cell_y(std::max({a.y, b.y, c.y}));
    for (int cy = y0; cy <= y1; ++cy)
      for (int cx = x0; cx <= x1; ++cx) {
        const std::size_t cell = static_cast<std::size_t>(cy) * static_cast<std::size_t>(side) + static_cast<std::size_t>(cx);
        for (std::uint32_t m = cell_start[cell]; m < cell_start[cell + 1]; ++m) {
          const std::uint32_t j = members[m];
          if (!blocks[j] || j == ia || j == ib || j == ic) continue;
          const Vec2 p = pts[j];
          if (p == a || p == b || p == c) continue;  // a repeated point does not block
          if (inside(p, a, b, c)) return false;
        }
      }
    return true;
  };

  std::uint32_t remaining = n, cur = 0;
  std::uint32_t guard = 0;  // a full pass without an ear: not simple; fall back to a fan
  while (remaining > 3) {
    const std::uint32_t ia = prev[cur], ic = next[cur];
    if (guard >= remaining || is_ear(ia, cur, ic)) {
      out.push_back({ia, cur, ic});
      if (blocks[cur]) blocks[cur] = 0, --live;
      next[ia] = ic;
      prev[ic] = ia;
      for (const std::uint32_t v : {ia, ic})
        if (blocks[v] && cross3(pts[prev[v]], pts[v], pts[next[v]]) >= 0) blocks[v] = 0, --live;
      --remaining;
      guard = 0;
      cur = ic;
    } else {
      ++guard;
      cur = ic;
    }
  }
  // The last three in their original order, from the lowest index (as the ring keeps them).
  std::uint32_t first = cur;
  for (std::uint32_t k = 0, v = cur; k < 3; ++k, v = next[v]) first = std::min(first, v);
  out.push_back({first, next[first], next[next[first]]});
}

}  // namespace

Triangulation triangulate(const Mesh& mesh) {
  Triangulation t;
  const std::size_t nt = triangle_count(mesh);
  t.corners.reserve(nt);
  t.faces.reserve(nt);
  std::vector<Vec3> poly;
  std::vector<Vec2> pts;
  std::vector<std::array<std::uint32_t, 3>> local;
  for (std::size_t f = 0; f < mesh.face_count(); ++f) {
    const std::uint32_t b = mesh.face_begin(f), n = mesh.face_size(f);
    const auto fid = static_cast<std::uint32_t>(f);
    if (n < 3) continue;
    if (n == 3) {
      t.corners.push_back({b, b + 1, b + 2});
      t.faces.push_back(fid);
      continue;
    }
    poly.resize(n);
    for (std::uint32_t k = 0; k < n; ++k) poly[k] = mesh.corner_position(b + k);
    const Vec3 nrm = newell_vector(poly);
    // Convex (seen along the Newell normal): every turn is to the left or straight.
    bool convex = true;
    for (std::uint32_t k = 0; k < n && convex; ++k) {
      const Vec3 e0 = poly[(k + 1) % n] - poly[k], e1 = poly[(k + 2) % n] - poly[(k + 1) % n];
      if (dot(cross(e0, e1), nrm) < 0) convex = false;
    }
    if (convex) {
      for (std::uint32_t k = 1; k + 1 < n; ++k) {
        t.corners.push_back({b, b + k, b + k + 1});
        t.faces.push_back(fid);
      }
      continue;
    }
    // Project onto the coordinate plane where the Newell normal is largest; drop that axis and
    // order the two kept axes so the polygon runs counterclockwise in 2D.
    const double ax = std::abs(nrm.x), ay = std::abs(nrm.y), az = std::abs(nrm.z);
    int u = 0, v = 1;
    double sign = nrm.z;
    if (ax >= ay && ax >= az) { u = 1; v = 2; sign = nrm.x; }
    else if (ay >= az) { u = 2; v = 0; sign = nrm.y; }
    pts.resize(n);
    for (std::uint32_t k = 0; k < n; ++k)
      pts[k] = sign >= 0 ? Vec2{poly[k][u], poly[k][v]} : Vec2{poly[k][v], poly[k][u]};
    local.clear();
    ear_clip(pts, local);
    for (const auto& tri : local) {
      t.corners.push_back({b + tri[0], b + tri[1], b + tri[2]});
      t.faces.push_back(fid);
    }
  }
  return t;
}

Mesh triangulated(const Mesh& mesh) {
  const Triangulation t = triangulate(mesh);
  Mesh out;
  out.positions = mesh.positions;
  out.texcoords = mesh.texcoords;
  out.normals = mesh.normals;
  out.colors = mesh.colors;
  out.materials = mesh.materials;
  out.face_offsets.resize(t.corners.size() + 1);
  out.position_indices.resize(t.corners.size() * 3);
  if (mesh.has_texcoords()) out.texcoord_indices.resize(t.corners.size() * 3);
  if (mesh.has_normals()) out.normal_indices.resize(t.corners.size() * 3);
  if (!mesh.face_materials.empty()) out.face_materials.resize(t.corners.size());
  for (std::size_t i = 0; i < t.corners.size(); ++i) {
    out.face_offsets[i + 1] = static_cast<std::uint32_t>(3 * (i + 1));
    for (int k = 0; k < 3; ++k) {
      const std::uint32_t c = t.corners[i][static_cast<std::size_t>(k)];
      out.position_indices[3 * i + static_cast<std::size_t>(k)] = mesh.position_indices[c];
      if (mesh.has_texcoords()) out.texcoord_indices[3 * i + static_cast<std::size_t>(k)] = mesh.texcoord_indices[c];
      if (mesh.has_normals()) out.normal_indices[3 * i + static_cast<std::size_t>(k)] = mesh.normal_indices[c];
    }
    if (!mesh.face_materials.empty()) out.face_materials[i] = mesh.face_materials[t.faces[i]];
  }
  // Face ranges map to the first triangle of their first face.
  auto remap = [&](const std::vector<FaceRange>& in, std::vector<FaceRange>& o) {
    for (const FaceRange& r : in) {
      auto it = std::lower_bound(t.faces.begin(), t.faces.end(), r.first_face);
      o.push_back({r.name, static_cast<std::uint32_t>(it - t.faces.begin())});
    }
  };
  remap(mesh.objects, out.objects);
  remap(mesh.groups, out.groups);
  return out;
}

std::vector<std::array<std::uint32_t, 2>> unique_edges(const Mesh& mesh) {
  std::vector<std::array<std::uint32_t, 2>> edges;
  edges.reserve(mesh.corner_count());
  for (std::size_t f = 0; f < mesh.face_count(); ++f) {
    const auto face = mesh.face(f);
    const std::size_t n = face.size();
    if (n < 2) continue;
    for (std::size_t k = 0; k < n; ++k) {
      std::uint32_t a = face[k], b = face[(k + 1) % n];
      if (a == b) continue;
      if (n == 2 && k == 1) break;  // a two-corner face is one segment, not two
      if (a > b) std::swap(a, b);
      edges.push_back({a, b});
    }
  }
  std::sort(edges.begin(), edges.end());
  edges.erase(std::unique(edges.begin(), edges.end()), edges.end());
  return edges;
}

}  // namespace softgfx
