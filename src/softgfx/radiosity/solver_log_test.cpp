// The radiosity solutions' iteration log (RadiosityOptions::keep_log): one row per sweep or
// shooting step, ending under the tolerance when converged, the unshot power falling step by step
// in progressive refinement, and the solution unchanged by keeping it.
#include <softgfx/radiosity/solver.h>

#include <gtest/gtest.h>

#include <softgfx/scene/builtin_scenes.h>

namespace softgfx::radiosity {
namespace {

RadiosityOptions coarse_cornell(Solver solver) {
  RadiosityOptions o;
  o.patches.patch_size = 150;
  o.hemicube_resolution = 32;
  o.solver = solver;
  o.tolerance = 1e-5;
  o.keep_log = true;
  return o;
}

TEST(RadiosityLog, GaussSeidelSweepsEndUnderTheTolerance) {
  const Scene cornell = builtin_scene("cornell");
  const RadiosityResult r = solve_radiosity(cornell, coarse_cornell(Solver::Full));
  ASSERT_TRUE(r.converged);
  ASSERT_EQ(r.log.size(), static_cast<std::size_t>(r.iterations));
  ASSERT_GE(r.log.size(), 2u);
  for (std::size_t k = 0; k < r.log.size(); ++k) {
    EXPECT_EQ(r.log[k].iteration, static_cast<int>(k) + 1);
    EXPECT_EQ(r.log[k].patch, -1);
    if (k + 1 < r.log.size()) {
      EXPECT_GT(r.log[k].residual, 1e-5) << "sweep " << k + 1 << " did not stop";
    }
  }
  EXPECT_LE(r.log.back().residual, 1e-5);
  // The first sweep starts from B = E: the light's radiosity is unchanged, the rest grows from 0,
  // so the change is positive and below the largest B.
  EXPECT_GT(r.log[0].change, 0);
  EXPECT_LE(r.log[0].residual, 1);
  RadiosityOptions quiet = coarse_cornell(Solver::Full);
  quiet.keep_log = false;
  const RadiosityResult same = solve_radiosity(cornell, quiet);
  EXPECT_TRUE(same.log.empty());
  EXPECT_EQ(same.radiosity, r.radiosity);
}

TEST(RadiosityLog, ProgressiveUnshotPowerFalls) {
  const Scene cornell = builtin_scene("cornell");
  const RadiosityResult r = solve_radiosity(cornell, coarse_cornell(Solver::Progressive));
  ASSERT_TRUE(r.converged);
  ASSERT_EQ(r.log.size(), static_cast<std::size_t>(r.iterations));
  ASSERT_GE(r.log.size(), 3u);
  // The emitted power Σ E A (all channels) is what the first step's shooter held plus the other
  // light patches' share; the unshot total starts below it and falls at every step (each step
  // removes the shot power and gives back at most ρ_max < 1 of it).
  double emitted = 0;
  for (const Patch& p : r.patches.patches) emitted += (p.emission.r + p.emission.g + p.emission.b) * p.area;
  EXPECT_LT(r.log[0].unshot, emitted);
  for (std::size_t k = 0; k < r.log.size(); ++k) {
    const RadiosityIteration& it = r.log[k];
    EXPECT_EQ(it.iteration, static_cast<int>(k) + 1);
    ASSERT_GE(it.patch, 0);
    ASSERT_LT(static_cast<std::size_t>(it.patch), r.patches.patches.size());
    EXPECT_GT(it.shot, 0);
    if (k > 0) {
      EXPECT_LT(it.unshot, r.log[k - 1].unshot) << "step " << k + 1;
      EXPECT_LE(it.shot, r.log[k - 1].unshot * (1 + 1e-12)) << "step " << k + 1 << ": shot more than was unshot";
    }
    // The residual is the largest one patch still holds, so at most the total.
    EXPECT_LE(it.residual * emitted, it.unshot * (1 + 1e-12)) << "step " << k + 1;
    if (k + 1 < r.log.size()) {
      EXPECT_GT(it.residual, 1e-5) << "step " << k + 1 << " did not stop";
    }
  }
  EXPECT_LE(r.log.back().residual, 1e-5);
  const TraceTable t = radiosity_log_table(r.log, Solver::Progressive, 1e-5);
  ASSERT_EQ(t.rows.size(), r.log.size());
  EXPECT_EQ(as_integer(t.at(0, "patch")), r.log[0].patch);
  EXPECT_EQ(as_real(t.at(1, "unshot")), r.log[1].unshot);
  EXPECT_FALSE(radiosity_log_table(r.log, Solver::Full, 1e-5).find_column("patch").has_value());
}

}  // namespace
}  // namespace softgfx::radiosity
