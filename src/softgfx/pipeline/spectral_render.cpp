// Spectral rendering as a sum of RGB renders at a few wavelengths each (spectral_render.h).
#include <softgfx/pipeline/spectral_render.h>

#include <algorithm>
#include <chrono>
#include <string>

#include <softgfx/color/spectral_sampling.h>
#include <softgfx/pipeline/radiosity_render.h>
#include <softgfx/radiosity/display.h>
#include <softgfx/radiosity/form_factor_cache.h>
#include <softgfx/scene/spectral_scene.h>
#include <softgfx/util/error.h>

namespace softgfx {
namespace {

using SpectralClock = std::chrono::steady_clock;
double spectral_ms_since(SpectralClock::time_point t0) {
  return std::chrono::duration<double, std::milli>(SpectralClock::now() - t0).count();
}

// The wavelengths of each render: consecutive groups of up to `per_render`.
struct SpectralPass {
  std::size_t first = 0, count = 0;  // into WavelengthSamples
};
std::vector<SpectralPass> spectral_passes(std::size_t n, std::size_t per_render) {
  std::vector<SpectralPass> out;
  for (std::size_t k = 0; k < n; k += per_render) out.push_back({k, std::min(per_render, n - k)});
  return out;
}

// Σ over the pass's channels of value · weight (one wavelength: the red channel holds it).
Color pass_rgb(const Rgba& px, const WavelengthSamples& w, const SpectralPass& p) {
  const float v[3] = {px.r, px.g, px.b};
  Color sum;
  for (std::size_t c = 0; c < p.count; ++c) sum += w.weight[p.first + c] * double(v[c]);
  return sum;
}

// Adds a pass's image into the spectral sum (the first pass sets the size, alpha and figures).
void add_spectral_pass(RenderResult& out, std::vector<Color>& sum, RenderResult&& pass, const WavelengthSamples& w,
                const SpectralPass& p, bool first) {
  if (first) {
    out = std::move(pass);
    sum.assign(out.color.pixels().size(), Color{});
    for (std::size_t i = 0; i < sum.size(); ++i) sum[i] += pass_rgb(out.color.pixels()[i], w, p);
    return;
  }
  const std::vector<Rgba>& px = pass.color.pixels();
  for (std::size_t i = 0; i < px.size(); ++i) sum[i] += pass_rgb(px[i], w, p);
  out.build_ms += pass.build_ms;
  out.raytrace.primary_rays += pass.raytrace.primary_rays;
  out.raytrace.shadow_rays += pass.raytrace.shadow_rays;
  out.raytrace.secondary_rays += pass.raytrace.secondary_rays;
  out.raster.fragments += pass.raster.fragments;
  for (std::size_t r = 0; r < out.render_ms.size() && r < pass.render_ms.size(); ++r) out.render_ms[r] += pass.render_ms[r];
}

double spectral_median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  const std::size_t n = v.size();
  return n == 0 ? 0.0 : (n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]));
}

}  // namespace

