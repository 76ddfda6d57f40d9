#include <softgfx/radiosity/solver.h>

#include <cmath>

#include <gtest/gtest.h>
#include <softgfx/util/detail/enum_names_test_util.h>
#include <softgfx/util/error.h>

#include <softgfx/radiosity/display.h>
#include <softgfx/scene/builtin_scenes.h>
#include <softgfx/util/parallel.h>

namespace softgfx::radiosity {
namespace {

SceneObject quad_object(const QuadShape& q) {
  SceneObject o;
  o.shape = q;
  o.name = "quad";
  return o;
}

// The inside of the unit cube: six quads facing inward, one white material.
Scene white_box(double reflectance) {
  Scene s;
  Material m;
  m.name = "white";
  m.color = Color::gray(reflectance);
  s.add_material(m);
  const Vec3 x{1, 0, 0}, y{0, 1, 0}, z{0, 0, 1}, o{0, 0, 0};
  const QuadShape faces[6] = {{o, z, x}, {y, x, z}, {o, y, z}, {x, z, y}, {o, x, y}, {z, y, x}};
  for (const QuadShape& q : faces) s.objects.push_back(quad_object(q));
  return s;
}

TEST(Patches, GridsAndTheAreaLightsPower) {
  Scene s = white_box(0.5);
  Light area;
  area.type = LightType::Area;
  area.corner = {0.25, 0.99, 0.25};
  area.edge1 = {0.5, 0, 0};
  area.edge2 = {0, 0, 0.5};  // (0.5,0,0) × (0,0,0.5) faces −y, down into the box
  area.color = {2, 1, 0.5};
  s.lights.push_back(area);
  PatchOptions po;
  po.patch_size = 0.25;
  const PatchSet set = make_patches(s, po);
  ASSERT_EQ(set.patches.size(), 6u * 16u + 4u);
  double area_sum = 0;
  Color power;
  for (const Patch& p : set.patches) {
    area_sum += p.area;
    power += p.emission * p.area;
    if (p.object != kLightPatch) {
      EXPECT_NEAR(p.area, 1.0 / 16, 1e-15);
      EXPECT_NEAR(p.reflectance.g, 0.5, 1e-15);
      // Every box patch faces the cube's centre.
      EXPECT_GT(dot(p.normal, Vec3{0.5, 0.5, 0.5} - p.centre), 0);
    } else {
      EXPECT_NEAR(p.normal.y, -1, 1e-15);
    }
  }
  EXPECT_NEAR(area_sum, 6 + 0.25, 1e-12);
  EXPECT_NEAR(power.r, 2, 1e-12);  // the light's colour is its total power
  EXPECT_NEAR(power.g, 1, 1e-12);
  EXPECT_NEAR(power.b, 0.5, 1e-12);
  // Welded corners: a 4 × 4 grid has 25 corners per face, faces do not share them.
  EXPECT_EQ(set.vertices.size(), 6u * 25u + 9u);
}

struct BoxSystem {
  PatchSet set;
  std::vector<float> f;
};

BoxSystem box_system(double reflectance, int resolution) {
  PatchOptions po;
  po.patch_size = 0.25;
  BoxSystem b{make_patches(white_box(reflectance), po), {}};
  ThreadPool pool(2);
  b.f = form_factor_matrix(b.set, resolution, pool);
  return b;
}

TEST(Radiosity, UniformEnclosureGivesEOverOneMinusRho) {
  const double rho = 0.6, e = 2.0;
  BoxSystem b = box_system(rho, 64);
  const std::size_t n = b.set.patches.size();
  // A closed box: every hemicube cell sees some patch, so each row sums to 1.
  for (std::size_t i = 0; i < n; ++i) {
    double sum = 0;
    for (std::size_t j = 0; j < n; ++j) sum += b.f[i * n + j];
    EXPECT_NEAR(sum, 1.0, 1e-5) << "row " << i;
    EXPECT_EQ(b.f[i * n + i], 0.0f) << "patch " << i << " sees itself";
  }
  for (Patch& p : b.set.patches) p.emission = Color::gray(e);
  std::vector<Color> bsol;
  bool converged = false;
  gauss_seidel(b.set, b.f, bsol, 1000, 1e-12, converged);
  EXPECT_TRUE(converged);
  for (std::size_t i = 0; i < n; ++i) EXPECT_NEAR(bsol[i].r, e / (1 - rho), 1e-4) << "patch " << i;
  // With the factors into each patch taken by reciprocity (what the solvers use), the mean is exact
  // and each patch within the hemicube's column-sum error.
  gathering_matrix(b.set, b.f);
  gauss_seidel(b.set, b.f, bsol, 1000, 1e-12, converged);
  double mean = 0;
  for (std::size_t i = 0; i < n; ++i) {
    mean += bsol[i].r / static_cast<double>(n);
    EXPECT_NEAR(bsol[i].r, e / (1 - rho), 0.05 * e / (1 - rho)) << "patch " << i;
  }
  EXPECT_NEAR(mean, e / (1 - rho), 1e-5);
}

TEST(Radiosity, OneEmitterConservesEnergy) {
  // Power balance of an enclosure: Σ A_i B_i (1 − ρ) = Σ A_i E_i.  Each patch's power is spread by
  // its own hemicube row, which sums to 1 in a closed box, so the balance holds to rounding.
  const double rho = 0.7;
  BoxSystem b = box_system(rho, 128);
  gathering_matrix(b.set, b.f);
  b.set.patches[5].emission = Color{16, 8, 4};
  std::vector<Color> bsol;
  bool converged = false;
  gauss_seidel(b.set, b.f, bsol, 1000, 1e-10, converged);
  ASSERT_TRUE(converged);
  Color out;
  for (std::size_t i = 0; i < bsol.size(); ++i) out += bsol[i] * (b.set.patches[i].area * (1 - rho));
  const double emitted = 16.0 / 16;  // E · A of the one patch
  EXPECT_NEAR(out.r, emitted, 1e-5 * emitted);
  EXPECT_NEAR(out.g, emitted / 2, 1e-5 * emitted);
  EXPECT_NEAR(out.b / out.r, 0.25, 1e-9);  // channels are independent, linear in E
}

TEST(Radiosity, MatrixRowsAreReciprocal) {
  BoxSystem b = box_system(0.5, 256);
  const std::size_t n = b.set.patches.size();
  int checked = 0;
  for (std::size_t i = 0; i < n; ++i)
    for (std::size_t j = 0; j < n; ++j) {
      // Patches further apart than two patch sizes: there the centre's hemicube stands for the patch.
      if (length(b.set.patches[i].centre - b.set.patches[j].centre) < 1.0) continue;
      const double aij = b.set.patches[i].area * b.f[i * n + j], aji = b.set.patches[j].area * b.f[j * n + i];
      if (aij == 0 && aji == 0) continue;
      EXPECT_NEAR(aij, aji, 0.1 * std::max(aij, aji) + 2e-6) << "patches " << i << ", " << j;
      ++checked;
    }
  EXPECT_GT(checked, 1000);
}

RadiosityOptions small_cornell(Solver solver, int threads) {
  RadiosityOptions o;
  o.patches.patch_size = 120;
  o.hemicube_resolution = 48;
  o.solver = solver;
  o.tolerance = 1e-7;
  o.threads = threads;
  return o;
}

TEST(Radiosity, FullAndProgressiveConvergeToTheSameSolution) {
  const Scene cornell = builtin_scene("cornell");
  const RadiosityResult full = solve_radiosity(cornell, small_cornell(Solver::Full, 0));
  const RadiosityResult prog = solve_radiosity(cornell, small_cornell(Solver::Progressive, 0));
  ASSERT_TRUE(full.converged);
  ASSERT_TRUE(prog.converged);
  ASSERT_EQ(full.radiosity.size(), prog.radiosity.size());
  double largest = 0;  // of the lit surfaces (the light's own E is far larger)
  for (std::size_t i = 0; i < full.radiosity.size(); ++i)
    if (full.patches.patches[i].object != kLightPatch) largest = std::max(largest, full.radiosity[i].max_component());
  for (std::size_t i = 0; i < full.radiosity.size(); ++i) {
    EXPECT_NEAR(full.radiosity[i].r, prog.radiosity[i].r, 1e-5 * largest) << "patch " << i;
    EXPECT_NEAR(full.radiosity[i].g, prog.radiosity[i].g, 1e-5 * largest) << "patch " << i;
    EXPECT_NEAR(full.radiosity[i].b, prog.radiosity[i].b, 1e-5 * largest) << "patch " << i;
  }
  // Stopped early, progressive refinement is still below the solution everywhere (it only adds
  // light), and the ambient term brings the mean closer.
  RadiosityOptions few = small_cornell(Solver::Progressive, 0);
  few.iterations = 20;
  const RadiosityResult early = solve_radiosity(cornell, few);
  few.ambient = true;
  const RadiosityResult early_ambient = solve_radiosity(cornell, few);
  double sum_full = 0, sum_early = 0, sum_ambient = 0;
  for (std::size_t i = 0; i < full.radiosity.size(); ++i) {
    EXPECT_LE(early.radiosity[i].g, full.radiosity[i].g + 1e-12) << "patch " << i;
    const double a = full.patches.patches[i].area;
    sum_full += a * full.radiosity[i].g, sum_early += a * early.radiosity[i].g, sum_ambient += a * early_ambient.radiosity[i].g;
  }
  EXPECT_LT(sum_early, sum_full);
  EXPECT_LT(std::fabs(sum_ambient - sum_full), std::fabs(sum_early - sum_full));
}

TEST(Radiosity, DeterministicForAnyThreadCount) {
  const Scene cornell = builtin_scene("cornell");
  const RadiosityResult one = solve_radiosity(cornell, small_cornell(Solver::Full, 1));
  const RadiosityResult two = solve_radiosity(cornell, small_cornell(Solver::Full, 2));
  ASSERT_EQ(one.radiosity.size(), two.radiosity.size());
  for (std::size_t i = 0; i < one.radiosity.size(); ++i) EXPECT_EQ(one.radiosity[i], two.radiosity[i]) << "patch " << i;
}

TEST(Radiosity, ColourBleedsFromTheWalls) {
  const Scene cornell = builtin_scene("cornell");
  const RadiosityResult r = solve_radiosity(cornell, small_cornell(Solver::Full, 0));
  // The floor (object 0) next to the red wall (x ≈ 550) is redder than next to the green one (x ≈ 0).
  double red_side = 0, green_side = 0;
  for (std::size_t i = 0; i < r.patches.patches.size(); ++i) {
    const Patch& p = r.patches.patches[i];
    if (p.object != 0) continue;
    const double ratio = r.radiosity[i].r / r.radiosity[i].g;
    if (p.centre.x > 450) red_side = std::max(red_side, ratio);
    if (p.centre.x < 100) green_side = std::max(green_side, ratio);
  }
  EXPECT_GT(red_side, 1.1 * green_side);
}

TEST(Radiosity, VertexRadiosityIsTheMeanOfTheAdjacentPatches) {
  Scene s;
  s.add_material(Material{});
  s.objects.push_back(quad_object(QuadShape{{0, 0, 0}, {2, 0, 0}, {0, 0, -1}}));  // 2 × 1: two unit patches
  PatchOptions po;
  po.patch_size = 1;
  const PatchSet set = make_patches(s, po);
  ASSERT_EQ(set.patches.size(), 2u);
  ASSERT_EQ(set.vertices.size(), 6u);
  const std::vector<Color> v = vertex_radiosities(set, {Color::gray(1), Color::gray(3)});
  for (std::size_t k = 0; k < set.vertices.size(); ++k) {
    const double x = set.vertices[k].x;
    const double expected = x < 0.5 ? 1 : (x < 1.5 ? 2 : 3);
    EXPECT_DOUBLE_EQ(v[k].r, expected) << "vertex at x = " << x;
  }
}

TEST(RadiosityDisplay, GouraudInterpolatesTheVertexRadiosities) {
  // One quad filling the view, its two patches at B = 0.2 and 0.6: the shared edge shows the mean.
  Scene s;
  s.add_material(Material{});
  s.objects.push_back(quad_object(QuadShape{{-2, -1, 0}, {4, 0, 0}, {0, 2, 0}}));  // faces +z, toward the eye
  s.camera.eye = {0, 0, 5};
  s.camera.target = {0, 0, 0};
  s.image.width = 64;
  s.image.height = 32;
  PatchOptions po;
  po.patch_size = 2;
  RadiosityResult r;
  r.patches = make_patches(s, po);
  ASSERT_EQ(r.patches.patches.size(), 2u);
  const bool left_first = r.patches.patches[0].centre.x < 0;
  r.radiosity = {Color::gray(left_first ? 0.2 : 0.6), Color::gray(left_first ? 0.6 : 0.2)};
  r.vertex_radiosity = vertex_radiosities(r.patches, r.radiosity);
  const Scene display = display_scene(s, r, 1.0);
  RasterOptions ro;
  ro.shading = ShadingMode::Gouraud;
  ro.shadows = false;
  const RasterFrame frame = render_raster(display, ro);
  // Along the middle row intensity rises from left to right, ≈ 0.4 at the centre.
  const int y = 16;
  float previous = -1;
  for (int x = 20; x < 44; ++x) {  // inside the quad (x ∈ [−2, 2] spans pixels 17 … 46)
    const float g = frame.color.at(x, y).g;
    EXPECT_GE(g, previous - 1e-6f) << "pixel " << x << "," << y;
    previous = g;
  }
  EXPECT_NEAR(frame.color.at(32, y).g, 0.4, 0.02);
}

TEST(Radiosity, SolverNameTableRoundTrips) {
  testing::expect_name_table_round_trips(kSolverNames, {Solver::Full, Solver::Progressive},
                                         [](const std::string& t) { return parse_solver(t); },
                                         [](Solver s) { return to_string(s); });
  try {
    parse_solver("jacobi");
    FAIL() << "no error";
  } catch (const Error& e) {
    EXPECT_EQ(e.field(), "solver");
    EXPECT_STREQ(e.what(), "solver: 'jacobi' is not one of full, progressive");
  }
}
}  // namespace
}  // namespace softgfx::radiosity
