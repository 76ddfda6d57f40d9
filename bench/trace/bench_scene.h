// The benchmark scenes of bench/trace: a scene file read by softgfx's own loader, its objects
// tessellated into a world-space triangle soup and its camera's primary rays (one through each
// pixel centre, as `softgfx render` traces them), so softgfx and Embree trace exactly the same
// triangles along exactly the same rays.
#pragma once

#include <cstdio>
#include <filesystem>
#include <stdexcept>
#include <string>
#include <vector>

#include <softgfx/math/camera.h>
#include <softgfx/scene/builtin_scenes.h>
#include <softgfx/scene/scene_json.h>
#include <softgfx/scene/tessellate.h>
#include <softgfx/scene/view_turn.h>
#include <softgfx/trace/ray.h>

namespace softgfx::bench {

struct BenchScene {
  std::vector<Vec3f> vertices;  // three per triangle, world space
  Camera camera = Camera::perspective_fov({}, 45, 1, 0.1, 100);
  int width = 0, height = 0;
  std::size_t triangles() const { return vertices.size() / 3; }
};

// A scene file, or a built-in scene's name where no such file exists (as `softgfx render`
// takes them), its camera turned by `view_turn` "AZ,EL,ZOOM,PAN_X,PAN_Y" where given (the CLI's
// --view-turn: a closer view for a scene that fills the image).
inline Scene load_bench_source(const std::string& path, const std::string& view_turn = "") {
  Scene scene = !std::filesystem::exists(path) && is_builtin_scene(path) ? builtin_scene(path) : load_scene(path).scene;
  if (!view_turn.empty()) {
    ViewTurn t;
    if (std::sscanf(view_turn.c_str(), "%lf,%lf,%lf,%lf,%lf", &t.azimuth_deg, &t.elevation_deg, &t.zoom, &t.pan_x,
                    &t.pan_y) != 5 ||
        !(t.zoom > 0))
      throw std::runtime_error("--view-turn takes AZ,EL,ZOOM,PAN_X,PAN_Y (zoom > 0)");
    turn_scene_view(scene, t);
  }
  return scene;
}

inline BenchScene load_bench_scene(const Scene& scene) {
  BenchScene s;
  s.width = scene.image.width;
  s.height = scene.image.height;
  s.camera = camera_for(scene, s.width, s.height);
  for (const TriangleMesh& m : tessellate(scene))
    for (const auto& t : m.triangles)
      for (std::uint32_t v : t) s.vertices.push_back(m.positions[v]);
  return s;
}

inline BenchScene load_bench_scene(const std::string& path) { return load_bench_scene(load_bench_source(path)); }

// Row-major, row 0 at the top: ray (i, j) is rays[j·width + i].  Unbounded (t in [0, inf)): the
// comparison is of the acceleration structures, not of near/far clipping.
inline std::vector<trace::Ray> primary_rays(const BenchScene& s) {
  std::vector<trace::Ray> rays;
  rays.reserve(std::size_t(s.width) * std::size_t(s.height));
  for (int j = 0; j < s.height; ++j)
    for (int i = 0; i < s.width; ++i) {
      const softgfx::Ray r = s.camera.primary_ray(i, j, s.width, s.height);
      rays.push_back({to_float(r.origin), to_float(r.direction), 0.0f, trace::kInfinity});
    }
  return rays;
}

}  // namespace softgfx::bench
