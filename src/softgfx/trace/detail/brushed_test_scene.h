// Test helper: the lit, Ward-brushed stage the tangent render tests put one object on (a camera
// above and in front of the origin, one light behind, a strongly anisotropic material with the
// given "tangent", zero for the object's own u direction), and its pictures without shadows on
// one thread by either renderer.
#pragma once

#include <softgfx/render/raster_renderer.h>
#include <softgfx/scene/scene.h>
#include <softgfx/trace/ray_tracer.h>

namespace softgfx::testing {

inline Scene brushed_stage(Vec3 tangent) {
  Scene s;
  s.camera.eye = {0, 2.2, 2.2};
  s.camera.target = {0, 0, 0};
  s.image.width = 64;
  s.image.height = 48;
  Light light;
  light.position = {0.3, 2, -1.6};
  light.color = {0.8, 0.8, 0.8};
  s.lights.push_back(light);
  Material m;
  m.name = "brushed";
  m.model = ReflectionModel::Ward;
  m.alpha_x = 0.05;
  m.alpha_y = 0.4;
  m.kd = 0.2;
  m.ks = 0.8;
  m.tangent = tangent;
  s.materials.push_back(m);
  return s;
}

inline Image brushed_raster(const Scene& s, ShadingMode mode = ShadingMode::Phong) {
  RasterOptions o;
  o.shading = mode;
  o.shadows = false;
  o.threads = 1;
  return render_raster(s, o).color;
}

inline Image brushed_raytrace(const Scene& s) {
  RayTraceOptions o;
  o.shadows = false;
  o.max_depth = 0;
  o.threads = 1;
  return render_raytrace(s, o).color;
}

}  // namespace softgfx::testing
