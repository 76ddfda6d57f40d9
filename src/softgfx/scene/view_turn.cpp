#include <softgfx/scene/view_turn.h>

#include <algorithm>
#include <cmath>
#include <numbers>

#include <softgfx/math/portable_atan2.h>
#include <softgfx/math/portable_trig.h>

namespace softgfx {

SceneCamera turned_camera(const SceneCamera& camera, const ViewTurn& turn) {
  if (turn.identity()) return camera;
  SceneCamera out = camera;
  const Vec3 v = camera.eye - camera.target;
  const double len = length(v);
  const double r = len * turn.zoom;
  const double deg = std::numbers::pi / 180;
  // The angles and their sines and cosines by the project's portable functions, so the turned
  // camera has the same bits in the playground (whose C library rounds atan2, asin, sin and cos
  // differently); the elevation asin(v_y/|v|) as atan2(v_y, √(v_x² + v_z²)).
  const double theta = portable_atan2(v.x, v.z) + turn.azimuth_deg * deg;
  const double phi = std::clamp(portable_atan2(v.y, std::sqrt(v.x * v.x + v.z * v.z)) + turn.elevation_deg * deg, -1.5, 1.5);
  const double ct = portable_cos(theta), st = portable_sin(theta), cp = portable_cos(phi), sp = portable_sin(phi);
  const Vec3 right{ct, 0, -st};
  out.target = camera.target + (right * turn.pan_x + Vec3{0, turn.pan_y, 0}) * (r * 0.1);
  out.eye = out.target + Vec3{r * cp * st, r * sp, r * cp * ct};
  return out;
}

void turn_scene_view(Scene& scene, const ViewTurn& turn) {
  if (turn.identity()) return;
  scene.camera = turned_camera(scene.camera, turn);
  scene.camera.near = scene.camera.far = 0;
  fit_camera(scene);
}

}  // namespace softgfx
