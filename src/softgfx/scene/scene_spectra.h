// Loading a scene with the spectra it names (the types: scene/named_spectra.h, held by the Scene
// as Scene::spectra): the spectra apart, as well, for the callers that keep them beside the scene.
#pragma once

#include <string>
#include <string_view>
#include <vector>

#include <softgfx/scene/named_spectra.h>
#include <softgfx/scene/scene_json.h>

namespace softgfx {

// parse_scene / load_scene (scene_json.h) with the scene's spectra apart (= load.scene.spectra).
struct SceneWithSpectra {
  SceneLoad load;
  SceneSpectra spectra;
};
SceneWithSpectra parse_scene_with_spectra(std::string_view text, const std::string& name,
                                          const std::string& base_dir = "",
                                          std::vector<std::string>* warnings_on_error = nullptr);
SceneWithSpectra load_scene_with_spectra(const std::string& path, std::vector<std::string>* warnings_on_error = nullptr);

// The spectra of a built-in scene (builtin_scenes.h): those of `cornell-spectral`, none for the others.
SceneSpectra builtin_scene_spectra(std::string_view name);

}  // namespace softgfx
