#include <softgfx/trace/primary_rays.h>

#include <algorithm>
#include <bit>
#include <cmath>

#if defined(__AVX2__)
#include <immintrin.h>
#endif

namespace softgfx::trace {
namespace {

// 2^-40: the error bounds below are ~2^-46 of the magnitudes involved (a handful of double
// roundings, 2^-53 each, in either computation); 2^-40 leaves a factor of 64 in hand, and costs
// only the rays whose floats lie within 2^-40 relative of a rounding boundary (one in ~10^4 per
// float).
constexpr double kBound = 0x1p-40;

// Whether every double within e of v rounds to the float that v rounds to.
bool same_float(double v, double e) { return static_cast<float>(v - e) == static_cast<float>(v + e); }

double abs_sum(Vec3 v) { return std::fabs(v.x) + std::fabs(v.y) + std::fabs(v.z); }

}  // namespace

PrimaryRays::PrimaryRays(const Camera& camera, int width, int height)
    : camera_(camera),
      width_(width),
      height_(height),
      perspective_(camera.kind() == CameraProjection::Perspective),
      basis_(camera.ray_basis(width, height)),
      eye_(camera.pose().eye),
      z_axis_(camera.frame().z_v),
      near_(camera.near()),
      far_(camera.far()) {
  const ViewWindow& w = camera.window();
  const double sx = std::fabs(w.width() / width), sy = std::fabs(w.height() / height);
  const double window = std::fabs(w.xmin) + std::fabs(w.xmax) + std::fabs(w.ymin) + std::fabs(w.ymax);
  if (perspective_) {
    // Both computations give u = V⁻¹·(x_w, y_w, d) within a few roundings of the sum of the
    // magnitudes |x_w| + |y_w| + d; |u| ≥ d (its view-space z is d), and normalising moves a
    // component by at most 2|δu|/|u| plus its own roundings (≤ 2^-50).
    const double d = camera.d();
    e0_ = kBound * ((window + d) / d + 1);
    ex_ = kBound * sx / d;
    ey_ = kBound * sy / d;
  } else {
    // The origin V⁻¹·(x_w + kx·t, y_w + ky·t, near) + C: the magnitudes of every term; the
    // direction is ray_through's own (the same call, so the same double).
    const Vec3 k = camera.direction();
    const double t = camera.near() - camera.d();
    e0_ = kBound * (abs_sum(eye_) + window + std::fabs(k.x / k.z * t) + std::fabs(k.y / k.z * t) + std::fabs(near_));
    ex_ = kBound * sx;
    ey_ = kBound * sy;
    parallel_direction_ = camera.ray_through(0.5 * width, 0.5 * height, width, height).direction;
  }
}

Ray PrimaryRays::clip(Vec3 origin, Vec3 direction) const {
  Ray ray{to_float(origin), to_float(direction), 0.0f, kInfinity};
  const double z0 = dot(origin - eye_, z_axis_), dz = dot(direction, z_axis_);
  if (dz > 0) {
    ray.tmin = static_cast<float>(std::max(0.0, (near_ - z0) / dz));
    ray.tmax = static_cast<float>((far_ - z0) / dz);
  } else {
    ray.tmax = -1.0f;  // never: a primary ray always runs along +z_v
  }
  return ray;
}

Ray PrimaryRays::reference(double x, double y) const {
  const softgfx::Ray r = camera_.ray_through(x, y, width_, height_);
  return clip(r.origin, r.direction);
}

bool PrimaryRays::incremental(double x, double y, Ray& out) const {
  const RasterRayBasis& b = basis_;
  const double e = e0_ + std::fabs(x) * ex_ + std::fabs(y) * ey_;
  if (perspective_) {
    // The unit direction from the basis, then t at the near and far planes (z0 = 0: the origin
    // is the eye in both computations).
    // dz = n·z_v = (u·z_v)/|u|; 1/|u| and 1/dz = |u|/(u·z_v) from one division r = 1/(|u|·u·z_v):
    // 1/|u| = (u·z_v)·r and 1/dz = |u|²·r, each a few roundings from the quotient.
    const Vec3 u = b.direction + b.direction_dx * x + b.direction_dy * y;
    const double uu = dot(u, u), l = std::sqrt(uu);
    const double uz = dot(u, z_axis_);
    const double r = 1.0 / (l * uz);
    const Vec3 n = u * (uz * r);
    out.org = to_float(eye_);
    out.dir = to_float(n);
    if (!(uz > 4 * e * l)) return false;  // dz ≤ 4e (never for a camera's rays: dz ≥ d/|u|)
    const double inv_dz = uu * r;
    const double t0 = near_ * inv_dz, t1 = far_ * inv_dz;
    // t = near/dz: relative error |δdz|/dz (|δdz| ≤ √3·e + the dots' roundings) plus roundings
    const double rel = (4 * e + 0x1p-44) * inv_dz;
    out.tmin = static_cast<float>(std::max(0.0, t0));
    out.tmax = static_cast<float>(t1);
    // (near > 0 for a perspective camera, so max(0, t0) = t0)
    return same_float(n.x, e) && same_float(n.y, e) && same_float(n.z, e) && same_float(t0, t0 * rel) &&
           same_float(t1, t1 * rel);
  }
  // Parallel: the origin from the basis, the direction (and so dz) exactly ray_through's.
  const Vec3 o = b.origin + b.origin_dx * x + b.origin_dy * y;
  const Vec3 n = parallel_direction_;
  const double z0 = dot(o - eye_, z_axis_), dz = dot(n, z_axis_);
  out.org = to_float(o);
  out.dir = to_float(n);
  if (!(dz > 0)) return false;
  const double t0 = (near_ - z0) / dz, t1 = (far_ - z0) / dz;
  // z0 is off by at most √3·e plus the roundings of o − C and the dot; then one division
  const double et = (4 * e + 0x1p-44 * (abs_sum(o) + abs_sum(eye_) + std::fabs(near_) + std::fabs(far_))) / dz;
  out.tmin = static_cast<float>(std::max(0.0, t0));
  out.tmax = static_cast<float>(t1);
  const double e0 = et + 0x1p-44 * std::fabs(t0), e1 = et + 0x1p-44 * std::fabs(t1);
  return same_float(o.x, e) && same_float(o.y, e) && same_float(o.z, e) &&
         static_cast<float>(std::max(0.0, t0 - e0)) == static_cast<float>(std::max(0.0, t0 + e0)) &&
         same_float(t1, e1);
}

Ray PrimaryRays::at(double x, double y) const {
  Ray r;
  return incremental(x, y, r) ? r : reference(x, y);
}

void PrimaryRays::row(int j, int x0, int count, Ray* out) const { make_rows(j, 1, x0, count, out, false); }

void PrimaryRays::packets(int j0, int rows, int x0, int count, Ray* out) const { make_rows(j0, rows, x0, count, out, true); }

void PrimaryRays::make_rows(int j0, int rows, int x0, int count, Ray* out, bool packets) const {
  // Ray k of row r goes to out[place(k, r)]: in a row of its own, k; in packets, its 4 × 2 block's
  // place (r % 2)·cols + k % 4 (cols: the block's width, 4 but in a last narrower block) after
  // the blocks before it, and the row pair's 2·count rays after the pairs before it.
  auto place = [packets, count](int k, int r) {
    if (!packets) return r * count + k;
    const int first = k & ~3, cols = std::min(4, count - first);
    return (r >> 1) * 2 * count + 2 * first + (r & 1) * cols + (k & 3);
  };
#if defined(__AVX2__)
  if (perspective_) {
    // Four pixels at a time, the same formulas as incremental() in each lane.
    const RasterRayBasis& b = basis_;
    const __m256d sx = _mm256_set1_pd(b.direction_dx.x), sy = _mm256_set1_pd(b.direction_dx.y),
                  sz = _mm256_set1_pd(b.direction_dx.z);
    const __m256d zx = _mm256_set1_pd(z_axis_.x), zy = _mm256_set1_pd(z_axis_.y), zz = _mm256_set1_pd(z_axis_.z);
    const __m256d ex = _mm256_set1_pd(ex_);
    const __m256d one = _mm256_set1_pd(1.0), four = _mm256_set1_pd(4.0), tiny = _mm256_set1_pd(0x1p-44);
    const __m256d near = _mm256_set1_pd(near_), far = _mm256_set1_pd(far_), zero = _mm256_setzero_pd();
    // The rays' constant first three floats (the eye) in both 128-bit halves' first lanes
    const Vec3f org = to_float(eye_);
    const __m128 ox = _mm_set1_ps(org.x), oy = _mm_set1_ps(org.y), oz = _mm_set1_ps(org.z);
    auto same = [](__m256d v, __m256d e) {  // same_float, four lanes
      return _mm_castps_si128(_mm_cmpeq_ps(_mm256_cvtpd_ps(_mm256_sub_pd(v, e)), _mm256_cvtpd_ps(_mm256_add_pd(v, e))));
    };
    for (int r = 0; r < rows; ++r) {
      const double y = j0 + r + 0.5;
      const __m256d rx = _mm256_set1_pd(b.direction.x + b.direction_dy.x * y);
      const __m256d ry = _mm256_set1_pd(b.direction.y + b.direction_dy.y * y);
      const __m256d rz = _mm256_set1_pd(b.direction.z + b.direction_dy.z * y);
      const __m256d e_row = _mm256_set1_pd(e0_ + std::fabs(y) * ey_);
      int k = 0;
      // Blocks of up to 64 rays: first every ray from the basis (no calls in this loop, so its
      // constants stay in registers and the square roots and divisions of successive steps overlap),
      // then the reference's ray where the check failed.
      while (k + 4 <= count) {
        const int k0 = k;
        std::uint64_t bad = 0;
        for (; k + 4 <= count && k - k0 < 64; k += 4) {
          const double x = x0 + k + 0.5;
          const __m256d xs = _mm256_add_pd(_mm256_set1_pd(x), _mm256_setr_pd(0, 1, 2, 3));
          const __m256d ux = _mm256_fmadd_pd(sx, xs, rx), uy = _mm256_fmadd_pd(sy, xs, ry), uz = _mm256_fmadd_pd(sz, xs, rz);
          const __m256d uu = _mm256_fmadd_pd(uz, uz, _mm256_fmadd_pd(uy, uy, _mm256_mul_pd(ux, ux)));
          const __m256d l = _mm256_sqrt_pd(uu);
          const __m256d uz_v = _mm256_fmadd_pd(uz, zz, _mm256_fmadd_pd(uy, zy, _mm256_mul_pd(ux, zx)));
          const __m256d rcp = _mm256_div_pd(one, _mm256_mul_pd(l, uz_v));  // r of incremental()
          const __m256d inv = _mm256_mul_pd(uz_v, rcp), inv_dz = _mm256_mul_pd(uu, rcp);
          const __m256d nx = _mm256_mul_pd(ux, inv), ny = _mm256_mul_pd(uy, inv), nz = _mm256_mul_pd(uz, inv);
          const __m256d t0 = _mm256_mul_pd(near, inv_dz), t1 = _mm256_mul_pd(far, inv_dz);
          const __m256d e = _mm256_fmadd_pd(xs, ex, e_row);
          const __m256d rel = _mm256_mul_pd(_mm256_fmadd_pd(four, e, tiny), inv_dz);
          __m128i ok = _mm_and_si128(same(nx, e), _mm_and_si128(same(ny, e), same(nz, e)));
          ok = _mm_and_si128(ok, _mm_and_si128(same(t0, _mm256_mul_pd(t0, rel)), same(t1, _mm256_mul_pd(t1, rel))));
          ok = _mm_and_si128(ok, _mm_castps_si128(_mm256_cvtpd_ps(_mm256_cmp_pd(uz_v, _mm256_mul_pd(_mm256_mul_pd(four, e), l), _CMP_GT_OQ))));
          // The four rays' eight floats (org, dir, tmin, tmax): columns [o.x | d.y], [o.y | d.z],
          // [o.z | tmin], [d.x | tmax] transposed 4 × 4 in each 128-bit half, one ray per row
          const __m256 c0 = _mm256_insertf128_ps(_mm256_castps128_ps256(ox), _mm256_cvtpd_ps(ny), 1);
          const __m256 c1 = _mm256_insertf128_ps(_mm256_castps128_ps256(oy), _mm256_cvtpd_ps(nz), 1);
          const __m256 c2 = _mm256_insertf128_ps(_mm256_castps128_ps256(oz), _mm256_cvtpd_ps(_mm256_max_pd(zero, t0)), 1);
          const __m256 c3 = _mm256_insertf128_ps(_mm256_castps128_ps256(_mm256_cvtpd_ps(nx)), _mm256_cvtpd_ps(t1), 1);
          const __m256 u0 = _mm256_unpacklo_ps(c0, c1), u1 = _mm256_unpackhi_ps(c0, c1);
          const __m256 u2 = _mm256_unpacklo_ps(c2, c3), u3 = _mm256_unpackhi_ps(c2, c3);
          static_assert(sizeof(Ray) == 8 * sizeof(float));
          float* o = &out[place(k, r)].org.x;
          _mm256_storeu_ps(o, _mm256_shuffle_ps(u0, u2, _MM_SHUFFLE(1, 0, 1, 0)));
          _mm256_storeu_ps(o + 8, _mm256_shuffle_ps(u0, u2, _MM_SHUFFLE(3, 2, 3, 2)));
          _mm256_storeu_ps(o + 16, _mm256_shuffle_ps(u1, u3, _MM_SHUFFLE(1, 0, 1, 0)));
          _mm256_storeu_ps(o + 24, _mm256_shuffle_ps(u1, u3, _MM_SHUFFLE(3, 2, 3, 2)));
          const int mask = _mm_movemask_ps(_mm_castsi128_ps(ok));
          bad |= std::uint64_t(~mask & 0xf) << (k - k0);
        }
        for (; bad != 0; bad &= bad - 1) {
          const int n = k0 + std::countr_zero(bad);
          out[place(n, r)] = reference(x0 + n + 0.5, y);
        }
      }
      for (; k < count; ++k) out[place(k, r)] = at(x0 + k + 0.5, y);
    }
    return;
  }
#endif
  for (int r = 0; r < rows; ++r)
    for (int k = 0; k < count; ++k) out[place(k, r)] = at(x0 + k + 0.5, j0 + r + 0.5);
}

PrimaryRays::TileCone PrimaryRays::tile_cone(int x0, int x1, int y0, int y1) const {
  // Every ray of the tile runs from the eye along u(x, y) = D + Dx·x + Dy·y (normalised, a
  // positive factor) with (x, y) in the rectangle of its corner pixel centres, and u is affine in
  // (x, y): each direction is a positive combination of the four corner directions, so every ray
  // lies in their cone, a convex one (its section by the window plane is the parallelogram of the
  // corners).  Its side planes through the eye have the normals c_e × c_{e+1}, turned toward the
  // other two corners.
  TileCone cone;
  cone.eye = eye_;
  if (!perspective_ || x0 >= x1 || y0 >= y1) return cone;
  const RasterRayBasis& b = basis_;
  auto u = [&b](double x, double y) { return b.direction + b.direction_dx * x + b.direction_dy * y; };
  const double xa = x0 + 0.5, xb = x1 - 0.5, ya = y0 + 0.5, yb = y1 - 0.5;
  const Vec3 c[4] = {u(xa, ya), u(xb, ya), u(xb, yb), u(xa, yb)};
  for (int e = 0; e < 4; ++e) {
    Vec3 m = cross(c[e], c[(e + 1) % 4]);
    const double ml = length(m);
    if (!(ml > 0) || !std::isfinite(ml)) continue;  // a tile one pixel wide or high: that side is no plane
    m = m / ml;
    if (dot(m, c[(e + 2) % 4]) + dot(m, c[(e + 3) % 4]) < 0) m = -m;
    cone.normal[cone.planes++] = m;
  }
  return cone;
}

bool PrimaryRays::TileCone::misses(const Aabb& box) const {
  // A box whose eight corners all lie beyond the margin outside one side plane meets no ray of
  // the cone: a ray's float origin and direction are within 2^-23 relative of the exact ones, so
  // a point at distance t along it is off by at most 2^-23·(|eye| + t), far inside the margin.
  if (planes == 0 || box.empty()) return false;
  const Vec3 lo = to_double(box.lo) - eye, hi = to_double(box.hi) - eye;
  Vec3 p[8];
  double reach = 0;
  for (int k = 0; k < 8; ++k) {
    p[k] = {k & 1 ? hi.x : lo.x, k & 2 ? hi.y : lo.y, k & 4 ? hi.z : lo.z};
    reach = std::max(reach, length(p[k]));
  }
  const double margin = 1e-5 * (reach + length(eye));
  if (!std::isfinite(margin)) return false;
  for (int e = 0; e < planes; ++e) {
    bool outside = true;
    for (int k = 0; k < 8 && outside; ++k) outside = dot(normal[e], p[k]) < -margin;
    if (outside) return true;
  }
  return false;
}

double PrimaryRays::view_depth(const Ray& ray, float t) const {
  return dot(to_double(ray.org) - eye_, z_axis_) + double(t) * dot(to_double(ray.dir), z_axis_);
}

}  // namespace softgfx::trace
