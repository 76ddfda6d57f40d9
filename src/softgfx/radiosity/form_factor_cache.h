// The full solution's gathering matrix kept between solutions of scenes with the same geometry
// (a spectral render solves the same box once per group of wavelengths: only the reflectances
// and emissions differ).  Invariant: reused only for the same patch count and hemicube resolution.
#pragma once

#include <cstddef>
#include <vector>

#include <softgfx/radiosity/solver.h>

namespace softgfx::radiosity {

struct FormFactorCache {
  std::vector<float> gathering;  // K, row-major n × n (solver.h's gathering_matrix)
  std::size_t patches = 0;
  int resolution = 0;
};

// solve_radiosity with the full solver's matrix taken from `cache` when it holds one for these
// patches, else computed and stored there (form_factor_ms is then 0 on reuse).  The progressive
// solver computes its rows as it shoots and ignores the cache.
RadiosityResult solve_radiosity(const Scene& scene, const RadiosityOptions& options, FormFactorCache* cache);

}  // namespace softgfx::radiosity
