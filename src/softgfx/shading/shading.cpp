#include <softgfx/shading/shading.h>

namespace softgfx {

ShadingContext::ShadingContext(const Scene& scene, const Viewer& viewer, std::span<const int> shadow_map) {
  surfaces_.reserve(scene.materials.size());
  for (const Material& m : scene.materials) surfaces_.push_back(surface_params<float>(m, scene.ambient));
  lights_.reserve(scene.lights.size());
  group_map_.push_back(-1);
  for (std::size_t l = 0; l < scene.lights.size(); ++l) {
    lights_.push_back(light_params<float>(scene.lights[l]));
    const int map = l < shadow_map.size() ? shadow_map[l] : -1;
    if (map >= 0) {
      light_group_.push_back(groups_++);
      group_map_.push_back(map);
    } else {
      light_group_.push_back(0);
    }
  }
  perspective_ = viewer.perspective;
  eye_ = to_float(viewer.eye);
  toward_eye_ = to_float(-normalize(viewer.direction));
}

}  // namespace softgfx