RenderResult render_spectral(const Scene& scene, const SceneSpectra& spectra, const RenderOptions& options, int samples,
                             const RenderProgress& progress) {
  validate_render_options(options);
  if (options.method == RenderMethod::Wireframe) return render_scene(scene, options, progress);
  // An image to draw into holds RGB, not the radiance of a few wavelengths.
  if (options.method == RenderMethod::Raster && (options.raster.color_in || options.raster.depth_in))
    fail_field("spectral", "a spectral render cannot draw into an earlier image (color_in, depth_in)");
  const SpectralClock::time_point t0 = SpectralClock::now();
  const WavelengthSamples w = stratified_wavelengths(samples);
  const SpectralScene spectral(scene, spectra);
  const double fit_ms = spectral_ms_since(t0);
  // Refracted rays go their own way per wavelength only where the ray tracer follows them.
  const bool traced = options.method == RenderMethod::Raytrace ||
                      (options.method == RenderMethod::Radiosity && options.radiosity.display == RadiosityDisplay::Raytrace);
  const std::vector<SpectralPass> passes = spectral_passes(w.nm.size(), traced && spectral.disperses() ? 1 : 3);
  const RenderOptions& one = options;
  const std::size_t units = render_progress_units(scene, options);
  std::size_t sent = 0;
  auto report = [&](std::size_t done) {
    const std::size_t to = units * done / passes.size();
    if (progress && to > sent) progress(to - sent);
    sent = to;
  };
  auto scene_of = [&](const SpectralPass& p) {
    return spectral.at(std::span<const double>(w.nm.data() + p.first, p.count));
  };

  RenderResult out;
  std::vector<Color> sum;
  if (options.method == RenderMethod::Radiosity) {
    // Every wavelength's solution first: the automatic exposure is that of their sRGB sum.
    radiosity::RadiosityOptions opt = options.radiosity.solve;
    opt.threads = options.threads;
    std::vector<Scene> scenes;
    std::vector<radiosity::RadiosityResult> results;
    radiosity::FormFactorCache form_factors;  // one geometry: the form factors once
    const SpectralClock::time_point t1 = SpectralClock::now();
    for (const SpectralPass& p : passes) {
      scenes.push_back(scene_of(p));
      results.push_back(radiosity::solve_radiosity(scenes.back(), opt, &form_factors));
    }
    double exposure = options.radiosity.exposure;
    if (exposure <= 0) {
      radiosity::RadiosityResult rgb = results.front();
      for (std::size_t i = 0; i < rgb.radiosity.size(); ++i) {
        Color b;
        for (std::size_t k = 0; k < passes.size(); ++k) {
          const Color& v = results[k].radiosity[i];
          b += pass_rgb(Rgba{float(v.r), float(v.g), float(v.b), 1}, w, passes[k]);
        }
        rgb.radiosity[i] = b;
      }
      exposure = radiosity::automatic_exposure(rgb, scene.objects.size());
    }
    const double solve_ms = spectral_ms_since(t1);
    for (std::size_t k = 0; k < passes.size(); ++k) {
      add_spectral_pass(out, sum, render_radiosity_display(scenes[k], results[k], exposure, one), w, passes[k], k == 0);
      report(k + 1);
    }
    out.build_ms += solve_ms;
    out.radiosity->exposure = exposure;
    if (!options.rows.whole()) {
      // Radiosity shows the whole image: the rows are cut out of it, as render_scene does.
      const int begin = options.rows.begin, end = options.rows.last(out.color.height());
      if (begin < 0 || begin >= end || end > out.color.height())
        fail_field("rows", std::to_string(begin) + ".." + std::to_string(end) + " is not a range of rows of an image " +
                               std::to_string(out.color.height()) + " high");
      Image part(out.color.width(), end - begin);
      std::vector<Color> part_sum;
      for (int j = begin; j < end; ++j) {
        std::copy(out.color.row(j), out.color.row(j) + out.color.width(), part.row(j - begin));
        part_sum.insert(part_sum.end(), sum.begin() + std::ptrdiff_t(j) * out.color.width(),
                        sum.begin() + std::ptrdiff_t(j + 1) * out.color.width());
      }
      out.color = std::move(part);
      sum = std::move(part_sum);
      out.first_row = begin;
    }
  } else {
    for (std::size_t k = 0; k < passes.size(); ++k) {
      add_spectral_pass(out, sum, render_scene(scene_of(passes[k]), one), w, passes[k], k == 0);
      report(k + 1);
    }
  }
  std::vector<Rgba>& px = out.color.pixels();
  for (std::size_t i = 0; i < px.size(); ++i)
    px[i] = {static_cast<float>(sum[i].r), static_cast<float>(sum[i].g), static_cast<float>(sum[i].b), px[i].a};
  out.build_ms += fit_ms;
  out.method = options.method;
  out.median_render_ms = spectral_median(out.render_ms);
  return out;
}

}  // namespace softgfx
