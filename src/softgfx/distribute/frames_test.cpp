// The turntable and the frame farm: the orbit's cameras by hand (R_y of the notes), frame paths,
// every item of the farm worked once whatever the rank count, the agreement before the work, and
// frames rendered on 1 … 4 ranks equal to render_scene of the turned scene.
#include <softgfx/distribute/frames.h>

#include <cstring>
#include <mutex>

#include <gtest/gtest.h>

#include <softgfx/distribute/thread_world.h>
#include <softgfx/distribute/work_farm.h>
#include <softgfx/scene/scene_json.h>
#include <softgfx/util/error.h>
#include "softgfx_test_paths.h"  // SOFTGFX_SOURCE_DIR, SOFTGFX_TEST_BINARY

namespace softgfx::distribute {
namespace {

TEST(Orbit, TurnsTheEyeAndUpAboutTheVerticalThroughTheTarget) {
  Scene s;
  s.camera.eye = {1, 2, 5};
  s.camera.target = {1, 0, 1};
  s.camera.up = {1, 1, 0};
  // 90°: R_y maps (x, z) to (z, −x); eye − target = (0, 2, 4) → (4, 2, 0), up (1, 1, 0) → (0, 1, −1).
  const Scene t = orbit_scene(s, 90);
  EXPECT_NEAR(t.camera.eye.x, 5, 1e-12);
  EXPECT_NEAR(t.camera.eye.y, 2, 1e-12);
  EXPECT_NEAR(t.camera.eye.z, 1, 1e-12);
  EXPECT_NEAR(t.camera.up.x, 0, 1e-12);
  EXPECT_NEAR(t.camera.up.z, -1, 1e-12);
  EXPECT_EQ(t.camera.target, s.camera.target);
  EXPECT_DOUBLE_EQ(orbit_angle(3, 8, 360), 135);
}

TEST(Orbit, FramePathsHoldOneNumber) {
  EXPECT_EQ(frame_path("out_%04d.png", 7), "out_0007.png");
  EXPECT_EQ(frame_path("f%d.pfm", 12), "f12.pfm");
  EXPECT_EQ(frame_path("a%%b%3d.png", 5), "a%b  5.png");
  EXPECT_THROW(frame_path("out.png", 1), Error);
  EXPECT_THROW(frame_path("%d_%d.png", 1), Error);
  EXPECT_THROW(frame_path("%s.png", 1), Error);
}

TEST(WorkFarm, EveryItemIsWorkedOnceForAnyRankCount) {
  for (int k = 1; k <= 4; ++k)
    for (const int count : {0, 1, 3, 10}) {
      std::vector<int> seen(static_cast<std::size_t>(count), 0);
      std::vector<int> done_by(static_cast<std::size_t>(k), 0);
      std::mutex m;
      run_ranks(k, [&](Communicator& c) {
        FarmStats st;
        run_farm(
            c, count,
            [&](int item) {
              BytesWriter w;
              w.put<int>(item * item);
              return w.take();
            },
            [&](int item, Bytes b) {
              BytesReader r(b);
              EXPECT_EQ(r.get<int>(), item * item);
              ++seen[static_cast<std::size_t>(item)];
            },
            &st);
        std::lock_guard lock(m);
        done_by[static_cast<std::size_t>(c.rank())] = st.items;
      });
      for (int s : seen) EXPECT_EQ(s, 1) << k << " ranks, " << count << " items";
      int total = 0;
      for (int d : done_by) total += d;
      EXPECT_EQ(total, count);
    }
}

TEST(WorkFarm, AgreementReportsTheFirstFailureOrOtherArgumentsToEveryRank) {
  std::vector<std::optional<RankFailure>> verdict(3);
  run_ranks(3, [&](Communicator& c) {
    std::optional<RankFailure> mine;
    if (c.rank() == 2) mine = RankFailure{2, "cannot read 'x.json'", 1};
    verdict[static_cast<std::size_t>(c.rank())] = agree_ready(c, mine, 42);
  });
  for (const auto& v : verdict) {
    ASSERT_TRUE(v.has_value());
    EXPECT_EQ(v->rank, 2);
    EXPECT_EQ(v->message, "cannot read 'x.json'");
    EXPECT_EQ(v->exit_status, 1);
  }
  run_ranks(3, [&](Communicator& c) {
    verdict[static_cast<std::size_t>(c.rank())] = agree_ready(c, std::nullopt, c.rank() == 1 ? 7 : 42);
  });
  ASSERT_TRUE(verdict[2].has_value());
  EXPECT_EQ(verdict[2]->message, "started with other arguments than rank 0");
  run_ranks(2, [&](Communicator& c) { EXPECT_FALSE(agree_ready(c, std::nullopt, 5).has_value()); });
}

TEST(RenderFrames, FramesOnAnyRankCountAreTheTurnedScenesRenders) {
  const Scene scene = load_scene(std::string(SOFTGFX_SOURCE_DIR) + "/docs/scenes/depth-ties.json").scene;
  RenderOptions o;
  o.keep_depth = true;
  const int n = 3;
  std::vector<RenderResult> one;
  for (int i = 0; i < n; ++i) one.push_back(render_scene(orbit_scene(scene, orbit_angle(i, n, 60)), o));
  for (int k = 1; k <= 4; ++k) {
    std::vector<int> seen(n, 0);
    run_ranks(k, [&](Communicator& c) {
      render_frames(c, scene, o, n, 60, [&](int f, RenderResult& r) {
        const RenderResult& e = one[static_cast<std::size_t>(f)];
        ++seen[static_cast<std::size_t>(f)];
        ASSERT_EQ(r.color.width(), e.color.width());
        EXPECT_EQ(std::memcmp(r.color.row(0), e.color.row(0), sizeof(Rgba) * 48 * 40), 0) << "frame " << f << ", " << k << " ranks";
        EXPECT_EQ(r.depth.size(), e.depth.size());
        EXPECT_EQ(std::memcmp(r.depth.data(), e.depth.data(), r.depth.size() * sizeof(float)), 0);
      });
    });
    for (int s : seen) EXPECT_EQ(s, 1);
  }
  // The frames differ: the camera turned (the quads are seen ever more edge-on).
  EXPECT_NE(std::memcmp(one[0].color.row(0), one[2].color.row(0), sizeof(Rgba) * 48 * 40), 0);
}

}  // namespace
}  // namespace softgfx::distribute
