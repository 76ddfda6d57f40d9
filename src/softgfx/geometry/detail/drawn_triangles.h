// The renderer's count of a mesh's triangles, learnt while its faces stream past: the tessellation
// (scene/tessellate.h) draws no triangle two of whose corners are one vertex — the same position,
// and the same texture coordinate where every corner has one, and the same file normal where every
// corner has one — so its count is Σ max(n_f − 2, 0) less those.
// Invariant: drawn(triangles, uvs, own_normals) is tessellated_triangle_count of the whole mesh,
// for whichever way the file turns out to hold texture coordinates and normals (the four are kept
// apart, since that is known only at the end of the pass).
#pragma once

#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <span>

namespace softgfx::share_detail {

// Of a face's max(n − 2, 0) triangles, those drawn, given whether the whole file has texture
// coordinates (`uvs`) and normals (`own`) at every corner; SIZE_MAX for a polygon of more than
// three corners that repeats a position (which of its triangles are drawn depends on the ear
// clipping of its positions, triangulate: only the whole mesh can count it).
inline std::size_t drawn_face_triangles(std::span<const std::uint32_t> p, std::span<const std::uint32_t> t,
                                        std::span<const std::uint32_t> n, bool uvs, bool own) {
  if (p.size() < 3) return 0;
  bool repeats = false;
  for (std::size_t a = 0; a < p.size() && !repeats; ++a)
    for (std::size_t b = a + 1; b < p.size() && !repeats; ++b) repeats = p[a] == p[b];
  if (!repeats) return p.size() - 2;
  if (p.size() > 3) return SIZE_MAX;
  // A triangle with two corners at one position: not drawn where those corners are one vertex.
  auto same = [&](std::size_t a, std::size_t b) {
    return p[a] == p[b] && (!uvs || t.size() != 3 || t[a] == t[b]) && (!own || n.size() != 3 || n[a] == n[b]);
  };
  return same(0, 1) || same(1, 2) || same(0, 2) ? 0 : 1;
}

class DrawnTriangleCount {
 public:
  // A face with corners at positions `p`, texture coordinates `t` and normals `n` (the file's
  // indices; t and n empty or one per corner).  Returns false for a polygon of more than three
  // corners that repeats a position (drawn_face_triangles).
  bool add_face(std::span<const std::uint32_t> p, std::span<const std::uint32_t> t,
                std::span<const std::uint32_t> n) {
    for (int uvs = 0; uvs < 2; ++uvs)
      for (int own = 0; own < 2; ++own) {
        const std::size_t d = drawn_face_triangles(p, t, n, uvs != 0, own != 0);
        if (d == SIZE_MAX) return false;
        dropped_[uvs][own] += (p.size() >= 3 ? p.size() - 2 : 0) - d;
      }
    return true;
  }
  // Of `triangles` (Σ max(n_f − 2, 0)), those drawn.
  std::size_t drawn(std::size_t triangles, bool uvs, bool own_normals) const {
    return triangles - dropped_[uvs ? 1 : 0][own_normals ? 1 : 0];
  }

 private:
  std::size_t dropped_[2][2] = {};  // [every corner has a texture coordinate][… a file normal]
};

}  // namespace softgfx::share_detail
