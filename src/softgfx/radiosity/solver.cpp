// The radiosity solutions (see solver.h): the hemicube matrix with Gauss–Seidel, and progressive
// refinement by shooting.
#include <softgfx/radiosity/solver.h>

#include <softgfx/radiosity/form_factor_cache.h>

#include <algorithm>
#include <chrono>
#include <cmath>

#include <softgfx/util/error.h>
#include <softgfx/util/parallel.h>
#include <softgfx/util/stopwatch.h>

namespace softgfx::radiosity {
namespace {


double channel(const Color& c, int k) { return k == 0 ? c.r : (k == 1 ? c.g : c.b); }
double& channel(Color& c, int k) { return k == 0 ? c.r : (k == 1 ? c.g : c.b); }

}  // namespace

Solver parse_solver(const std::string& text, const std::string& what) { return parse_enum(kSolverNames, text, what); }

const char* to_string(Solver s) { return enum_c_name(kSolverNames, s); }

std::vector<PatchPolygon> patch_polygons(const PatchSet& set) {
  std::vector<PatchPolygon> polys;
  polys.reserve(set.patches.size());
  for (const Patch& p : set.patches) {
    polys.push_back(p.polygon);
    polys.back().normal = p.normal;
  }
  return polys;
}

void form_factor_row(const PatchSet& set, std::span<const PatchPolygon> polygons, std::size_t i, Hemicube& cube,
                     std::vector<double>& row) {
  row.assign(set.patches.size(), 0.0);
  const Patch& p = set.patches[i];
  cube.gather(p.centre, p.normal, p.tangent, polygons, row, static_cast<std::int64_t>(i));
}

std::vector<float> form_factor_matrix(const PatchSet& set, int resolution, ThreadPool& pool) {
  const std::size_t n = set.patches.size();
  std::vector<float> f(n * n, 0.0f);
  const std::vector<PatchPolygon> polygons = patch_polygons(set);
  // One hemicube and one row buffer per worker; each row is written by the index that owns it.
  std::vector<Hemicube> cubes;
  cubes.reserve(static_cast<std::size_t>(pool.size()));
  for (int w = 0; w < pool.size(); ++w) cubes.emplace_back(resolution);
  std::vector<std::vector<double>> rows(static_cast<std::size_t>(pool.size()));
  pool.parallel_for(n, [&](std::size_t i, int worker) {
    std::vector<double>& row = rows[static_cast<std::size_t>(worker)];
    form_factor_row(set, polygons, i, cubes[static_cast<std::size_t>(worker)], row);
    for (std::size_t j = 0; j < n; ++j) f[i * n + j] = static_cast<float>(row[j]);
  });
  return f;
}

void gathering_matrix(const PatchSet& set, std::vector<float>& f) {
  const std::size_t n = set.patches.size();
  for (std::size_t i = 0; i < n; ++i) {
    for (std::size_t j = i + 1; j < n; ++j) {
      const double ai = set.patches[i].area, aj = set.patches[j].area;
      const float fij = f[i * n + j], fji = f[j * n + i];
      f[j * n + i] = static_cast<float>(fij * (ai / aj));
      f[i * n + j] = static_cast<float>(fji * (aj / ai));
    }
  }
}

int gauss_seidel(const PatchSet& set, const std::vector<float>& f, std::vector<Color>& b, int max_sweeps,
                 double tolerance, bool& converged, std::vector<RadiosityIteration>* log) {
  const std::size_t n = set.patches.size();
  converged = false;
  b.resize(n);
  for (std::size_t i = 0; i < n; ++i) b[i] = set.patches[i].emission;
  int sweep = 0;
  while (sweep < max_sweeps) {
    ++sweep;
    double change = 0, largest = 0;
    // B_i ← E_i + ρ_i Σ_j F_ij B_j, using the B_j already updated in this sweep (Gauss–Seidel).
    for (std::size_t i = 0; i < n; ++i) {
      const float* fi = f.data() + i * n;
      double r = 0, g = 0, bl = 0;
      for (std::size_t j = 0; j < n; ++j) {
        const double fij = fi[j];
        r += fij * b[j].r, g += fij * b[j].g, bl += fij * b[j].b;
      }
      const Patch& p = set.patches[i];
      const Color next = p.emission + p.reflectance * Color{r, g, bl};
      change = std::max({change, std::fabs(next.r - b[i].r), std::fabs(next.g - b[i].g), std::fabs(next.b - b[i].b)});
      largest = std::max(largest, next.max_component());
      b[i] = next;
    }
    if (log) {
      RadiosityIteration it;
      it.iteration = sweep;
      it.change = change;
      it.residual = largest > 0 ? change / largest : 0.0;
      log->push_back(it);
    }
    if (change <= tolerance * largest) {
      converged = true;
      break;
    }
  }
  return sweep;
}

TraceTable radiosity_log_table(const std::vector<RadiosityIteration>& log, Solver solver, double tolerance) {
  TraceTable t;
  t.algorithm = solver == Solver::Full ? "gauss-seidel" : "progressive refinement";
  t.columns.push_back({"iteration", solver == Solver::Full ? "the sweep, 1, 2, ..." : "the shooting step, 1, 2, ..."});
  if (solver == Solver::Full) {
    t.columns.push_back({"change", "the largest |B_new - B_old| of the sweep (any channel)"});
    t.columns.push_back({"residual", "change / the largest B: converged at or below the tolerance"});
  } else {
    t.columns.push_back({"patch", "the patch that shot: the most unshot power dB_i A_i"});
    t.columns.push_back({"shot", "the power it shot, (dB_r + dB_g + dB_b) A_i"});
    t.columns.push_back({"unshot", "the total unshot power of all patches after the step"});
    t.columns.push_back({"residual", "the largest unshot power of one patch / the emitted power: converged below the tolerance"});
  }
  for (const RadiosityIteration& it : log) {
    if (solver == Solver::Full)
      t.rows.push_back({static_cast<long long>(it.iteration), it.change, it.residual});
    else
      t.rows.push_back({static_cast<long long>(it.iteration), static_cast<long long>(it.patch), it.shot, it.unshot, it.residual});
  }
  t.results = {{"tolerance", tolerance}};
  return t;
}

std::vector<Color> vertex_radiosities(const PatchSet& set, const std::vector<Color>& b) {
  std::vector<Color> sum(set.vertices.size());
  std::vector<int> count(set.vertices.size(), 0);
  for (std::size_t i = 0; i < set.patches.size(); ++i) {
    const Patch& p = set.patches[i];
    for (int k = 0; k < p.polygon.count; ++k) {
      sum[p.corners[static_cast<std::size_t>(k)]] += b[i];
      ++count[p.corners[static_cast<std::size_t>(k)]];
    }
  }
  for (std::size_t v = 0; v < sum.size(); ++v)
    if (count[v] > 0) sum[v] = sum[v] / static_cast<double>(count[v]);
  return sum;
}

RadiosityResult solve_radiosity(const Scene& scene, const RadiosityOptions& options) {
  return solve_radiosity(scene, options, nullptr);
}

RadiosityResult solve_radiosity(const Scene& scene, const RadiosityOptions& options, FormFactorCache* cache) {
  RadiosityResult result;
  result.solver = options.solver;
  result.patches = make_patches(scene, options.patches);
  const PatchSet& set = result.patches;
  const std::size_t n = set.patches.size();
  ThreadPool pool(options.threads);
  std::vector<Color>& b = result.radiosity;

  if (options.solver == Solver::Full) {
    if (n > options.max_matrix_patches)
      fail("radiosity: " + std::to_string(n) + " patches are too many for the full solution's matrix (at most " +
           std::to_string(options.max_matrix_patches) + "; use a larger patch_size or the progressive solver)");
    SteadyClock::time_point t0 = SteadyClock::now();
    std::vector<float> own;
    const bool reuse = cache && cache->patches == n && cache->resolution == options.hemicube_resolution &&
                       cache->gathering.size() == n * n;
    if (!reuse) {
      own = form_factor_matrix(set, options.hemicube_resolution, pool);
      gathering_matrix(set, own);
      if (cache) {
        cache->gathering = std::move(own);
        cache->patches = n;
        cache->resolution = options.hemicube_resolution;
      }
    }
    const std::vector<float>& f = cache ? cache->gathering : own;
    result.form_factor_ms = ms_since(t0);
    t0 = SteadyClock::now();
    const int sweeps = options.iterations > 0 ? options.iterations : 1000;
    result.iterations =
        gauss_seidel(set, f, b, sweeps, options.tolerance, result.converged, options.keep_log ? &result.log : nullptr);
    result.solve_ms = ms_since(t0);
  } else {
    const SteadyClock::time_point t0 = SteadyClock::now();
    b.resize(n);
    std::vector<Color> unshot(n);
    double emitted = 0;
    for (std::size_t i = 0; i < n; ++i) {
      b[i] = unshot[i] = set.patches[i].emission;
      emitted += (unshot[i].r + unshot[i].g + unshot[i].b) * set.patches[i].area;
    }
    const std::vector<PatchPolygon> polygons = patch_polygons(set);
    Hemicube cube(options.hemicube_resolution);
    std::vector<double> row;
    const long long max_steps = options.iterations > 0 ? options.iterations : 50LL * static_cast<long long>(n);
    result.converged = emitted == 0;
    while (!result.converged && result.iterations < max_steps) {
      // The patch with the most unshot power shoots it (ties: the lowest index, deterministic).
      std::size_t s = 0;
      double most = -1;
      for (std::size_t i = 0; i < n; ++i) {
        const double power = (unshot[i].r + unshot[i].g + unshot[i].b) * set.patches[i].area;
        if (power > most) most = power, s = i;
      }
      if (most <= options.tolerance * emitted) {
        result.converged = true;
        break;
      }
      form_factor_row(set, polygons, s, cube, row);
      const Color shot = unshot[s];
      const double area_s = set.patches[s].area;
      unshot[s] = Color{};
      for (std::size_t j = 0; j < n; ++j) {
        if (row[j] == 0) continue;
        // ΔB_j = ρ_j ΔB_s F_sj A_s / A_j  (F_js by reciprocity).
        const Color received = set.patches[j].reflectance * shot * (row[j] * area_s / set.patches[j].area);
        b[j] += received;
        unshot[j] += received;
      }
      ++result.iterations;
      if (options.keep_log) {
        // The trace: what was shot, and the unshot power left (the next step's stopping test).
        RadiosityIteration it;
        it.iteration = result.iterations;
        it.patch = static_cast<std::int64_t>(s);
        it.shot = most;
        double largest = 0;
        for (std::size_t i = 0; i < n; ++i) {
          const double power = (unshot[i].r + unshot[i].g + unshot[i].b) * set.patches[i].area;
          it.unshot += power;
          largest = std::max(largest, power);
        }
        it.residual = largest / emitted;
        result.log.push_back(it);
      }
    }
    if (options.ambient) {
      // Cohen et al.'s ambient term: the unshot radiosity, spread as if reflected uniformly,
      // R = 1/(1 − ρ_avg), ambient = R · Σ ΔB_j A_j / Σ A_j, shown as ρ_j · ambient on each patch.
      double total_area = 0;
      Color rho_avg, unshot_avg;
      for (std::size_t j = 0; j < n; ++j) {
        total_area += set.patches[j].area;
        rho_avg += set.patches[j].reflectance * set.patches[j].area;
        unshot_avg += unshot[j] * set.patches[j].area;
      }
      if (total_area > 0) {
        for (int k = 0; k < 3; ++k) {
          const double rho = channel(rho_avg, k) / total_area;
          const double ambient = channel(unshot_avg, k) / total_area / (1 - rho);
          for (std::size_t j = 0; j < n; ++j) channel(b[j], k) += channel(set.patches[j].reflectance, k) * ambient;
        }
      }
    }
    result.solve_ms = ms_since(t0);
  }
  result.vertex_radiosity = vertex_radiosities(set, b);
  return result;
}

}  // namespace softgfx::radiosity
