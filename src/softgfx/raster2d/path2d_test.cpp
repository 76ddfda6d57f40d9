// The allocation-free twins of the path operations (transform_into, flatten_reuse) against the
// plain ones (transformed, flatten) on seeded random paths: the same commands, the same polylines,
// the same errors, whatever the reused buffers held before.
#include <softgfx/raster2d/path2d.h>

#include <gtest/gtest.h>

#include <random>
#include <string>

#include <softgfx/util/error.h>

namespace softgfx {
namespace {

// A random path mixing every command, repeated points, lone moves and closes without a move.
Path2 random_path(std::mt19937& rng) {
  std::uniform_real_distribution<double> coord(-50, 150);
  std::uniform_int_distribution<int> op(0, 9), count(0, 12);
  Path2 p;
  const int n = count(rng);
  Vec2 last{};
  for (int i = 0; i < n; ++i) {
    const Vec2 q{std::round(coord(rng)), coord(rng)};
    switch (op(rng)) {
      case 0: case 1: p.move_to(q); break;
      case 2: case 3: case 4: p.line_to(q); break;
      case 5: p.line_to(last); break;  // a repeated point
      case 6: p.quad_to({coord(rng), coord(rng)}, q); break;
      case 7: p.cubic_to({coord(rng), coord(rng)}, {coord(rng), coord(rng)}, q); break;
      default: p.close(); break;
    }
    last = q;
  }
  return p;
}

TEST(Path2, TransformIntoMatchesTransformed) {
  std::mt19937 rng(7);
  Path2 reused = random_path(rng);  // dirty storage to start from
  for (int t = 0; t < 500; ++t) {
    const Path2 p = random_path(rng);
    const Mat3 m = translate2d(3.25, -7) * rotate2d(static_cast<double>(t)) * scale2d(1.5, -0.75);
    const Path2 want = p.transformed(m);
    p.transform_into(m, reused);
    ASSERT_EQ(reused.size(), want.size()) << "path " << t;
    for (std::size_t i = 0; i < want.size(); ++i) {
      EXPECT_EQ(reused.commands()[i].op, want.commands()[i].op) << "path " << t << " command " << i;
      for (int k = 0; k < 3; ++k) EXPECT_EQ(reused.commands()[i].p[k], want.commands()[i].p[k]) << "path " << t;
    }
    EXPECT_EQ(reused.current(), want.current());
    EXPECT_EQ(reused.has_current(), want.has_current());
  }
}

TEST(Path2, FlattenReuseMatchesFlatten) {
  std::mt19937 rng(11);
  std::vector<Polyline> pool;
  for (int t = 0; t < 2000; ++t) {
    const Path2 p = random_path(rng);
    FlattenOptions o;
    o.tolerance = t % 3 == 0 ? 0.05 : 0.4;
    o.cull = t % 2 == 0;
    o.view = {0, 0, 100, 100};
    std::vector<Polyline> want;
    flatten(p, o, want);
    const std::size_t n = flatten_reuse(p, o, pool);
    ASSERT_EQ(n, want.size()) << "path " << t;
    ASSERT_GE(pool.size(), n);
    for (std::size_t i = 0; i < n; ++i) {
      EXPECT_EQ(pool[i].closed, want[i].closed) << "path " << t << " polyline " << i;
      EXPECT_EQ(pool[i].points, want[i].points) << "path " << t << " polyline " << i;
    }
  }
}

TEST(Path2, FlattenReuseFailsWhereFlattenFails) {
  std::mt19937 rng(5);
  std::vector<Polyline> pool;
  int failures = 0;
  for (int t = 0; t < 1000; ++t) {
    const Path2 p = random_path(rng);
    FlattenOptions o;
    o.tolerance = 0.1;
    o.max_points = static_cast<std::size_t>(t % 40);
    std::string want, got;
    try {
      std::vector<Polyline> out;
      flatten(p, o, out);
    } catch (const Error& e) {
      want = e.what();
    }
    try {
      flatten_reuse(p, o, pool);
    } catch (const Error& e) {
      got = e.what();
    }
    EXPECT_EQ(got, want) << "path " << t;
    failures += want.empty() ? 0 : 1;
  }
  EXPECT_GT(failures, 100);  // the budget is really exceeded in many cases
}

}  // namespace
}  // namespace softgfx
