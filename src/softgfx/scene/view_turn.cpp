#include <softgfx/scene/view_turn.h>

#include <algorithm>
#include <cmath>
#include <numbers>

namespace softgfx {

SceneCamera turned_camera(const SceneCamera& camera, const ViewTurn& turn) {
  if (turn.identity()) return camera;
  SceneCamera out = camera;
  const Vec3 v = camera.eye - camera.target;
  const double len = length(v);
  const double r = len * turn.zoom;
  const double deg = std::numbers::pi / 180;
  const double theta = std::atan2(v.x, v.z) + turn.azimuth_deg * deg;
  const double phi = std::clamp((len > 0 ? std::asin(std::clamp(v.y / len, -1.0, 1.0)) : 0.0) + turn.elevation_deg * deg, -1.5, 1.5);
  const Vec3 right{std::cos(theta), 0, -std::sin(theta)};
  out.target = camera.target + (right * turn.pan_x + Vec3{0, turn.pan_y, 0}) * (r * 0.1);
  out.eye = out.target + Vec3{r * std::cos(phi) * std::sin(theta), r * std::sin(phi), r * std::cos(phi) * std::cos(theta)};
  return out;
}

void turn_scene_view(Scene& scene, const ViewTurn& turn) {
  if (turn.identity()) return;
  scene.camera = turned_camera(scene.camera, turn);
  scene.camera.near = scene.camera.far = 0;
  fit_camera(scene);
}

}  // namespace softgfx
