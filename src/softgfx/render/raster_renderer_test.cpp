#include <softgfx/render/raster_renderer.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <optional>

#include <gtest/gtest.h>

#include <softgfx/math/angle.h>
#include <softgfx/math/camera.h>
#include <softgfx/raster/detail/rasterize.h>
#include <softgfx/raster/geometry_stage.h>
#include <softgfx/raster/rasterizer.h>
#include <softgfx/scene/scene.h>
#include <softgfx/scene/tessellate.h>
#include <softgfx/shading/reflection.h>
#include <softgfx/util/error.h>
#include <softgfx/util/parallel.h>

namespace softgfx {
namespace {

// ---- Scenes built in code ----------------------------------------------------------------------

Scene make_scene(int w, int h, Vec3 eye, Vec3 target, double near = 0.1, double far = 50) {
  Scene s;
  s.camera.eye = eye;
  s.camera.target = target;
  s.camera.fov_y_deg = 45;
  s.camera.near = near;
  s.camera.far = far;
  s.image.width = w;
  s.image.height = h;
  return s;
}

std::uint32_t add_material(Scene& s, Color color, double ka, double kd, double ks = 0, double shininess = 32) {
  Material m;
  m.name = "m" + std::to_string(s.materials.size());
  m.color = color;
  m.ka = ka;
  m.kd = kd;
  m.ks = ks;
  m.shininess = shininess;
  s.materials.push_back(m);
  return static_cast<std::uint32_t>(s.materials.size() - 1);
}

void add_object(Scene& s, Shape shape, std::uint32_t material, int tessellation = 0) {
  SceneObject o;
  o.shape = std::move(shape);
  o.material = material;
  o.tessellation = tessellation;
  o.name = "objects[" + std::to_string(s.objects.size()) + "]";
  s.objects.push_back(std::move(o));
}

Camera camera_of(const Scene& s) { return camera_for(s, s.image.width, s.image.height); }

RasterOptions options(ShadingMode mode, bool shadows = false, int threads = 2) {
  RasterOptions o;
  o.shading = mode;
  o.shadows = shadows;
  o.threads = threads;
  o.keep_depth = true;
  return o;
}

std::size_t at(const RasterFrame& f, int i, int j) { return static_cast<std::size_t>(j) * f.width() + i; }

// ---- Analytic references -----------------------------------------------------------------------

// The ray o + t·d meets the parallelogram corner + s·e1 + u·e2 at (s, u), t > 0.
std::optional<Vec3> hit_parallelogram(const Ray& r, Vec3 corner, Vec3 e1, Vec3 e2) {
  const Vec3 n = cross(e1, e2);
  const double dn = dot(r.direction, n);
  if (std::fabs(dn) < 1e-12) return std::nullopt;
  const double t = dot(corner - r.origin, n) / dn;
  if (t <= 0) return std::nullopt;
  const Vec3 q = r.at(t) - corner;
  // Solve q = s·e1 + u·e2 in the plane (least squares with the Gram matrix).
  const double a = dot(e1, e1), b = dot(e1, e2), c = dot(e2, e2), p1 = dot(q, e1), p2 = dot(q, e2);
  const double det = a * c - b * b;
  return Vec3{(c * p1 - b * p2) / det, (a * p2 - b * p1) / det, t};
}

// Möller–Trumbore: the hit's distance and barycentric weights (λ0, λ1, λ2) of the triangle.
std::optional<std::pair<double, Vec3>> hit_triangle(const Ray& r, Vec3 a, Vec3 b, Vec3 c) {
  const Vec3 e1 = b - a, e2 = c - a;
  const Vec3 p = cross(r.direction, e2);
  const double det = dot(e1, p);
  if (std::fabs(det) < 1e-14) return std::nullopt;
  const Vec3 s = r.origin - a;
  const double u = dot(s, p) / det;
  const Vec3 q = cross(s, e1);
  const double v = dot(r.direction, q) / det;
  const double t = dot(e2, q) / det;
  if (u < 0 || v < 0 || u + v > 1 || t <= 0) return std::nullopt;
  return std::pair{t, Vec3{1 - u - v, u, v}};
}

// The view depth z_v of a world point.
double view_z(const Camera& cam, Vec3 p) { return apply_affine(cam.view(), p).z; }

// ---- The fill rule on a closed mesh --------------------------------------------------------------

TEST(RasterRenderer, ClosedSphereCoversItsSilhouetteExactlyOnce) {
  constexpr int W = 160, H = 160;
  Scene s = make_scene(W, H, {0, 0, 5}, {0, 0, 0});
  add_object(s, SphereShape{{0, 0, 0}, 1}, add_material(s, {1, 1, 1}, 1, 1), 48);
  const TriangleMesh mesh = tessellate(s.objects[0], {48, 16});
  ASSERT_TRUE(mesh.closed);
  const Camera cam = camera_of(s);
  const ViewTransform view = view_transform(cam, W, H);
  const GeometryMesh gm{mesh.positions, mesh.triangles, true};
  ThreadPool pool(2);
  ScreenPolygonList list;
  run_geometry_stage({&gm, 1}, view, {}, {}, pool, list);
  // Every front triangle drawn without a depth test, counting the writes per pixel.
  std::vector<int> counts(W * H, 0);
  const ScreenRect viewport{0, 0, W, H};
  for (const auto& part : list.parts)
    for (const auto& poly : part.polygons) {
      ASSERT_EQ(poly.count, 3);
      for_each_fan_triangle(list, part, poly, viewport, [&](const RasterTriangle& t, const std::uint32_t*) {
        rasterize(t, viewport, [&](int x, int y, unsigned mask, simd::F8) {
          for (int i = 0; i < 8; ++i)
            if (mask & (1u << i)) ++counts[static_cast<std::size_t>(y * W + x + i)];
        });
      });
    }
  // The silhouette of a unit sphere seen from distance 5 on the axis: a circle of angular radius
  // asin(1/5), i.e. tan = 1/√24, on a screen whose half-height is tan(22.5°).
  const double radius_px = (1 / std::sqrt(24.0)) / std::tan(radians(22.5)) * (H / 2.0);
  int inside = 0;
  for (int j = 0; j < H; ++j)
    for (int i = 0; i < W; ++i) {
      const double r = std::hypot(i + 0.5 - W / 2.0, j + 0.5 - H / 2.0);
      const int c = counts[static_cast<std::size_t>(j * W + i)];
      ASSERT_LE(c, 1) << "pixel " << i << "," << j;
      if (r < radius_px - 1.5) {
        ASSERT_EQ(c, 1) << "pixel " << i << "," << j << " inside the silhouette";
        ++inside;
      }
      if (r > radius_px + 0.5) {
        ASSERT_EQ(c, 0) << "pixel " << i << "," << j << " outside the silhouette";
      }
    }
  EXPECT_GT(inside, 3000);
}

// ---- Perspective-correct interpolation, depth, textures on a slanted quad -----------------------

struct SlantedQuad {
  Vec3 corner{-1.5, -1, 0.5}, e1{3, 0, -4}, e2{0, 2, 0};
};

// A texture whose red is u and green is v at every point between the texel centres (bilinear
// filtering reproduces a linear ramp exactly).
Image ramp_texture(int n) {
  Image img(n, n);
  for (int j = 0; j < n; ++j)
    for (int i = 0; i < n; ++i) img.at(i, j) = Rgba{(i + 0.5f) / n, 1 - (j + 0.5f) / n, 0, 1};
  return img;
}

Scene textured_quad_scene(Image texture, TextureWrap wrap) {
  Scene s = make_scene(200, 150, {0.3, 0.2, 4}, {0, 0, -1});
  s.ambient = {1, 1, 1};
  const std::uint32_t m = add_material(s, {1, 1, 1}, 1, 0);  // I = ka·I_a·O_d·texel = texel
  s.materials[m].texture = 0;
  s.materials[m].wrap = wrap;
  s.textures.push_back({"texture", std::move(texture)});
  const SlantedQuad q;
  add_object(s, QuadShape{q.corner, q.e1, q.e2}, m);
  return s;
}

TEST(RasterRenderer, PerspectiveCorrectAttributesAndDepthOnASlantedQuad) {
  const Scene s = textured_quad_scene(ramp_texture(64), TextureWrap::Clamp);
  const Camera cam = camera_of(s);
  const SlantedQuad q;
  for (ShadingMode mode : {ShadingMode::Flat, ShadingMode::Gouraud, ShadingMode::Phong}) {
    const RasterFrame f = render_raster(s, options(mode));
    int checked = 0;
    for (int j = 0; j < f.height(); ++j)
      for (int i = 0; i < f.width(); ++i) {
        const auto h = hit_parallelogram(cam.primary_ray(i, j, f.width(), f.height()), q.corner, q.e1, q.e2);
        const bool inside = h && h->x > 0.01 && h->x < 0.99 && h->y > 0.01 && h->y < 0.99;
        const float z = f.depth[at(f, i, j)];
        if (!h || h->x < -0.01 || h->x > 1.01 || h->y < -0.01 || h->y > 1.01) {
          EXPECT_TRUE(std::isinf(z)) << "pixel " << i << "," << j << " off the quad";
          continue;
        }
        if (!inside) continue;
        ASSERT_TRUE(std::isfinite(z)) << "pixel " << i << "," << j;
        // Depth: the view z_v of the point the pixel's ray meets.
        const double zv = view_z(cam, cam.primary_ray(i, j, f.width(), f.height()).at(h->z));
        EXPECT_NEAR(z, zv, 1e-4 * zv) << "pixel " << i << "," << j << " " << to_string(mode);
        // Attributes: (u, v) of that point.
        const Rgba& c = f.color.at(i, j);
        EXPECT_NEAR(c.r, h->x, 2e-3) << "u at pixel " << i << "," << j << " " << to_string(mode);
        EXPECT_NEAR(c.g, h->y, 2e-3) << "v at pixel " << i << "," << j << " " << to_string(mode);
        ++checked;
      }
    EXPECT_GT(checked, 5000) << to_string(mode);
  }
}

TEST(RasterRenderer, CheckerboardMatchesTheAnalyticMapping) {
  // 8 × 8 checks of 8 × 8 texels over the quad's (u, v) ∈ [0, 1]².
  Image checks(64, 64);
  for (int j = 0; j < 64; ++j)
    for (int i = 0; i < 64; ++i) {
      const float v = ((i / 8) + (j / 8)) % 2 ? 1.0f : 0.0f;
      checks.at(i, j) = Rgba{v, v, v, 1};
    }
  const Scene s = textured_quad_scene(checks, TextureWrap::Repeat);
  const Camera cam = camera_of(s);
  const SlantedQuad q;
  const RasterFrame f = render_raster(s, options(ShadingMode::Gouraud));
  int checked = 0;
  for (int j = 0; j < f.height(); ++j)
    for (int i = 0; i < f.width(); ++i) {
      const auto h = hit_parallelogram(cam.primary_ray(i, j, f.width(), f.height()), q.corner, q.e1, q.e2);
      if (!h || h->x < 0.02 || h->x > 0.98 || h->y < 0.02 || h->y > 0.98) continue;
      // Texel coordinates (row 0 at the top, v up); skip within 1.5 texels of a check boundary,
      // where bilinear filtering blends the two colours.
      const double tx = h->x * 64, ty = (1 - h->y) * 64;
      const double dx = std::fabs(tx - 8 * std::round(tx / 8)), dy = std::fabs(ty - 8 * std::round(ty / 8));
      if (dx < 1.5 || dy < 1.5) continue;
      const int ci = static_cast<int>(tx) / 8, cj = static_cast<int>(ty) / 8;
      const float expected = (ci + cj) % 2 ? 1.0f : 0.0f;
      EXPECT_NEAR(f.color.at(i, j).r, expected, 1e-5) << "pixel " << i << "," << j << " check " << ci << "," << cj;
      ++checked;
    }
  EXPECT_GT(checked, 3000);
}

// ---- Flat, Gouraud, Phong on a sphere against the formulas ---------------------------------------

Scene lit_sphere_scene(int segments, double ka, double kd, double ks, double shininess) {
  Scene s = make_scene(180, 180, {0.4, 0.3, 4}, {0, 0, 0});
  s.ambient = {0.1, 0.1, 0.1};
  Light l;
  l.type = LightType::Point;
  l.position = {3, 4, 5};
  s.lights.push_back(l);
  add_object(s, SphereShape{{0, 0, 0}, 1}, add_material(s, {0.8, 0.5, 0.3}, ka, kd, ks, shininess), segments);
  return s;
}

TEST(RasterRenderer, FlatGouraudAndPhongEvaluateTheModelWhereTheNotesSay) {
  const Scene s = lit_sphere_scene(20, 1, 0.7, 0.5, 20);
  const Camera cam = camera_of(s);
  const TriangleMesh mesh = tessellate(s.objects[0], {20, 16});
  const Material& mat = s.materials[0];
  const Vec3 eye = s.camera.eye;
  auto vec = [](Vec3f v) { return to_double(v); };
  for (ShadingMode mode : {ShadingMode::Flat, ShadingMode::Gouraud, ShadingMode::Phong}) {
    const RasterFrame f = render_raster(s, options(mode));
    int checked = 0;
    for (int j = 0; j < f.height(); j += 3)
      for (int i = 0; i < f.width(); i += 3) {
        const Ray ray = cam.primary_ray(i, j, f.width(), f.height());
        // The nearest triangle of the tessellated sphere on the pixel's ray.
        double best = std::numeric_limits<double>::infinity();
        Vec3 lambda;
        std::size_t tri = 0;
        for (std::size_t t = 0; t < mesh.triangles.size(); ++t) {
          const auto& c = mesh.triangles[t];
          const auto h = hit_triangle(ray, vec(mesh.positions[c[0]]), vec(mesh.positions[c[1]]), vec(mesh.positions[c[2]]));
          if (h && h->first < best) best = h->first, lambda = h->second, tri = t;
        }
        if (!std::isfinite(best)) continue;
        // Away from the triangle's edges (which triangle owns an edge pixel is the fill rule's business).
        if (std::min({lambda.x, lambda.y, lambda.z}) < 0.03) continue;
        const auto& c = mesh.triangles[tri];
        const Vec3 p[3] = {vec(mesh.positions[c[0]]), vec(mesh.positions[c[1]]), vec(mesh.positions[c[2]])};
        const Vec3 n[3] = {vec(mesh.normals[c[0]]), vec(mesh.normals[c[1]]), vec(mesh.normals[c[2]])};
        const double w[3] = {lambda.x, lambda.y, lambda.z};
        Color expected;
        if (mode == ShadingMode::Flat) {
          const Vec3 centroid = (p[0] + p[1] + p[2]) / 3.0;
          const Vec3 fn = normalize(cross(p[1] - p[0], p[2] - p[0]));
          expected = shade(s, mat, mat.color, centroid, fn, normalize(eye - centroid));
        } else if (mode == ShadingMode::Gouraud) {
          for (int k = 0; k < 3; ++k) expected += shade(s, mat, mat.color, p[k], n[k], normalize(eye - p[k])) * w[k];
        } else {
          const Vec3 hit = ray.at(best);
          const Vec3 nn = normalize(n[0] * w[0] + n[1] * w[1] + n[2] * w[2]);
          expected = shade(s, mat, mat.color, hit, nn, normalize(eye - hit));
        }
        const Rgba& got = f.color.at(i, j);
        EXPECT_NEAR(got.r, expected.r, 2e-3) << to_string(mode) << " pixel " << i << "," << j;
        EXPECT_NEAR(got.g, expected.g, 2e-3) << to_string(mode) << " pixel " << i << "," << j;
        EXPECT_NEAR(got.b, expected.b, 2e-3) << to_string(mode) << " pixel " << i << "," << j;
        ++checked;
      }
    EXPECT_GT(checked, 500) << to_string(mode);
  }
}

TEST(RasterRenderer, PhongHighlightPeaksWhereTheFormulaPutsIt) {
  // Specular only: I = (r·v)^n, largest where the mirror direction of the light meets the eye.
  const Scene s = lit_sphere_scene(128, 0, 0, 1, 60);
  const Camera cam = camera_of(s);
  const RasterFrame f = render_raster(s, options(ShadingMode::Phong));
  int bi = 0, bj = 0;
  float best = -1;
  for (int j = 0; j < f.height(); ++j)
    for (int i = 0; i < f.width(); ++i)
      if (f.color.at(i, j).r > best) best = f.color.at(i, j).r, bi = i, bj = j;
  // The analytic maximum over the true sphere by a dense search of the visible hemisphere.
  const Vec3 light = s.lights[0].position, eye = s.camera.eye;
  double best_value = -1;
  Vec3 peak;
  for (int a = 0; a <= 600; ++a)
    for (int b = 0; b < 1200; ++b) {
      const double theta = std::numbers::pi * a / 600, phi = 2 * std::numbers::pi * b / 1200;
      const Vec3 n{std::sin(theta) * std::cos(phi), std::cos(theta), std::sin(theta) * std::sin(phi)};
      const Vec3 l = normalize(light - n), v = normalize(eye - n);
      if (dot(n, v) <= 0 || dot(n, l) <= 0) continue;
      const double rv = dot(n * (2 * dot(n, l)) - l, v);
      if (rv > best_value) best_value = rv, peak = n;
    }
  const auto r = cam.world_to_raster(peak, f.width(), f.height());
  ASSERT_TRUE(r.has_value());
  EXPECT_LE(std::hypot(bi + 0.5 - r->x, bj + 0.5 - r->y), 2.0)
      << "peak at pixel " << bi << "," << bj << ", formula at " << r->x << "," << r->y;
  EXPECT_NEAR(best, 1.0, 0.02);
}

// ---- Shadow maps ----------------------------------------------------------------------------------

struct ShadowCase {
  LightType type;
  double half;  // half-size of the occluder's shadow on the floor
};

TEST(RasterRenderer, ShadowMapsDarkenTheOccludersShadowOnly) {
  // A 4 × 4 floor at y = 0, a 1 × 1 occluder at y = 1 above its centre, the light above.
  const ShadowCase cases[] = {{LightType::Directional, 0.5}, {LightType::Point, 0.75}, {LightType::Spot, 0.75}};
  for (const ShadowCase& sc : cases)
    for (ShadingMode mode : {ShadingMode::Flat, ShadingMode::Gouraud, ShadingMode::Phong}) {
      Scene s = make_scene(160, 120, {0.5, 4.5, 4}, {0, 0, 0});
      s.ambient = {0.2, 0.2, 0.2};
      Light l;
      l.type = sc.type;
      l.position = {0, 3, 0};
      l.direction = {0, -1, 0};
      l.cutoff_deg = 55;
      s.lights.push_back(l);
      const std::uint32_t floor = add_material(s, {1, 1, 1}, 1, 1);
      const std::uint32_t block = add_material(s, {1, 0, 0}, 1, 1);
      add_object(s, QuadShape{{-2, 0, -2}, {0, 0, 4}, {4, 0, 0}}, floor);
      add_object(s, QuadShape{{-0.5, 1, -0.5}, {0, 0, 1}, {1, 0, 0}}, block);
      RasterOptions o = options(mode, true);
      o.shadow_resolution = 1024;
      const RasterFrame f = render_raster(s, o);
      const Camera cam = camera_of(s);
      int shadowed = 0, lit = 0;
      for (int j = 0; j < f.height(); ++j)
        for (int i = 0; i < f.width(); ++i) {
          const Ray ray = cam.primary_ray(i, j, f.width(), f.height());
          if (const auto b = hit_parallelogram(ray, {-0.5, 1, -0.5}, {0, 0, 1}, {1, 0, 0});
              b && b->x > -0.02 && b->x < 1.02 && b->y > -0.02 && b->y < 1.02)
            continue;  // the occluder itself
          const auto h = hit_parallelogram(ray, {-2, 0, -2}, {0, 0, 4}, {4, 0, 0});
          if (!h || h->x < 0.02 || h->x > 0.98 || h->y < 0.02 || h->y > 0.98) continue;
          const Vec3 q = ray.at(h->z);
          const double m = std::max(std::fabs(q.x), std::fabs(q.z));
          const std::string what = std::string(to_string(mode)) + " light " + std::to_string(static_cast<int>(sc.type)) +
                                   " pixel " + std::to_string(i) + "," + std::to_string(j);
          const float r = f.color.at(i, j).r;
          if (m < sc.half - 0.06) {
            EXPECT_NEAR(r, 0.2f, 1e-4) << what << " should be in shadow";
            ++shadowed;
          } else if (m > sc.half + 0.06) {
            EXPECT_GT(r, 0.5f) << what << " should be lit (no acne)";
            ++lit;
          }
        }
      EXPECT_GT(shadowed, 200) << to_string(mode);
      EXPECT_GT(lit, 2000) << to_string(mode);
    }
}

// ---- Determinism ----------------------------------------------------------------------------------

Scene busy_scene() {
  Scene s = make_scene(333, 201, {1.2, 2.2, 3.5}, {0, 0.3, 0}, 0.5, 20);
  s.ambient = {0.15, 0.1, 0.1};
  Light a;
  a.type = LightType::Point;
  a.position = {2, 3, 2};
  Light b;
  b.type = LightType::Directional;
  b.direction = {-1, -2, -0.5};
  b.color = {0.4, 0.4, 0.5};
  s.lights = {a, b};
  const std::uint32_t m0 = add_material(s, {0.9, 0.6, 0.3}, 1, 0.8, 0.4, 30);
  const std::uint32_t m1 = add_material(s, {1, 1, 1}, 1, 1);
  s.materials[m1].texture = 0;
  s.textures.push_back({"t", ramp_texture(16)});
  add_object(s, SphereShape{{0, 0.6, 0}, 0.6}, m0, 40);
  add_object(s, BoxShape{{-1.4, 0, -0.6}, {-0.8, 0.9, 0.2}}, m0);
  add_object(s, QuadShape{{-3, 0, -3}, {0, 0, 6}, {6, 0, 0}}, m1);
  return s;
}

TEST(RasterRenderer, IdenticalForAnyThreadCountAndBandHeight) {
  const Scene s = busy_scene();
  for (ShadingMode mode : {ShadingMode::Gouraud, ShadingMode::Phong, ShadingMode::Hybrid}) {
    RasterOptions base = options(mode, true, 1);
    base.shadow_resolution = 256;
    const RasterFrame ref = render_raster(s, base);
    for (int threads : {2, 3, 4})
      for (int band : {0, 64, 100}) {
        RasterOptions o = base;
        o.threads = threads;
        o.band_height = band;
        RasterRenderer r(s, o);
        const RasterFrame f = r.render();
        EXPECT_EQ(f.color.pixels(), ref.color.pixels()) << to_string(mode) << " threads " << threads << " band " << band;
        EXPECT_EQ(f.depth, ref.depth) << to_string(mode) << " threads " << threads << " band " << band;
        EXPECT_EQ(r.stats().bands, band == 0 ? 1 : (201 + (band == 64 ? 64 : 128) - 1) / (band == 64 ? 64 : 128));
      }
  }
}

// ---- The z-buffer's options -----------------------------------------------------------------------

TEST(RasterRenderer, DepthOutThenDepthInAddsObjectsLater) {
  // Rendering A, saving image and depths, then drawing B into them equals rendering A and B together.
  Scene a = make_scene(120, 90, {0, 0.5, 4}, {0, 0, 0}, 0.5, 20), b = a, both = a;
  for (Scene* s : {&a, &b, &both}) {
    s->ambient = {0.2, 0.2, 0.2};
    Light l;
    l.type = LightType::Directional;
    l.direction = {-1, -1, -1};
    s->lights.push_back(l);
    add_material(*s, {0.9, 0.4, 0.2}, 1, 0.8);
    add_material(*s, {0.2, 0.5, 0.9}, 1, 0.8);
  }
  add_object(a, SphereShape{{0, 0, 0}, 1}, 0, 32);
  add_object(b, BoxShape{{-1.5, -0.5, -0.5}, {0.2, 0.3, 1.5}}, 1);
  add_object(both, SphereShape{{0, 0, 0}, 1}, 0, 32);
  add_object(both, BoxShape{{-1.5, -0.5, -0.5}, {0.2, 0.3, 1.5}}, 1);
  const RasterFrame fa = render_raster(a, options(ShadingMode::Phong));
  RasterOptions ob = options(ShadingMode::Phong);
  ob.depth_in = &fa.depth;
  ob.color_in = &fa.color;
  const RasterFrame fb = render_raster(b, ob);
  const RasterFrame fab = render_raster(both, options(ShadingMode::Phong));
  std::size_t differ = 0;
  for (std::size_t i = 0; i < fab.depth.size(); ++i)
    differ += !(fb.color.pixels()[i] == fab.color.pixels()[i]) || fb.depth[i] != fab.depth[i];
  EXPECT_EQ(differ, 0u);
  // The wrong size is an error.
  std::vector<float> small(10, 1.0f);
  ob.depth_in = &small;
  EXPECT_THROW(render_raster(b, ob), Error);
}

TEST(RasterRenderer, DepthTestModes) {
  // The same quad twice, red first then green: equal depths everywhere it covers.
  Scene s = make_scene(64, 48, {0, 0, 3}, {0, 0, 0}, 0.5, 10);
  s.ambient = {1, 1, 1};
  const std::uint32_t red = add_material(s, {1, 0, 0}, 1, 0), green = add_material(s, {0, 1, 0}, 1, 0);
  add_object(s, QuadShape{{-1, -1, 0}, {2, 0, 0}, {0, 2, 0}}, red);
  add_object(s, QuadShape{{-1, -1, 0}, {2, 0, 0}, {0, 2, 0}}, green);
  auto centre = [&](DepthTest t) {
    RasterOptions o = options(ShadingMode::Flat);
    o.depth_test = t;
    const RasterFrame f = render_raster(s, o);
    return f.color.at(32, 24);
  };
  EXPECT_EQ(centre(DepthTest::Less), (Rgba{1, 0, 0, 1}));        // the second is not nearer
  EXPECT_EQ(centre(DepthTest::LessEqual), (Rgba{0, 1, 0, 1}));   // equal passes
  EXPECT_EQ(centre(DepthTest::Always), (Rgba{0, 1, 0, 1}));
  EXPECT_EQ(centre(DepthTest::Never), (Rgba{0, 0, 0, 1}));       // the background
  EXPECT_EQ(centre(DepthTest::Greater), (Rgba{0, 0, 0, 1}));     // nothing is farther than empty
  EXPECT_EQ(centre(DepthTest::NotEqual), (Rgba{1, 0, 0, 1}));    // red passes against empty, green does not
}

// A tile that no triangle touches is written as the background without its tile buffers (when
// no depth is kept): the frame is the one resolved through the buffers (depths kept), bit for
// bit, and every pixel is either the background, opaque, or the quad's colour.
TEST(RasterRenderer, UntouchedTilesAreTheBackground) {
  Scene s = make_scene(200, 130, {0, 0, 3}, {0, 0, 0});
  s.image.background = {0.25, 0.5, 0.75};
  s.ambient = {1, 1, 1};
  add_object(s, QuadShape{{-0.4, -0.3, 0}, {0.3, 0, 0}, {0, 0.2, 0}}, add_material(s, {1, 0, 0}, 1, 0));
  const Rgba background{0.25f, 0.5f, 0.75f, 1.0f};
  for (int threads : {1, 2})
    for (RowRange rows : {RowRange{}, RowRange{30, 100}}) {
      RasterOptions o = options(ShadingMode::Gouraud, false, threads);
      o.rows = rows;
      o.keep_depth = false;
      const RasterFrame direct = render_raster(s, o);
      o.keep_depth = true;
      const RasterFrame buffered = render_raster(s, o);
      ASSERT_EQ(direct.color.pixels().size(), buffered.color.pixels().size());
      std::size_t differ = 0, back = 0, quad = 0, other = 0;
      for (std::size_t i = 0; i < direct.color.pixels().size(); ++i) {
        const Rgba c = direct.color.pixels()[i];
        differ += !(c == buffered.color.pixels()[i]);
        if (c == background)
          ++back;
        else if (c.r > 0.99f && c.g < 0.01f && c.b < 0.01f && c.a == 1.0f)
          ++quad;
        else
          ++other;
      }
      EXPECT_EQ(differ, 0u) << threads;
      EXPECT_EQ(other, 0u) << threads;
      EXPECT_GT(quad, 100u) << threads;
      EXPECT_GT(back, 10 * quad) << threads;
    }
}

TEST(RasterRenderer, OpenSurfacesAreLitOnTheSideFacingTheEye) {
  // A quad facing up (+y), seen from below; the light below it lights the side the eye sees.
  for (ShadingMode mode : {ShadingMode::Flat, ShadingMode::Gouraud, ShadingMode::Phong}) {
    for (double light_y : {-1.0, 1.0}) {
      Scene s = make_scene(64, 64, {0, -3, 0.01}, {0, 0, 0});
      s.camera.up = {0, 0, 1};
      s.ambient = {0.1, 0.1, 0.1};
      Light l;
      l.type = LightType::Directional;
      l.direction = {0, -light_y, 0};  // travelling toward the quad from y = light_y
      s.lights.push_back(l);
      add_object(s, QuadShape{{-1, 0, -1}, {0, 0, 2}, {2, 0, 0}}, add_material(s, {1, 1, 1}, 1, 1));
      const RasterFrame f = render_raster(s, options(mode));
      const float r = f.color.at(32, 32).r;
      if (light_y < 0)
        EXPECT_NEAR(r, 1.1f, 1e-4) << to_string(mode) << ": lit from the eye's side";
      else
        EXPECT_NEAR(r, 0.1f, 1e-4) << to_string(mode) << ": lit from behind";
    }
  }
}

TEST(RasterRenderer, HybridUsesGouraudOnFlatFacesAndPhongOnCurvedOnes) {
  Scene s = lit_sphere_scene(24, 1, 0.7, 0.6, 30);
  // A box to the left, the sphere to the right: they never overlap on screen.
  s.objects[0].shape = SphereShape{{0.9, 0, 0}, 0.8};
  add_object(s, BoxShape{{-1.9, -0.6, -0.6}, {-0.7, 0.6, 0.6}}, 0);
  const RasterFrame hy = render_raster(s, options(ShadingMode::Hybrid));
  const RasterFrame go = render_raster(s, options(ShadingMode::Gouraud));
  const RasterFrame ph = render_raster(s, options(ShadingMode::Phong));
  const Camera cam = camera_of(s);
  const double split = cam.world_to_raster({0, 0, 0}, hy.width(), hy.height())->x;
  int box = 0, sphere = 0;
  for (int j = 0; j < hy.height(); ++j)
    for (int i = 0; i < hy.width(); ++i) {
      if (std::isinf(hy.depth[at(hy, i, j)])) continue;
      const Rgba& h = hy.color.at(i, j);
      if (i + 0.5 < split) {
        EXPECT_EQ(h, go.color.at(i, j)) << "box pixel " << i << "," << j;
        ++box;
      } else {
        EXPECT_EQ(h, ph.color.at(i, j)) << "sphere pixel " << i << "," << j;
        ++sphere;
      }
    }
  EXPECT_GT(box, 500);
  EXPECT_GT(sphere, 500);
  // And the two modes do differ on the sphere (the test would be empty otherwise).
  int differ = 0;
  for (std::size_t k = 0; k < ph.color.pixels().size(); ++k) differ += !(ph.color.pixels()[k] == go.color.pixels()[k]);
  EXPECT_GT(differ, 500);
}

TEST(RasterRenderer, FloorCrossingNearAndSidePlanesHasItsAnalyticDepth) {
  // A huge floor under the camera reaches behind the eye and past every side of the view volume.
  Scene s = make_scene(120, 80, {0, 1, 0}, {0, 0.6, -3}, 0.3, 30);
  s.ambient = {1, 1, 1};
  add_object(s, QuadShape{{-100, 0, -100}, {0, 0, 200}, {200, 0, 0}}, add_material(s, {1, 1, 1}, 1, 0));
  for (ShadingMode mode : {ShadingMode::Gouraud, ShadingMode::Phong}) {
    RasterRenderer r(s, options(mode));
    const RasterFrame f = r.render();
    EXPECT_GT(r.stats().clipped, 0u);
    const Camera cam = camera_of(s);
    int floor = 0;
    // The floor's view depth along the ray through the raster point (x, y).
    auto floor_z = [&](double x, double y) {
      const Ray ray = cam.ray_through(x, y, f.width(), f.height());
      const double t = ray.direction.y < 0 ? -ray.origin.y / ray.direction.y : -1;
      return t > 0 ? view_z(cam, ray.at(t)) : std::numeric_limits<double>::infinity();
    };
    for (int j = 0; j < f.height(); ++j)
      for (int i = 0; i < f.width(); ++i) {
        const float z = f.depth[at(f, i, j)];
        const double zv = floor_z(i + 0.5, j + 0.5);
        if (zv > 29 || zv < 0.31) {
          if (zv > 31 || !std::isfinite(zv)) {
            EXPECT_TRUE(std::isinf(z)) << "pixel " << i << "," << j << " beyond far";
          }
          continue;
        }
        ASSERT_TRUE(std::isfinite(z)) << "pixel " << i << "," << j;
        // Vertices are snapped to 1/256 pixel: near the horizon, where the depth changes fast from
        // row to row, that moves the depth by up to the change over 1/256 of a pixel.
        const double gradient = std::fabs(floor_z(i + 0.5, j + 0.5 + 1.0 / 256) - zv);
        EXPECT_NEAR(z, zv, 2e-5 * zv + 2 * gradient) << "pixel " << i << "," << j;
        EXPECT_NEAR(f.color.at(i, j).r, 1.0f, 1e-5);
        ++floor;
      }
    EXPECT_GT(floor, 2000);
  }
}

TEST(RasterRenderer, OrthographicDepth) {
  Scene s = textured_quad_scene(ramp_texture(64), TextureWrap::Clamp);
  s.camera.projection = SceneProjection::Orthographic;
  s.camera.height = 3;
  const Camera cam = camera_of(s);
  const SlantedQuad q;
  const RasterFrame f = render_raster(s, options(ShadingMode::Phong));
  int checked = 0;
  for (int j = 0; j < f.height(); j += 2)
    for (int i = 0; i < f.width(); i += 2) {
      const Ray ray = cam.primary_ray(i, j, f.width(), f.height());
      const auto h = hit_parallelogram(ray, q.corner, q.e1, q.e2);
      if (!h || h->x < 0.01 || h->x > 0.99 || h->y < 0.01 || h->y > 0.99) continue;
      const double zv = view_z(cam, ray.at(h->z));
      EXPECT_NEAR(f.depth[at(f, i, j)], zv, 2e-4 * std::max(1.0, std::fabs(zv))) << "pixel " << i << "," << j;
      EXPECT_NEAR(f.color.at(i, j).r, h->x, 2e-3) << "pixel " << i << "," << j;
      ++checked;
    }
  EXPECT_GT(checked, 500);
}

TEST(RasterRenderer, BadOptionsAreErrors) {
  const Scene s = lit_sphere_scene(8, 1, 1, 0, 1);
  RasterOptions o;
  o.shadow_resolution = 0;
  EXPECT_THROW(RasterRenderer(s, o), Error);
  o = {};
  o.band_height = -1;
  EXPECT_THROW(RasterRenderer(s, o), Error);
  o = {};
  o.width = 20000;
  EXPECT_THROW(RasterRenderer(s, o), Error);
  EXPECT_EQ(parse_shading_mode("hybrid"), ShadingMode::Hybrid);
  EXPECT_THROW(parse_shading_mode("toon"), Error);
  EXPECT_EQ(parse_cull_mode("off"), CullMode::Off);
  EXPECT_THROW(parse_cull_mode("maybe"), Error);
}

TEST(RasterRenderer, ManyShadowCastingLights) {
  // Gouraud interpolates two colours per shadowed light and side: with an open quad seen from both
  // sides, 6·G front + 6·G back + 3 position floats must fit 64, so G = 5 groups and 4 of the 10
  // lights get maps; Phong needs no per-light attributes and gives all 10 a map.
  Scene s = make_scene(64, 48, {0, 3, 3}, {0, 0, 0});
  for (int i = 0; i < 10; ++i) {
    Light l;
    l.type = LightType::Directional;
    l.direction = {0.1 * i - 0.5, -1, 0.05 * i};
    l.color = {0.1, 0.1, 0.1};
    s.lights.push_back(l);
  }
  add_object(s, QuadShape{{-2, 0, -2}, {0, 0, 4}, {4, 0, 0}}, add_material(s, {1, 1, 1}, 1, 1));
  add_object(s, QuadShape{{-0.5, 1, -0.5}, {0, 0, 1}, {1, 0, 0}}, 0);
  RasterOptions o = options(ShadingMode::Gouraud, true);
  o.shadow_resolution = 128;
  RasterRenderer gouraud(s, o);
  gouraud.render();
  EXPECT_EQ(gouraud.stats().shadow_maps, 4u);
  o.shading = ShadingMode::Phong;
  RasterRenderer phong(s, o);
  phong.render();
  EXPECT_EQ(phong.stats().shadow_maps, 10u);
  // Flat: the face's (D, S) per group become constant planes, 6·G + 3 position floats ≤ 64: G = 10.
  o.shading = ShadingMode::Flat;
  RasterRenderer flat(s, o);
  flat.render();
  EXPECT_EQ(flat.stats().shadow_maps, 9u);
}

TEST(RasterRenderer, StatsCountThePipeline) {
  Scene s = lit_sphere_scene(16, 1, 1, 0, 1);
  RasterRenderer r(s, options(ShadingMode::Gouraud));
  r.render();
  const RasterStats& st = r.stats();
  EXPECT_EQ(st.triangles, r.triangle_count());
  // A closed sphere seen from outside: about half its faces turn their backs.
  EXPECT_GT(st.culled, st.triangles / 3);
  EXPECT_LT(st.culled, 2 * st.triangles / 3);
  EXPECT_EQ(st.polygons + st.culled + st.outside, st.triangles);
  EXPECT_GT(st.fragments, 1000u);
}

}  // namespace
}  // namespace softgfx
