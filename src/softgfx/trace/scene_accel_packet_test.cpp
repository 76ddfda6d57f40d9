// Packet traversal (trace/wide_bvh_packet.h, SceneAccel::intersect8 / occluded8) against the
// single-ray traversal it must equal: the packets' box test against its scalar twin and against
// the single ray's WideBvh::slabs, and every hit (t, slot, barycentrics, side, tmax) and occlusion
// against intersect / occluded on each ray alone — coherent packets, incoherent ones, partial
// packets, near ties (overlapping coplanar triangles), analytic shapes and the built-in scenes.
#include <softgfx/trace/wide_bvh_packet.h>

#include <gtest/gtest.h>

#include <bit>
#include <random>

#include <softgfx/scene/builtin_scenes.h>
#include <softgfx/scene/scene.h>
#include <softgfx/trace/detail/testing.h>
#include <softgfx/trace/primary_rays.h>
#include <softgfx/trace/scene_accel.h>

namespace softgfx::trace {
namespace {

std::uint32_t bits_of(float f) { return std::bit_cast<std::uint32_t>(f); }

// Random triangles in a cube, and overlapping ones in the plane z = (x + y)/4 + 5 (near ties).
void add_packet_test_geometry(SceneGeometry& geo, std::uint32_t seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<float> pos(-4, 4), size(0.05f, 1.5f), flat(-3, 3), off(-1.5f, 1.5f);
  for (int k = 0; k < 600; ++k) {
    const Vec3f c{pos(rng), pos(rng), pos(rng)};
    const Vec3f a = c + testing::random_unit(rng) * size(rng), b = c + testing::random_unit(rng) * size(rng),
                d = c + testing::random_unit(rng) * size(rng);
    geo.add_triangle(a, b, d, {0, false});
  }
  for (int k = 0; k < 300; ++k) {
    const float cx = flat(rng), cy = flat(rng);
    Vec3f v[3];
    for (Vec3f& p : v) {
      const float x = cx + off(rng), y = cy + off(rng);
      p = {x, y, 0.25f * (x + y) + 5};
    }
    geo.add_triangle(v[0], v[1], v[2], {1, false});
  }
  geo.add_sphere({0, 0, 0}, 1.0, Mat4::identity(), {2, true});
  geo.add_box({-1, -1, -4}, {1, 0.5, -3}, Mat4::identity(), {3, true});
  geo.add_quad({-5, -2, -5}, {10, 0, 0}, {0, 0, 10}, {4, false});
}

// Eight rays: from one origin region into a narrow cone (coherent) or anywhere (incoherent),
// some with axis-parallel directions, a cut interval or a start beyond 0.
void make_packet(std::mt19937& rng, bool coherent, Ray* out) {
  std::uniform_real_distribution<float> u(-1, 1);
  const Vec3f eye{8 * u(rng), 8 * u(rng), 9};
  const Vec3f aim{2 * u(rng), 2 * u(rng), 2 * u(rng)};
  for (int k = 0; k < 8; ++k) {
    Ray r;
    if (coherent) {
      r.org = eye;
      r.dir = aim - eye + Vec3f{0.05f * float(k % 4), 0.05f * float(k / 4), 0};
    } else {
      r.org = Vec3f{u(rng), u(rng), u(rng)} * 8.0f;
      r.dir = Vec3f{u(rng), u(rng), u(rng)} * 2.0f - r.org * 0.1f;
    }
    const int kind = int(rng() % 8);
    if (kind == 1) r.dir.x = 0;
    if (kind == 2) r.dir = {0, 0, -1};
    if (kind == 3) r.tmax = 6;
    if (kind == 4) r.tmin = 2;
    out[k] = r;
  }
}

void expect_packet_is_single(const SceneAccel& accel, const Ray* rays, int n, CullMode cull, const std::string& what,
                             int& hits) {
  Ray single[8], packet[8], scalar[8];
  Hit hs[8], hp[8], hc[8];
  bool found[8];
  for (int k = 0; k < n; ++k) {
    single[k] = packet[k] = scalar[k] = rays[k];
    found[k] = accel.intersect(single[k], hs[k], cull);
  }
  const unsigned mp = accel.intersect8(packet, hp, n, cull), mc = accel.intersect8_scalar(scalar, hc, n, cull);
  ASSERT_EQ(mp >> n, 0u) << what;
  for (int k = 0; k < n; ++k) {
    const std::string at = what + " ray " + std::to_string(k);
    ASSERT_EQ(found[k], bool(mp >> k & 1u)) << at;
    ASSERT_EQ(found[k], bool(mc >> k & 1u)) << at;
    ASSERT_EQ(bits_of(packet[k].tmax), bits_of(single[k].tmax)) << at;
    ASSERT_EQ(bits_of(scalar[k].tmax), bits_of(single[k].tmax)) << at;
    if (!found[k]) continue;
    ++hits;
    for (const Hit* h : {&hp[k], &hc[k]}) {
      ASSERT_EQ(h->slot, hs[k].slot) << at;
      ASSERT_EQ(bits_of(h->t), bits_of(hs[k].t)) << at;
      ASSERT_EQ(bits_of(h->u), bits_of(hs[k].u)) << at;
      ASSERT_EQ(bits_of(h->v), bits_of(hs[k].v)) << at;
      ASSERT_EQ(h->front, hs[k].front) << at;
      ASSERT_EQ(h->box_axis, hs[k].box_axis) << at;
      ASSERT_EQ(h->box_sign, hs[k].box_sign) << at;
    }
  }
  const unsigned op = accel.occluded8(rays, n), oc = accel.occluded8_scalar(rays, n);
  for (int k = 0; k < n; ++k) {
    ASSERT_EQ(bool(op >> k & 1u), accel.occluded(rays[k])) << what << " shadow " << k;
    ASSERT_EQ(bool(oc >> k & 1u), accel.occluded(rays[k])) << what << " shadow " << k;
  }
}

TEST(ScenePackets, BoxTestAgreesWithItsScalarTwinAndTheSingleRayTest) {
  SceneGeometry geo;
  add_packet_test_geometry(geo, 3);
  const SceneAccel accel(std::move(geo));
  const WideBvh& wide = accel.wide_bvh();
  ASSERT_GT(wide.nodes.size(), 10u);
  std::mt19937 rng(7);
  int entered = 0, skipped = 0;
  for (int trial = 0; trial < 200; ++trial) {
    Ray rays[8];
    make_packet(rng, trial % 2 == 0, rays);
    // set_all (a transpose and eight divisions at once) against set, lane by lane
    RayPacket8 p, each;
    const int filled = 1 + trial % 8;
    p.set_all(rays, filled);
    for (int k = 0; k < 8; ++k) each.set(k, rays[k < filled ? k : 0]);
    for (int k = 0; k < 8; ++k) {
      for (int a = 0; a < 3; ++a) {
        ASSERT_EQ(bits_of(p.org[a][k]), bits_of(each.org[a][k]));
        ASSERT_EQ(bits_of(p.inv[a][k]), bits_of(each.inv[a][k]));
      }
      ASSERT_EQ(bits_of(p.tmin[k]), bits_of(each.tmin[k]));
      ASSERT_EQ(bits_of(p.tmax[k]), bits_of(each.tmax[k]));
    }
    for (int k = 0; k < 8; ++k) p.set(k, rays[k]);
    const unsigned active = trial % 3 == 0 ? 0xffu : unsigned(rng() & 0xffu);
    for (const WideBvhNode& n : wide.nodes) {
      PacketSlabs simd, scalar;
      packet_slabs(n, p, active, simd);
      packet_slabs_scalar(n, p, active, scalar);
      for (int l = 0; l < 4; ++l) {
        ASSERT_EQ(simd.mask[l], scalar.mask[l]);
        const bool repeated = (l & 1) && !n.expanded(l >> 1);
        if (repeated) {
          ASSERT_EQ(simd.mask[l], 0u);
          continue;
        }
        for (int k = 0; k < 8; ++k) {
          ASSERT_EQ(bits_of(simd.near[l][k]), bits_of(scalar.near[l][k]));
          // Ray k alone: WideBvh::slabs's entry distance and enters() verdict.
          WideSlabs s;
          WideBvh::slabs(n, rays[k].org, safe_inverse(rays[k].dir), rays[k].tmin, s);
          ASSERT_EQ(bits_of(simd.near[l][k]), bits_of(s.lane_near[l]));
          const bool in = s.lane_near[l] <= std::min(s.lane_far[l], rays[k].tmax) * kSlabFarScale;
          ASSERT_EQ(bool(simd.mask[l] >> k & 1u), in && (active >> k & 1u));
          (in ? entered : skipped) += 1;
        }
      }
    }
  }
  EXPECT_GT(entered, 1000);
  EXPECT_GT(skipped, 1000);
}

TEST(ScenePackets, HitsAndOcclusionAreTheSingleRays) {
  SceneGeometry geo;
  add_packet_test_geometry(geo, 5);
  SceneAccel accel(std::move(geo));
  std::mt19937 rng(11);
  int hits = 0;
  for (int trial = 0; trial < 1500; ++trial) {
    Ray rays[8];
    make_packet(rng, trial % 3 != 0, rays);
    const int n = trial % 5 == 0 ? 1 + int(rng() % 8) : 8;
    const CullMode cull = trial % 2 ? CullMode::Auto : CullMode::Off;
    // The reference leaves (one triangle at a time) too: the packets call the same leaf test.
    accel.use_four_wide_leaves(trial % 7 != 3);
    expect_packet_is_single(accel, rays, n, cull, "packet " + std::to_string(trial), hits);
    if (HasFatalFailure()) return;
  }
  EXPECT_GT(hits, 3000);
}

TEST(ScenePackets, BuiltinScenesPrimaryAndShadowPackets) {
  const int w = 96, h = 72;
  for (const BuiltinSceneInfo& info : builtin_scenes()) {
    const Scene scene = builtin_scene(info.name);
    const SceneAccel accel(scene_geometry(scene));
    const PrimaryRays primary(camera_for(scene, w, h), w, h);
    std::vector<Ray> row0(w), row1(w);
    int hits = 0;
    for (int j = 0; j < h; j += 2) {
      primary.row(j, 0, w, row0.data());
      primary.row(j + 1, 0, w, row1.data());
      for (int i = 0; i < w; i += 4) {
        Ray packet[8];  // a 4 × 2 block of pixels, as the renderer traces them
        for (int k = 0; k < 4; ++k) {
          packet[k] = row0[std::size_t(i + k)];
          packet[4 + k] = row1[std::size_t(i + k)];
        }
        const std::string what = info.name + " block " + std::to_string(i) + "," + std::to_string(j);
        expect_packet_is_single(accel, packet, 8, CullMode::Auto, what, hits);
        if (HasFatalFailure()) return;
        // Shadow rays from the block's hits towards each light
        Ray hit_rays[8];
        Hit hit[8];
        for (int k = 0; k < 8; ++k) hit_rays[k] = packet[k];
        const unsigned found = accel.intersect8(hit_rays, hit, 8, CullMode::Auto);
        for (const Light& l : scene.lights) {
          Ray shadow[8];
          int m = 0;
          for (int k = 0; k < 8; ++k) {
            if (!(found >> k & 1u)) continue;
            const SurfacePoint sp = accel.surface(hit_rays[k], hit[k]);
            const Vec3f p = offset_ray_origin(sp.position, sp.front ? sp.geometric_normal : -sp.geometric_normal);
            const Vec3f to = to_float(l.type == LightType::Area ? l.area_center() : l.position);
            shadow[m++] = {p, to - p, 0.0f, 1.0f - 1e-4f};
          }
          const unsigned blocked = accel.occluded8(shadow, m), twin = accel.occluded8_scalar(shadow, m);
          for (int k = 0; k < m; ++k) {
            ASSERT_EQ(bool(blocked >> k & 1u), accel.occluded(shadow[k])) << what << " shadow " << k;
            ASSERT_EQ(bool(twin >> k & 1u), accel.occluded(shadow[k])) << what << " shadow " << k;
          }
        }
      }
    }
    EXPECT_GT(hits, 0) << info.name;
  }
}

}  // namespace
}  // namespace softgfx::trace
