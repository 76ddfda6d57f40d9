#include <softgfx/trace/ray_tracer.h>

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include <softgfx/math/angle.h>
#include <softgfx/math/camera.h>
#include <softgfx/math/transform3d.h>
#include <softgfx/scene/detail/scene_test_util.h>
#include <softgfx/scene/scene.h>
#include <softgfx/util/error.h>

namespace softgfx {
namespace {

// A scene built in code: the camera at `eye` looking at `target`, w × h pixels, black background.
Scene make_scene(Vec3 eye, Vec3 target, int w, int h, double fov = 45) {
  Scene s;
  s.camera.eye = eye;
  s.camera.target = target;
  s.camera.fov_y_deg = fov;
  s.camera.near = 0.01;
  s.camera.far = 1000;
  s.image.width = w;
  s.image.height = h;
  return s;
}

std::uint32_t add_material(Scene& s, Material m) {
  m.name = "m" + std::to_string(s.materials.size());
  return s.add_material(m);
}

// A material that shows exactly its emission (no ambient, diffuse or specular part).
Material emitter(Color c) {
  Material m;
  m.ka = m.kd = m.ks = 0;
  m.emission = c;
  return m;
}

Camera camera_of(const Scene& s) {
  return Camera::perspective_fov({s.camera.eye, s.camera.target, s.camera.up, s.camera.twist_deg}, s.camera.fov_y_deg,
                                 double(s.image.width) / s.image.height, s.camera.near, s.camera.far);
}

RayTraceOptions opts(int threads = 1) {
  RayTraceOptions o;
  o.threads = threads;
  o.keep_depth = true;
  return o;
}

TEST(RayTracer, PrimaryRaysThroughPixelCentresAndViewDepth) {
  // A square of side 2 in the plane z = 5 seen from the origin along +z: a pixel is covered
  // exactly when the ray through its centre meets the square, and its depth is z_v = 5 (the
  // distance along the ray would be 5/cos of the ray's angle).
  Scene s = make_scene({0, 0, 0}, {0, 0, 1}, 64, 48);
  add_test_object(s, QuadShape{{-1, -1, 5}, {2, 0, 0}, {0, 2, 0}}, add_material(s, emitter({1, 1, 1})));
  const RayTraceFrame f = render_raytrace(s, opts());
  const Camera cam = camera_of(s);
  int covered = 0;
  for (int j = 0; j < 48; ++j)
    for (int i = 0; i < 64; ++i) {
      const softgfx::Ray r = cam.primary_ray(i, j, 64, 48);
      const Vec3 p = r.at(5 / r.direction.z);
      const bool inside = std::fabs(p.x) <= 1 && std::fabs(p.y) <= 1;
      const float depth = f.depth[std::size_t(j * 64 + i)];
      if (inside) {
        ++covered;
        EXPECT_NEAR(depth, 5.0f, 5e-6f) << "pixel " << i << "," << j;
        EXPECT_EQ(f.color.at(i, j).r, 1.0f) << "pixel " << i << "," << j;
      } else {
        EXPECT_EQ(depth, INFINITY) << "pixel " << i << "," << j;
        EXPECT_EQ(f.color.at(i, j).r, 0.0f) << "pixel " << i << "," << j;
      }
    }
  EXPECT_GT(covered, 100);
}

TEST(RayTracer, HitsCountOnlyBetweenNearAndFar) {
  // A near quad at z = 2 in front of a far one at z = 6: with near = 3 the far one shows.
  Scene s = make_scene({0, 0, 0}, {0, 0, 1}, 9, 9);
  add_test_object(s, QuadShape{{-5, -5, 2}, {10, 0, 0}, {0, 10, 0}}, add_material(s, emitter({1, 0, 0})));
  add_test_object(s, QuadShape{{-50, -50, 6}, {100, 0, 0}, {0, 100, 0}}, add_material(s, emitter({0, 1, 0})));
  RayTraceFrame f = render_raytrace(s, opts());
  EXPECT_EQ(f.color.at(4, 4).r, 1.0f);
  EXPECT_NEAR(f.depth[40], 2.0f, 1e-6f);
  s.camera.near = 3;
  f = render_raytrace(s, opts());
  EXPECT_EQ(f.color.at(4, 4).g, 1.0f) << "the quad before the near plane is not seen";
  EXPECT_NEAR(f.depth[40], 6.0f, 1e-5f);
  s.camera.far = 5;
  f = render_raytrace(s, opts());
  EXPECT_EQ(f.depth[40], INFINITY) << "nothing between near = 3 and far = 5";
}

TEST(RayTracer, PointUnderAnOpaqueQuadGetsOnlyAmbientLight) {
  // Floor y = 0 (white, kd 1), an occluder quad at y = 1 over x ∈ [−1, 0], a point light at y = 3.
  // Looking straight down: floor points under the occluder receive ka·I_a·O_d only.
  Scene s = make_scene({0.5, 10, 0}, {0.5, 0, 0}, 41, 41, 40);
  s.camera.up = {0, 0, -1};
  s.ambient = {0.2, 0.2, 0.2};
  Material white;
  white.color = {0.5, 0.5, 0.5};
  const std::uint32_t w = add_material(s, white);
  add_test_object(s, QuadShape{{-5, 0, -5}, {0, 0, 10}, {10, 0, 0}}, w);        // normal +y
  add_test_object(s, QuadShape{{-1, 1, -0.5}, {0, 0, 1}, {1, 0, 0}}, w);        // occluder, 1 × 1
  Light light;
  light.position = {-0.5, 3, 0};
  s.lights.push_back(light);
  const RayTraceFrame f = render_raytrace(s, opts());
  const Camera cam = camera_of(s);
  auto at_height = [&](int i, int j, double y) {
    const softgfx::Ray r = cam.primary_ray(i, j, 41, 41);
    return r.at((y - r.origin.y) / r.direction.y);
  };
  auto in_occluder = [](Vec3 q) { return q.x >= -1 && q.x <= 0 && q.z >= -0.5 && q.z <= 0.5; };
  int shadowed = 0, lit = 0;
  for (int j = 0; j < 41; ++j)
    for (int i = 0; i < 41; ++i) {
      if (in_occluder(at_height(i, j, 1))) continue;  // the camera sees the occluder's top there
      const Vec3 p = at_height(i, j, 0);
      // In shadow when the segment from p to the light crosses y = 1 inside the occluder
      const bool on_occluder = in_occluder(light.position + (p - light.position) * (2.0 / 3.0));
      const float r = f.color.at(i, j).r;
      if (on_occluder) {
        ++shadowed;
        EXPECT_NEAR(r, 0.2 * 0.5, 1e-6) << "shadowed pixel " << i << "," << j;
      } else {
        ++lit;
        const Vec3 to = light.position - p;
        const double expected = 0.1 + 0.5 * to.y / length(to);  // ka·Ia·Od + kd·Od·(n·l), f_at = 1
        EXPECT_NEAR(r, expected, 1e-5) << "lit pixel " << i << "," << j;
      }
    }
  EXPECT_GT(shadowed, 20);
  EXPECT_GT(lit, 200);
}

TEST(RayTracer, ShadowsOffLightsEverything) {
  Scene s = make_scene({0, 10, 0}, {0, 0, 0}, 9, 9, 20);
  s.camera.up = {0, 0, -1};
  const std::uint32_t w = add_material(s, Material{});
  add_test_object(s, QuadShape{{-5, 0, -5}, {0, 0, 10}, {10, 0, 0}}, w);
  add_test_object(s, QuadShape{{-0.2, 5, -0.2}, {0, 0, 0.4}, {0.4, 0, 0}}, w);  // between the light and the floor's centre
  Light light;
  light.position = {0, 6, 0};
  s.lights.push_back(light);
  RayTraceOptions o = opts();
  const RayTraceFrame on = render_raytrace(s, o);
  o.shadows = false;
  const RayTraceFrame off = render_raytrace(s, o);
  EXPECT_GT(off.color.at(4, 4).r, 0.9f) << "the quad's top is lit either way";
  int darker = 0;
  for (int j = 0; j < 9; ++j)
    for (int i = 0; i < 9; ++i) {
      EXPECT_GE(off.color.at(i, j).r, on.color.at(i, j).r) << "pixel " << i << "," << j;
      darker += off.color.at(i, j).r > on.color.at(i, j).r;
    }
  EXPECT_GT(darker, 0) << "with shadows on, the little quad's shadow darkens some floor pixels";
}

TEST(RayTracer, MirrorShowsAnObjectWhereTheReflectionPredicts) {
  // A mirror (reflect 1, nothing else) in the plane z = 5 facing the eye at the origin, and an
  // emitting sphere behind the eye at (0.6, 0.3, −3): the eye sees it at its mirror image
  // (0.6, 0.3, 13), i.e. at the pixel where the camera projects that point.
  Scene s = make_scene({0, 0, 0}, {0, 0, 1}, 101, 101, 30);
  Material mirror = emitter({0, 0, 0});
  mirror.reflect = 1;
  add_test_object(s, QuadShape{{-10, -10, 5}, {0, 20, 0}, {20, 0, 0}}, add_material(s, mirror));  // normal −z
  add_test_object(s, SphereShape{{0.6, 0.3, -3}, 0.25}, add_material(s, emitter({1, 0.5, 0})));
  const RayTraceFrame f = render_raytrace(s, opts());
  const auto px = camera_of(s).world_to_raster({0.6, 0.3, 13}, 101, 101);
  ASSERT_TRUE(px.has_value());
  const int i = int(px->x), j = int(px->y);
  EXPECT_EQ(f.color.at(i, j).r, 1.0f) << "predicted pixel " << i << "," << j;
  EXPECT_EQ(f.color.at(i, j).g, 0.5f);
  // The image of a sphere of radius 0.25 at distance ~13.5 spans ~1.1° ≈ 3.7 pixels here: well
  // away from it the mirror shows the black background.
  EXPECT_EQ(f.color.at(i + 8, j).r, 0.0f);
  EXPECT_EQ(f.color.at(100 - i, j).r, 0.0f) << "not on the other side";
  // The mirror's depth is its own, not the reflected object's.
  EXPECT_NEAR(f.depth[std::size_t(j * 101 + i)], 5.0f, 1e-5f);
  // max_depth 0: primary rays with direct light only — the mirror is black.
  RayTraceOptions o = opts();
  o.max_depth = 0;
  EXPECT_EQ(render_raytrace(s, o).color.at(i, j).r, 0.0f);
}

TEST(RayTracer, GlassSlabShiftsButDoesNotTurnRays) {
  // Parallel rays through a tilted slab stay parallel (the faces are parallel: Snell's law undone
  // on exit) and move sideways by h·sin(θ − θ₂)/cos θ₂ toward the tilt, so the sphere's image moves
  // by that much the other way and keeps its width.
  const double tilt = 40, h = 2, n = 1.5;
  auto image_of = [&](bool slab) {
    Scene s = make_scene({0, 0, -20}, {0, 0, 0}, 401, 3);
    s.camera.projection = SceneProjection::Orthographic;
    s.camera.height = 3 * 0.01;  // pixels of 0.01
    add_test_object(s, SphereShape{{0, 0, 10}, 0.5}, add_material(s, emitter({1, 1, 1})));
    if (slab) {
      Material glass = emitter({0, 0, 0});
      glass.transmit = 1;
      glass.ior = n;
      add_test_object(s, BoxShape{{-10, -10, -h / 2}, {10, 10, h / 2}}, add_material(s, glass), rotate_y(tilt));
    }
    const RayTraceFrame f = render_raytrace(s, opts());
    double first = -1, last = -1;
    for (int i = 0; i < 401; ++i)
      if (f.color.at(i, 1).r > 0.5f) {
        if (first < 0) first = i;
        last = i;
      }
    return std::pair{first, last};
  };
  const auto [a0, a1] = image_of(false);
  const auto [b0, b1] = image_of(true);
  ASSERT_GE(a0, 0);
  ASSERT_GE(b0, 0);
  const double t2 = std::asin(std::sin(radians(tilt)) / n);
  const double shift_pixels = h * std::sin(radians(tilt) - t2) / std::cos(t2) / 0.01;  // ≈ 55.4
  // rotate_y(40°) tilts the slab's normal toward +x: rays bend toward +x inside, so the sphere
  // is seen by rays that started at x = −shift; on screen +x_v is world −x (x_v = z_v × up).
  const double screen_per_world_x = -view_frame({0, 0, -20}, {0, 0, 0}).x_v.x;  // world −x is screen +x
  ASSERT_EQ(screen_per_world_x, 1.0);
  EXPECT_NEAR((b0 + b1) / 2 - (a0 + a1) / 2, screen_per_world_x * shift_pixels, 1.0);
  EXPECT_NEAR(b1 - b0, a1 - a0, 1.0) << "parallel rays stay parallel: the image keeps its width";
}

TEST(RayTracer, TotalInternalReflectionBeyondTheCriticalAngle) {
  // The eye inside glass (ior 1.5) looking up at its flat top face, an emitting ceiling above:
  // rays steeper than the critical angle asin(1/1.5) = 41.8° leave the glass and see the ceiling;
  // shallower ones are reflected back inside (Snell's window).
  Scene s = make_scene({0, -1, 0}, {0, 0, 0}, 61, 61, 120);
  s.camera.up = {0, 0, 1};
  Material glass = emitter({0, 0, 0});
  glass.transmit = 1;
  add_test_object(s, BoxShape{{-1e3, -1e3, -1e3}, {1e3, 0, 1e3}}, add_material(s, glass));
  add_test_object(s, QuadShape{{-1e4, 1, -1e4}, {1e4 * 2, 0, 0}, {0, 0, 1e4 * 2}}, add_material(s, emitter({1, 1, 1})));
  RayTraceOptions o = opts();
  o.cull = CullMode::Off;  // the eye is inside a closed object
  o.max_depth = 1;
  const RayTraceFrame f = render_raytrace(s, o);
  const Camera cam = camera_of(s);
  const double critical = std::asin(1 / 1.5) * 180 / std::numbers::pi;
  int inside = 0, outside = 0;
  for (int j = 0; j < 61; ++j)
    for (int i = 0; i < 61; ++i) {
      const softgfx::Ray r = cam.primary_ray(i, j, 61, 61);
      const double angle = std::acos(r.direction.y) * 180 / std::numbers::pi;
      const float v = f.color.at(i, j).r;
      if (angle < critical - 1) {
        ++inside;
        EXPECT_EQ(v, 1.0f) << "pixel " << i << "," << j << " at " << angle << "°";
      } else if (angle > critical + 1 && angle < 85) {
        ++outside;
        EXPECT_EQ(v, 0.0f) << "pixel " << i << "," << j << " at " << angle << "°";
      }
    }
  EXPECT_GT(inside, 100);
  EXPECT_GT(outside, 100);

  // With Fresnel weighting, straight up (the centre pixel) transmits 1 − F0, F0 = ((n−1)/(n+1))².
  o.fresnel = true;
  const double f0 = (1.5 - 1) * (1.5 - 1) / ((1.5 + 1) * (1.5 + 1));
  EXPECT_NEAR(render_raytrace(s, o).color.at(30, 30).r, 1 - f0, 1e-6);
}

TEST(RayTracer, SmallAreaLightActsAsAPointLight) {
  // An area light of side 1e-4 at (0, 2, 0) facing down lights the floor as a point light there.
  Scene s = make_scene({0, 5, 0}, {0, 0, 0}, 5, 5, 30);
  s.camera.up = {0, 0, -1};
  add_test_object(s, QuadShape{{-5, 0, -5}, {0, 0, 10}, {10, 0, 0}}, add_material(s, Material{}));
  Light area;
  area.type = LightType::Area;
  area.corner = {-5e-5, 2, -5e-5};
  area.edge1 = {1e-4, 0, 0};
  area.edge2 = {0, 0, 1e-4};  // edge1 × edge2 = (0, −1e-8, 0): faces down
  area.color = {0.7, 0.7, 0.7};
  s.lights.push_back(area);
  const RayTraceFrame f = render_raytrace(s, opts());
  const Camera cam = camera_of(s);
  for (int j = 0; j < 5; ++j)
    for (int i = 0; i < 5; ++i) {
      const softgfx::Ray r = cam.primary_ray(i, j, 5, 5);
      const Vec3 p = r.at(-r.origin.y / r.direction.y);
      const Vec3 to = Vec3{0, 2, 0} - p;
      EXPECT_NEAR(f.color.at(i, j).r, 0.7 * to.y / length(to), 1e-4) << "pixel " << i << "," << j;
    }
  // Turned to face up, it lights nothing below it.
  std::swap(s.lights[0].edge1, s.lights[0].edge2);
  EXPECT_EQ(render_raytrace(s, opts()).color.at(2, 2).r, 0.0f);
}

TEST(RayTracer, AreaLightCastsASoftShadow) {
  // A 2 × 2 area light over a small occluder: the floor shows a full shadow (umbra) right under
  // the occluder's centre only if the light is hidden entirely; here it is not, so the darkest
  // floor point is still lit a little, and values rise smoothly outward (penumbra).
  Scene s = make_scene({0, 6, 0}, {0, 0, 0}, 61, 61, 60);
  s.camera.up = {0, 0, -1};
  const std::uint32_t w = add_material(s, Material{});
  add_test_object(s, QuadShape{{-5, 0, -5}, {0, 0, 10}, {10, 0, 0}}, w);
  add_test_object(s, QuadShape{{-0.5, 1, -0.5}, {0, 0, 1}, {1, 0, 0}}, w);
  Light area;
  area.type = LightType::Area;
  area.corner = {-1, 3, -1};
  area.edge1 = {2, 0, 0};
  area.edge2 = {0, 0, 2};
  area.samples = 8;
  s.lights.push_back(area);
  RayTraceOptions o = opts();
  o.samples = 4;
  const RayTraceFrame f = render_raytrace(s, o);
  // Geometry: from floor point x the occluder hides the light's part [−1.5 − 2x, 1.5 − 2x] of
  // [−1, 1]: all of it for |x| ≤ 0.25 (umbra), some for |x| < 1.25; the camera sees |x| > 0.6.
  float peak = 0;
  for (int i = 0; i < 61; ++i) peak = std::max(peak, f.color.at(i, 30).r);
  int partial = 0;
  for (int i = 0; i < 61; ++i) {
    const float v = f.color.at(i, 30).r;
    partial += v > 0.05f * peak && v < 0.8f * peak;
  }
  EXPECT_GE(partial, 6) << "a penumbra about 5 pixels wide on each side of the occluder";
}

TEST(RayTracer, SameImageForAnyThreadCount) {
  Scene s = make_scene({0, 3, 6}, {0, 0.5, 0}, 67, 45);
  Material shiny;
  shiny.ks = 0.5;
  shiny.reflect = 0.3;
  const std::uint32_t m = add_material(s, shiny);
  Material glass = emitter({0, 0, 0});
  glass.transmit = 0.9;
  add_test_object(s, QuadShape{{-3, 0, -3}, {0, 0, 6}, {6, 0, 0}}, m);
  add_test_object(s, SphereShape{{-0.8, 0.7, 0}, 0.7}, m);
  add_test_object(s, SphereShape{{0.8, 0.7, 0.3}, 0.6}, add_material(s, glass));
  Light area;
  area.type = LightType::Area;
  area.corner = {-1, 4, -1};
  area.edge1 = {2, 0, 0};
  area.edge2 = {0, 0, 2};
  s.lights.push_back(area);
  RayTraceOptions o = opts(1);
  o.samples = 3;
  const RayTraceFrame one = render_raytrace(s, o);
  for (int threads : {2, 3}) {
    o.threads = threads;
    const RayTraceFrame many = render_raytrace(s, o);
    ASSERT_EQ(many.color.pixels().size(), one.color.pixels().size());
    for (std::size_t k = 0; k < one.color.pixels().size(); ++k) {
      ASSERT_EQ(many.color.pixels()[k], one.color.pixels()[k]) << "pixel " << k << " with " << threads << " threads";
      ASSERT_EQ(many.depth[k], one.depth[k]) << "pixel " << k;
    }
  }
}

TEST(RayTracer, StatsAndBadOptions) {
  Scene s = make_scene({0, 0, 5}, {0, 0, 0}, 16, 16);
  add_test_object(s, SphereShape{{0, 0, 0}, 1}, add_material(s, Material{}));
  add_test_object(s, BoxShape{}, 0, translate3d(3, 0, 0));
  RayTraceStats st;
  render_raytrace(s, opts(), &st);
  EXPECT_EQ(st.primitives, 2u);
  EXPECT_EQ(st.bvh_nodes, 3u);
  EXPECT_EQ(st.primary_rays, 256u);
  RayTraceOptions o = opts();
  o.samples = 0;
  EXPECT_THROW(render_raytrace(s, o), Error);
  o = opts();
  o.max_depth = -1;
  EXPECT_THROW(render_raytrace(s, o), Error);
}

TEST(RayTracer, OptionsOutOfRangeNameTheirField) {
  const Scene s = make_scene({0, 0, 5}, {0, 0, 0}, 8, 8);
  RayTraceOptions o;
  o.max_depth = -1;
  try {
    RayTracer t(s, o);
    FAIL() << "no error";
  } catch (const Error& e) {
    EXPECT_EQ(e.field(), "max_depth");
    EXPECT_STREQ(e.what(), "max_depth: must be at least 0");
  }
  o = {};
  o.samples = 0;
  try {
    RayTracer t(s, o);
    FAIL() << "no error";
  } catch (const Error& e) {
    EXPECT_EQ(e.field(), "samples");
    EXPECT_STREQ(e.what(), "samples: must be at least 1");
  }
}

}  // namespace
}  // namespace softgfx
