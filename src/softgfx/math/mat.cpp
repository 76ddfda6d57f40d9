// Determinant and inverse of Mat3/Mat4 by Gaussian elimination with partial pivoting.
#include <softgfx/math/mat.h>

#include <cmath>
#include <utility>

#include <softgfx/util/error.h>

namespace softgfx {
namespace {

template <std::size_t N>
double det_gauss(Mat<N> a) {
  double det = 1.0;
  for (std::size_t c = 0; c < N; ++c) {
    std::size_t p = c;
    for (std::size_t r = c + 1; r < N; ++r)
      if (std::fabs(a.m[r][c]) > std::fabs(a.m[p][c])) p = r;
    if (a.m[p][c] == 0.0) return 0.0;
    if (p != c) {
      std::swap(a.m[p], a.m[c]);
      det = -det;
    }
    det *= a.m[c][c];
    for (std::size_t r = c + 1; r < N; ++r) {
      double f = a.m[r][c] / a.m[c][c];
      for (std::size_t k = c; k < N; ++k) a.m[r][k] -= f * a.m[c][k];
    }
  }
  return det;
}

template <std::size_t N>
Mat<N> inverse_gauss_jordan(Mat<N> a) {
  // Scale of the matrix, so "singular" means relative to its own magnitude.
  double scale = 0;
  for (auto& row : a.m)
    for (double v : row) scale = std::fmax(scale, std::fabs(v));
  if (!(scale > 0) || !std::isfinite(scale)) fail("matrix is singular (it has no inverse)");
  Mat<N> inv = Mat<N>::identity();
  for (std::size_t c = 0; c < N; ++c) {
    std::size_t p = c;
    for (std::size_t r = c + 1; r < N; ++r)
      if (std::fabs(a.m[r][c]) > std::fabs(a.m[p][c])) p = r;
    if (std::fabs(a.m[p][c]) <= 1e-13 * scale) fail("matrix is singular (it has no inverse)");
    // Entry by entry, and only for two different rows: Emscripten 3.1.6's vectoriser miscompiles
    // the swap of whole std::array rows followed by the division below (the pivot row's first two
    // entries kept their old values, which scaled every ray-traced sphere in the playground).
    if (p != c)
      for (std::size_t k = 0; k < N; ++k) {
        std::swap(a.m[p][k], a.m[c][k]);
        std::swap(inv.m[p][k], inv.m[c][k]);
      }
    double d = a.m[c][c];
    for (std::size_t k = 0; k < N; ++k) {
      a.m[c][k] /= d;
      inv.m[c][k] /= d;
    }
    for (std::size_t r = 0; r < N; ++r) {
      if (r == c) continue;
      double f = a.m[r][c];
      if (f == 0.0) continue;
      for (std::size_t k = 0; k < N; ++k) {
        a.m[r][k] -= f * a.m[c][k];
        inv.m[r][k] -= f * inv.m[c][k];
      }
    }
  }
  return inv;
}

}  // namespace

double determinant(const Mat3& a) { return det_gauss(a); }
double determinant(const Mat4& a) { return det_gauss(a); }
Mat3 inverse(const Mat3& a) { return inverse_gauss_jordan(a); }
Mat4 inverse(const Mat4& a) { return inverse_gauss_jordan(a); }

Vec3 apply_normal(const Mat4& it, Vec3 n) {
  return {it.m[0][0] * n.x + it.m[0][1] * n.y + it.m[0][2] * n.z,
          it.m[1][0] * n.x + it.m[1][1] * n.y + it.m[1][2] * n.z,
          it.m[2][0] * n.x + it.m[2][1] * n.y + it.m[2][2] * n.z};
}

}  // namespace softgfx
