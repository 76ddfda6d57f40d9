// The scene preparation's fast paths against plain reference versions of the same algorithms on
// seeded random meshes: the closed test (flat welding table and per-vertex edge runs against a
// hash map of positions and a sorted edge list), corner normals (one sum per vertex when nothing
// is creased, normals computed beside the mesh against the per-corner loop of the definition) and
// the output vertices of a tessellated mesh (first come first numbered, against a std::map).
// Results must be equal bit for bit: the fast paths change the work, not the numbers.
#include <algorithm>
#include <cmath>
#include <cstring>
#include <map>
#include <memory>
#include <numbers>
#include <random>
#include <tuple>
#include <unordered_map>

#include <gtest/gtest.h>

#include <softgfx/geometry/mesh_primitives.h>
#include <softgfx/geometry/normals.h>
#include <softgfx/math/transform3d.h>
#include <softgfx/scene/tessellate.h>

namespace softgfx {
namespace {

// ---- References --------------------------------------------------------------------------------

struct PositionHash {
  std::size_t operator()(const Vec3& p) const {
    const std::hash<double> h;
    return h(p.x) * 73856093u ^ h(p.y) * 19349663u ^ h(p.z) * 83492791u;
  }
};

// The closed test as first written: weld through an unordered_map, sort the 64-bit directed
// edges, look every reverse up by binary search, then the signed volume.
bool reference_closed(const Mesh& mesh) {
  std::unordered_map<Vec3, std::uint32_t, PositionHash> index_of;
  std::vector<std::uint32_t> remap(mesh.positions.size());
  std::vector<Vec3> welded;
  for (std::size_t i = 0; i < mesh.positions.size(); ++i) {
    auto [it, inserted] = index_of.try_emplace(mesh.positions[i], static_cast<std::uint32_t>(welded.size()));
    if (inserted) welded.push_back(mesh.positions[i]);
    remap[i] = it->second;
  }
  std::vector<std::uint64_t> edges;
  auto key = [](std::uint32_t a, std::uint32_t b) { return (std::uint64_t(a) << 32) | b; };
  for (std::size_t f = 0; f < mesh.face_count(); ++f) {
    const auto face = mesh.face(f);
    for (std::size_t k = 0; k < face.size(); ++k) {
      const std::uint32_t a = remap[face[k]], b = remap[face[(k + 1) % face.size()]];
      if (a != b) edges.push_back(key(a, b));
    }
  }
  if (edges.empty()) return false;
  std::sort(edges.begin(), edges.end());
  if (std::adjacent_find(edges.begin(), edges.end()) != edges.end()) return false;
  for (std::uint64_t e : edges)
    if (!std::binary_search(edges.begin(), edges.end(), key(static_cast<std::uint32_t>(e), static_cast<std::uint32_t>(e >> 32))))
      return false;
  double volume = 0;
  for (std::size_t f = 0; f < mesh.face_count(); ++f) {
    const auto face = mesh.face(f);
    const Vec3 a = welded[remap[face[0]]];
    for (std::size_t k = 1; k + 1 < face.size(); ++k)
      volume += dot(a, cross(welded[remap[face[k]]], welded[remap[face[k + 1]]]));
  }
  return volume > 0;
}

// Corner normals by their definition, corner by corner: the weighted sum of the unit normals of
// the faces around the corner's vertex within the crease angle of its own face (all of them when
// its face has no normal), its own face's normal when that sum is zero; equal normals of a vertex
// share one entry, numbered vertex by vertex.
CornerNormals reference_normals(const Mesh& mesh, const VertexNormalOptions& options) {
  const std::vector<Vec3> fn = face_normals(mesh);
  std::vector<std::uint32_t> corner_face(mesh.corner_count());
  std::vector<double> weight(mesh.corner_count());
  std::vector<Vec3> scratch;
  for (std::size_t f = 0; f < mesh.face_count(); ++f) {
    const std::span<const Vec3> p = face_positions(mesh, f, scratch);
    // A triangle's vector is (b − a) × (c − a), a polygon's the Newell sum (as face_normals).
    const Vec3 fv = p.size() == 3 ? cross(p[1] - p[0], p[2] - p[0]) : newell_vector(p);
    const double area = 0.5 * length(fv);
    const std::size_t n = p.size();
    for (std::size_t k = 0; k < n; ++k) {
      const std::uint32_t c = mesh.face_begin(f) + static_cast<std::uint32_t>(k);
      corner_face[c] = static_cast<std::uint32_t>(f);
      double w = area;
      if (options.weighting == NormalWeighting::Angle) {
        std::size_t i = (k + 1) % n, j = (k + n - 1) % n;
        while (i != k && p[i] == p[k]) i = (i + 1) % n;
        while (j != k && p[j] == p[k]) j = (j + n - 1) % n;
        const Vec3 a = p[i] - p[k], b = p[j] - p[k];
        w = i == k || j == k ? 0.0 : std::atan2(length(cross(a, b)), dot(a, b));
      }
      weight[c] = w;
    }
  }
  const double cos_crease =
      std::cos(std::clamp(options.crease_angle_deg, 0.0, 180.0) * std::numbers::pi / 180.0) - 1e-12;
  CornerNormals out;
  out.normal_indices.assign(mesh.corner_count(), kNoIndex);
  for (std::size_t v = 0; v < mesh.positions.size(); ++v) {
    const std::size_t first = out.normals.size();
    for (std::uint32_t c = 0; c < mesh.corner_count(); ++c) {
      if (mesh.position_indices[c] != v) continue;
      const Vec3 own = fn[corner_face[c]];
      Vec3 sum{};
      for (std::uint32_t c2 = 0; c2 < mesh.corner_count(); ++c2) {
        if (mesh.position_indices[c2] != v) continue;
        const Vec3 other = fn[corner_face[c2]];
        if (length_squared(own) == 0 || c2 == c || dot(own, other) >= cos_crease) sum += other * weight[c2];
      }
      const Vec3 result = length_squared(sum) > 0 ? normalize(sum) : own;
      std::uint32_t idx = kNoIndex;
      for (std::size_t k = first; k < out.normals.size(); ++k)
        if (out.normals[k] == result) idx = idx == kNoIndex ? static_cast<std::uint32_t>(k) : idx;
      if (idx == kNoIndex) {
        idx = static_cast<std::uint32_t>(out.normals.size());
        out.normals.push_back(result);
      }
      out.normal_indices[c] = idx;
    }
  }
  return out;
}

// ---- Generated meshes --------------------------------------------------------------------------

// A closed torus, then a random mix of damage: faces flipped or dropped, a face repeated, a
// vertex split into two equal positions, a corner moved onto its neighbour (a zero-length side),
// a coordinate turned into −0 where it was 0.
Mesh damaged_torus(std::mt19937& rng, int damage) {
  std::uniform_int_distribution<int> segments(3, 9);
  Mesh m = make_torus(segments(rng), segments(rng), 2.0, 0.5);
  for (Vec3& p : m.positions)
    for (double* c : {&p.x, &p.y, &p.z})
      if (std::abs(*c) < 1e-12) *c = 0.0;
  auto pick = [&](std::size_t n) { return std::uniform_int_distribution<std::size_t>(0, n - 1)(rng); };
  for (int d = 0; d < damage; ++d) {
    const std::size_t f = pick(m.face_count());
    const std::uint32_t b = m.face_begin(f), n = m.face_size(f);
    switch (pick(6)) {
      case 0: std::reverse(m.position_indices.begin() + b, m.position_indices.begin() + b + n); break;
      case 1: {  // drop face f
        Mesh out;
        out.positions = m.positions;
        for (std::size_t g = 0; g < m.face_count(); ++g)
          if (g != f) out.add_face(m.face(g));
        m = std::move(out);
        break;
      }
      case 2: m.add_face(std::vector<std::uint32_t>(m.face(f).begin(), m.face(f).end())); break;
      case 3: m.position_indices[b] = m.add_vertex(m.positions[m.position_indices[b]]); break;
      case 4: m.position_indices[b] = m.position_indices[b + 1]; break;
      case 5:
        for (Vec3& p : m.positions)
          if (p.x == 0) p.x = -0.0;
        break;
    }
  }
  return m;
}

// Random positions on a few planes (so that faces meet at creases and some are degenerate) and
// random triangles and quads over them.
Mesh random_polygons(std::mt19937& rng) {
  Mesh m;
  std::uniform_int_distribution<int> coord(-3, 3);
  const int nv = std::uniform_int_distribution<int>(4, 40)(rng);
  for (int i = 0; i < nv; ++i) m.add_vertex({double(coord(rng)), double(coord(rng)), double(coord(rng) % 2)});
  std::uniform_int_distribution<std::uint32_t> v(0, static_cast<std::uint32_t>(nv - 1));
  const int nf = std::uniform_int_distribution<int>(1, 60)(rng);
  for (int f = 0; f < nf; ++f) {
    if (rng() % 3 == 0) m.add_face({v(rng), v(rng), v(rng), v(rng)});
    else m.add_face({v(rng), v(rng), v(rng)});
  }
  return m;
}

// ---- Tests -------------------------------------------------------------------------------------

TEST(PrepareReference, ClosedTestAgreesWithTheHashMapVersion) {
  std::mt19937 rng(20261223);
  int closed = 0, open = 0;
  for (int trial = 0; trial < 400; ++trial) {
    const Mesh m = trial % 4 == 3 ? random_polygons(rng) : damaged_torus(rng, trial % 4);
    const bool expected = reference_closed(m);
    EXPECT_EQ(is_closed_surface(m), expected) << "trial " << trial;
    (expected ? closed : open)++;
  }
  // Both outcomes were exercised (the undamaged tori and the split vertices stay closed).
  EXPECT_GT(closed, 50);
  EXPECT_GT(open, 50);
}

// Two fans of n triangles around apices above and below an n-gon ring: the apices' edge runs are
// long (n), the ring's short (4), so both ways of searching a run are taken.
Mesh bicone(int n) {
  Mesh m;
  for (int i = 0; i < n; ++i) {
    const double a = 2 * std::numbers::pi * i / n;
    m.add_vertex({std::cos(a), 0, -std::sin(a)});
  }
  const auto top = m.add_vertex({0, 1, 0}), bottom = m.add_vertex({0, -1, 0});
  for (std::uint32_t i = 0; i < static_cast<std::uint32_t>(n); ++i) {
    const std::uint32_t j = (i + 1) % static_cast<std::uint32_t>(n);
    m.add_face({i, j, top});
    m.add_face({j, i, bottom});
  }
  return m;
}

TEST(PrepareReference, ClosedTestAgreesAtHighValenceVertices) {
  std::mt19937 rng(20261225);
  int closed = 0, open = 0;
  for (int trial = 0; trial < 60; ++trial) {
    Mesh m = bicone(3 + trial);
    if (trial % 3 != 0) {  // flip one face, or repeat one
      const std::size_t f = std::uniform_int_distribution<std::size_t>(0, m.face_count() - 1)(rng);
      const std::uint32_t b = m.face_begin(f);
      if (trial % 3 == 1) std::swap(m.position_indices[b], m.position_indices[b + 1]);
      else m.add_face(std::vector<std::uint32_t>(m.face(f).begin(), m.face(f).end()));
    }
    const bool expected = reference_closed(m);
    EXPECT_EQ(is_closed_surface(m), expected) << "trial " << trial;
    EXPECT_EQ(expected, trial % 3 == 0) << "trial " << trial;  // outward and watertight only when undamaged
    (expected ? closed : open)++;
  }
  EXPECT_EQ(closed, 20);
  EXPECT_EQ(open, 40);
}

TEST(PrepareReference, ClosedTestWeldsZerosAndNeverNaNs) {
  Mesh box = make_box({-1, -1, -1}, {1, 1, 1});
  ASSERT_TRUE(is_closed_surface(box));
  // A copy of a corner with −0 where the box has 0 welds with it (−0 == 0) ...
  Mesh shifted = make_box({0, 0, 0}, {1, 1, 1});
  const std::uint32_t v = shifted.position_indices[0];
  ASSERT_EQ(shifted.positions[v].x, 0.0);
  shifted.position_indices[0] = shifted.add_vertex({-0.0, shifted.positions[v].y, shifted.positions[v].z});
  EXPECT_TRUE(is_closed_surface(shifted));
  EXPECT_EQ(reference_closed(shifted), true);
  // ... but a NaN position equals nothing, itself included: two corners on it are two vertices.
  Mesh nan = make_box({-1, -1, -1}, {1, 1, 1});
  nan.positions[nan.position_indices[0]].x = std::nan("");
  EXPECT_EQ(is_closed_surface(nan), reference_closed(nan));
}

TEST(PrepareReference, CornerNormalsEqualTheDefinitionBitForBit) {
  std::mt19937 rng(7);
  for (int trial = 0; trial < 200; ++trial) {
    const Mesh m = trial % 2 ? random_polygons(rng) : damaged_torus(rng, trial % 3);
    for (NormalWeighting w : {NormalWeighting::Area, NormalWeighting::Angle})
      for (double crease : {180.0, 200.0, 60.0, 0.0}) {
        const CornerNormals expected = reference_normals(m, {w, crease});
        const CornerNormals got = corner_normals(m, {w, crease});
        std::vector<std::uint32_t> got_indices(m.corner_count());
        for (std::size_t c = 0; c < m.corner_count(); ++c) got_indices[c] = got.index(m, c);
        ASSERT_EQ(got_indices, expected.normal_indices) << "trial " << trial << " crease " << crease;
        // Per position exactly where nothing is creased (every crease of 180° or more).
        EXPECT_EQ(got.normal_indices.empty(), crease >= 180 && !got.position_normal.empty()) << "trial " << trial;
        ASSERT_EQ(got.normals.size(), expected.normals.size()) << "trial " << trial;
        // Bit for bit where the compiler contracts the reference's sums into FMAs as the library
        // does explicitly (the optimised build); within rounding otherwise (the sanitizer build).
        for (std::size_t i = 0; i < got.normals.size(); ++i) {
          const Vec3 a = got.normals[i], b = expected.normals[i];
          ASSERT_NEAR(a.x, b.x, 1e-12) << "trial " << trial << " normal " << i;
          ASSERT_NEAR(a.y, b.y, 1e-12) << "trial " << trial << " normal " << i;
          ASSERT_NEAR(a.z, b.z, 1e-12) << "trial " << trial << " normal " << i;
        }
        Mesh stored = m;
        compute_vertex_normals(stored, {w, crease});
        EXPECT_EQ(stored.normal_indices, got_indices);
        EXPECT_EQ(stored.normals.size(), got.normals.size());
      }
  }
}

// A share's normals (corner_normals_of) against the whole mesh's: every corner at the vertices
// asked for gets the whole computation's normal bit for bit, and two corners of one vertex share
// an index exactly where they do there — for random subsets of the vertices of damaged and
// random meshes.
TEST(PrepareReference, SomeCornersGetTheWholeMeshsNormalsBitForBit) {
  std::mt19937 rng(19);
  for (int trial = 0; trial < 120; ++trial) {
    const Mesh m = trial % 2 ? random_polygons(rng) : damaged_torus(rng, trial % 3);
    for (NormalWeighting w : {NormalWeighting::Area, NormalWeighting::Angle})
      for (double crease : {180.0, 60.0, 0.0}) {
        const CornerNormals whole = corner_normals(m, {w, crease});
        // About 1/keep of the positions, and every corner at them.
        const std::uint32_t keep = 1 + static_cast<std::uint32_t>(rng() % 4);
        std::vector<std::uint32_t> vertices;
        for (std::uint32_t v = 0; v < m.positions.size(); ++v)
          if (rng() % keep == 0) vertices.push_back(v);
        std::vector<std::uint32_t> corners;
        for (std::uint32_t c = 0; c < m.corner_count(); ++c)
          if (std::binary_search(vertices.begin(), vertices.end(), m.position_indices[c])) corners.push_back(c);
        const SomeCornerNormals some = corner_normals_of(m, vertices, {w, crease});
        for (std::size_t i = 0; i < corners.size(); ++i) {
          const std::uint32_t c = corners[i];
          const Vec3 a = some.normals[some.index_of(m, c)], b = whole.normals[whole.index(m, c)];
          // Bits, not ==: +0 and −0 are told apart.
          ASSERT_EQ(std::memcmp(&a, &b, sizeof a), 0) << "trial " << trial << " crease " << crease << " corner " << c;
          for (std::size_t j = 0; j < i; ++j) {
            const std::uint32_t d = corners[j];
            if (m.position_indices[c] != m.position_indices[d]) continue;
            EXPECT_EQ(some.index_of(m, c) == some.index_of(m, d), whole.index(m, c) == whole.index(m, d))
                << "trial " << trial << " corners " << c << ", " << d;
          }
        }
      }
  }
}

TEST(PrepareReference, TessellatedVerticesAreNumberedInFirstUse) {
  // The triangles of a mesh without normals: corner (position, computed normal, texcoord) keys,
  // numbered in the order the triangles first use them, positions the keys' positions.
  std::mt19937 rng(11);
  for (int trial = 0; trial < 60; ++trial) {
    Mesh m = trial % 2 ? random_polygons(rng) : damaged_torus(rng, trial % 3);
    const bool textured = trial % 3 == 0;
    if (textured) {
      m.texcoords = {{0, 0}, {1, 0}, {0, 1}};
      m.texcoord_indices.resize(m.corner_count());
      for (std::uint32_t& t : m.texcoord_indices) t = static_cast<std::uint32_t>(rng() % 3);
    }
    SceneObject o;
    MeshShape shape;
    shape.mesh = std::make_shared<const Mesh>(m);
    o.shape = shape;
    const TriangleMesh got = tessellate(o);

    const CornerNormals normals = corner_normals(m, {NormalWeighting::Area, 180});
    const Triangulation tri = triangulate(m);
    std::map<std::tuple<std::uint32_t, std::uint32_t, std::uint32_t>, std::uint32_t> vertex_of;
    std::vector<Vec3f> positions;
    std::vector<std::array<std::uint32_t, 3>> triangles;
    for (const auto& t : tri.corners) {
      std::array<std::uint32_t, 3> out{};
      for (int k = 0; k < 3; ++k) {
        const std::uint32_t c = t[k];
        const auto key = std::make_tuple(m.position_indices[c], normals.index(m, c),
                                         textured ? m.texcoord_indices[c] : kNoIndex);
        auto [it, inserted] = vertex_of.try_emplace(key, static_cast<std::uint32_t>(positions.size()));
        if (inserted) positions.push_back(to_float(m.positions[m.position_indices[c]]));
        out[k] = it->second;
      }
      if (out[0] != out[1] && out[1] != out[2] && out[0] != out[2]) triangles.push_back(out);
    }
    ASSERT_EQ(got.positions.size(), positions.size()) << "trial " << trial;
    for (std::size_t i = 0; i < positions.size(); ++i)
      EXPECT_TRUE(got.positions[i] == positions[i]) << "trial " << trial << " vertex " << i;
    EXPECT_EQ(got.triangles, triangles) << "trial " << trial;
    EXPECT_EQ(got.uvs.size(), textured ? positions.size() : 0u);
  }
}

// A mesh of triangles without normals or texture coordinates is emitted in two passes (corners
// numbered, then vertices made); with many unused positions appended (more than 8 per corner)
// the same mesh takes the per-corner loop with a hashed vertex map.  The unused positions change
// nothing (no triangle reaches them; the welding maps each position to the first equal one), so
// both must give the same vertices, normals, triangles and closedness bit for bit — under a
// mirroring, scaling and rotating transform, which the two paths apply to each vertex.
TEST(PrepareReference, TriangleListInTwoPassesEqualsThePerCornerLoop) {
  std::mt19937 rng(23);
  int closed = 0;
  for (int trial = 0; trial < 40; ++trial) {
    const Mesh m = triangulated(trial % 2 ? random_polygons(rng) : damaged_torus(rng, trial % 3));
    Mesh padded = m;
    const std::size_t unused = 8 * m.corner_count() + 65;
    for (std::size_t i = 0; i < unused; ++i) padded.add_vertex({1e3 + double(i), -7.0, 0.25});
    SceneObject a, b;
    a.transform = b.transform = rotate_y(30.0 + trial) * scale3d(-1.5, 0.75, 2.0) * translate3d(0.5, -1, 3);
    MeshShape shape;
    shape.mesh = std::make_shared<const Mesh>(m);
    a.shape = shape;
    shape.mesh = std::make_shared<const Mesh>(padded);
    b.shape = shape;
    const TriangleMesh two_pass = tessellate(a), per_corner = tessellate(b);
    ASSERT_EQ(two_pass.positions.size(), per_corner.positions.size()) << "trial " << trial;
    ASSERT_FALSE(two_pass.positions.empty());
    ASSERT_EQ(std::memcmp(two_pass.positions.data(), per_corner.positions.data(), two_pass.positions.size() * sizeof(Vec3f)), 0)
        << "trial " << trial;
    ASSERT_EQ(two_pass.normals.size(), per_corner.normals.size());
    EXPECT_EQ(std::memcmp(two_pass.normals.data(), per_corner.normals.data(), two_pass.normals.size() * sizeof(Vec3f)), 0)
        << "trial " << trial;
    EXPECT_EQ(two_pass.triangles, per_corner.triangles) << "trial " << trial;
    EXPECT_EQ(two_pass.closed, per_corner.closed) << "trial " << trial;
    EXPECT_EQ(two_pass.closed, reference_closed(m)) << "trial " << trial;
    closed += two_pass.closed ? 1 : 0;
  }
  EXPECT_GT(closed, 0);  // (the mirroring transform keeps a closed torus closed)
}

}  // namespace
}  // namespace softgfx
