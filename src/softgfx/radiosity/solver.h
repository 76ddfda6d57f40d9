// The radiosity method (Goral, Torrance, Greenberg & Battaile 1984; Cohen & Greenberg 1985), as the
// notes set it out: for patches i with emission E_i and reflectance ρ_i,
//   B_i = E_i + ρ_i Σ_j F_ij B_j        (per colour channel),
// the form factors F_ij from a hemicube at each patch's centre (hemicube.h, with the other
// patches as occluders).  A hemicube at i gives the row F_i·; the factors into i, F_ji, are taken
// from those rows by reciprocity, F_ji = F_ij A_i / A_j, as progressive refinement must take them:
// both solutions then solve the same system, B_j = E_j + ρ_j Σ_i F_ij (A_i / A_j) B_i, and every
// patch's power is distributed by its own hemicube (Σ_j F_ij = 1 in an enclosure), so power is
// conserved to rounding whatever the hemicube's sampling error.  Two solutions:
//   full         the matrix, then Gauss–Seidel sweeps over the system until no B changes by more
//                than the tolerance (the system is diagonally dominant: ρ < 1);
//   progressive  progressive refinement (Cohen, Chen, Wallace & Greenberg, SIGGRAPH 1988): the patch
//                with the most unshot power ΔB_i A_i shoots it, B_j += ρ_j ΔB_i F_ij A_i / A_j
//                (reciprocity gives F_ji), needing one hemicube per step and no matrix; optionally
//                with their ambient term for display.
// Vertex radiosities are the mean of the patches around each vertex (the notes' interpolation for
// Gouraud display).  Invariants: results depend on the scene and options only (any thread count);
// in an enclosure, Σ_i A_i B_i (1 − ρ_i) = Σ_i A_i E_i.
#pragma once

#include <cstdint>
#include <span>
#include <string>
#include <vector>

#include <softgfx/color/color.h>
#include <softgfx/radiosity/patches.h>
#include <softgfx/scene/scene.h>
#include <softgfx/util/enum_names.h>
#include <softgfx/util/trace_table.h>

namespace softgfx {
class ThreadPool;
}

namespace softgfx::radiosity {

enum class Solver { Full, Progressive };
inline constexpr EnumName<Solver> kSolverNames[] = {{Solver::Full, "full"}, {Solver::Progressive, "progressive"}};
// "full" or "progressive"; anything else is an Error about the field `what`
// ("<what>: 'x' is not one of full, progressive").
Solver parse_solver(const std::string& text, const std::string& what = "solver");
const char* to_string(Solver s);

struct RadiosityOptions {
  PatchOptions patches;
  Solver solver = Solver::Full;
  int hemicube_resolution = 128;  // cells per side of each hemicube's top face
  // full: at most this many Gauss–Seidel sweeps; progressive: at most this many shooting steps.
  // 0 = until converged (full: at most 1000 sweeps; progressive: at most 50 steps per patch).
  int iterations = 0;
  // Converged: full, when no B changes by more than tolerance × the largest B in a sweep;
  // progressive, when the largest unshot power is below tolerance × the emitted power.
  double tolerance = 1e-4;
  bool ambient = false;  // progressive: add Cohen's ambient term to the displayed radiosities
  int threads = 0;       // 0 = all hardware threads
  std::size_t max_matrix_patches = 12000;  // full: the matrix is n² floats; more is an Error
  bool keep_log = false;  // record one RadiosityIteration per sweep or shooting step (a trace)
};

// One iteration of a solution, for its trace.  full (Gauss–Seidel): patch −1, shot and unshot 0,
// change the largest |ΔB| of the sweep, residual = change / the largest B (converged when it is
// at most the tolerance).  progressive: the patch that shot, the power it shot Σ_channels ΔB_s A_s,
// unshot the total unshot power Σ_j Σ_channels ΔB_j A_j after the step, residual = the largest
// unshot power of one patch after the step / the emitted power (the next step's stopping test).
struct RadiosityIteration {
  int iteration = 0;  // 1, 2, ...
  std::int64_t patch = -1;
  double shot = 0, unshot = 0;
  double change = 0;
  double residual = 0;
};

// The log as a trace table: full, the columns iteration, change, residual; progressive,
// iteration, patch, shot, unshot, residual.  Result: tolerance.
TraceTable radiosity_log_table(const std::vector<RadiosityIteration>& log, Solver solver, double tolerance);

struct RadiosityResult {
  PatchSet patches;
  std::vector<Color> radiosity;         // B per patch (plus the ambient term where asked)
  std::vector<Color> vertex_radiosity;  // per PatchSet vertex: the mean B of its patches
  Solver solver = Solver::Full;
  int iterations = 0;    // sweeps or shooting steps done
  bool converged = false;
  double form_factor_ms = 0, solve_ms = 0;
  std::vector<RadiosityIteration> log;  // with RadiosityOptions::keep_log: one per iteration
};

// Row i: the form factors F_ij from patch i (a hemicube at its centre) to every patch j, row-major
// n × n floats.  Rows are computed in parallel, each by its own hemicube (deterministic).
std::vector<float> form_factor_matrix(const PatchSet& set, int resolution, ThreadPool& pool);

// One row of that matrix (into `row`, resized to n): `polygons` are the patches' polygons in order
// (patch_polygons(set)), `cube` the hemicube to draw them into.
void form_factor_row(const PatchSet& set, std::span<const PatchPolygon> polygons, std::size_t i, Hemicube& cube,
                     std::vector<double>& row);
std::vector<PatchPolygon> patch_polygons(const PatchSet& set);

// The gathering matrix K_ji = F_ij A_i / A_j (row j: what patch j receives from each patch) from the
// hemicube rows F, transposed in place.
void gathering_matrix(const PatchSet& set, std::vector<float>& f);

// Gauss–Seidel on B_i = E_i + ρ_i Σ_j K_ij B_j for a row-major n × n matrix K (the raw hemicube
// rows F, or gathering_matrix(F)); returns the sweeps done, `converged` set when the tolerance was met.
// With `log`, one RadiosityIteration per sweep is appended to it.
int gauss_seidel(const PatchSet& set, const std::vector<float>& f, std::vector<Color>& b, int max_sweeps,
                 double tolerance, bool& converged, std::vector<RadiosityIteration>* log = nullptr);

// Patches, form factors, solution, vertex radiosities.
RadiosityResult solve_radiosity(const Scene& scene, const RadiosityOptions& options);

// The mean radiosity of the patches around each vertex.
std::vector<Color> vertex_radiosities(const PatchSet& set, const std::vector<Color>& b);

}  // namespace softgfx::radiosity
