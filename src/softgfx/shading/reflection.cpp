// The double-precision entry points of the reflection models: thin wrappers over the templates
// of reflection.h, so the rasterizer's float path and these compute the same formulas.
#include <softgfx/shading/reflection.h>

namespace softgfx {
namespace {

SurfaceParams<double> params_for(const Material& m, Color surface_color, Color ambient_light) {
  Material coloured = m;
  coloured.color = surface_color;
  return surface_params<double>(coloured, ambient_light);
}

}  // namespace

Color ambient_term(const Material& m, Color surface_color, Color ambient_light) {
  return ambient_light * surface_color * m.ka;
}

double specular(const Material& m, Vec3 n, Vec3 v, Vec3 l) {
  const SurfaceParams<double> s = surface_params<double>(m, Color{});
  return with_reflection_model(m.model, [&](auto model) { return specular_term<model.value>(s, n, v, l); });
}

LightSample light_sample(const Light& light, Vec3 p) { return light_sample(light_params<double>(light), p); }

LightSample area_light_sample(const Light& light, int i, int j, Vec3 p) {
  const double share = 1.0 / (double(light.samples) * double(light.samples));
  return point_light_sample(light.area_point(i, j), to_rgb<double>(light.color * share), light.attenuation, p,
                            light.area_normal());
}

Color reflect_light(const Material& m, Color surface_color, const LightSample& light, Vec3 n, Vec3 v) {
  const SurfaceParams<double> s = params_for(m, surface_color, Color{});
  return with_reflection_model(m.model, [&](auto model) { return to_color(reflect_light<model.value>(s, light, n, v)); });
}

Color shade(const Material& m, Color surface_color, Color ambient_light, std::span<const LightSample> lights,
            Vec3 n, Vec3 v) {
  const SurfaceParams<double> s = params_for(m, surface_color, ambient_light);
  return with_reflection_model(m.model, [&](auto model) {
    Rgb<double> sum = s.ambient + s.emission;
    for (const LightSample& light : lights) sum += reflect_light<model.value>(s, light, n, v);
    return to_color(sum);
  });
}

Color shade(const Scene& scene, const Material& m, Color surface_color, Vec3 p, Vec3 n, Vec3 v) {
  const SurfaceParams<double> s = params_for(m, surface_color, scene.ambient);
  return with_reflection_model(m.model, [&](auto model) {
    Rgb<double> sum = s.ambient + s.emission;
    for (const Light& light : scene.lights)
      sum += reflect_light<model.value>(s, light_sample(light_params<double>(light), p), n, v);
    return to_color(sum);
  });
}

}  // namespace softgfx
