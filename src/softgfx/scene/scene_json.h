// The JSON scene format (docs/scenes.md): reading a scene file, validating every field, loading
// the meshes and textures it names.  Errors name the file and the JSON path, e.g.
//   scene.json: objects[2].radius: must be a positive number
// and are Error(BadInput) (exit 2), except a file that cannot be read, which is Error(Io)
// (exit 1).  Unknown keys are not errors: each is reported once in `warnings` (typos must not
// pass silently, but an extended file still renders).
#pragma once

#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

#include <softgfx/scene/scene.h>

namespace softgfx {

struct SceneLoad {
  Scene scene;
  std::vector<std::string> warnings;  // one line each, "scene.json: objects[0].colour: unknown key ..."
  // The warning that shaded renders will be black (objects, but no light, no ambient light and no
  // emitter), or empty: kept apart from `warnings` because it depends on the method (a wireframe
  // needs no light), so the front end adds it for the methods that shade.
  std::string unlit_warning;
};

// A scene file is read whole: at most 64 MiB (exit status 2 beyond; the parsed JSON takes about
// ten times the text).
inline constexpr std::uint64_t kMaxSceneFileBytes = std::uint64_t{64} << 20;

// Reads `path` and everything it references; relative paths inside are relative to the scene
// file's directory.  Messages name the file as `path` is written.  Only regular files are read
// (util/input_file.h): a directory, FIFO or device as the scene, a mesh, an MTL library or a
// texture is an Io Error (exit 1) naming the path and why.
// An .obj or .ply file is read as a mesh and made a scene (scene_from_mesh_file, mesh_scene.h).
// When the load fails, the warnings found before the error (unknown keys: often the typo behind
// it) are appended to `*warnings_on_error` when it is given, so a front end can still show them.
SceneLoad load_scene(const std::string& path, std::vector<std::string>* warnings_on_error = nullptr);

// Parses scene text.  `name` is used in messages; relative file references resolve against
// `base_dir` ("" = the current directory).
// `warnings_on_error` as for load_scene.  A scene with objects but no lights, no ambient light
// and no emitting material gets the warning that shaded renders of it are black (in
// SceneLoad::unlit_warning, not in `warnings`).
SceneLoad parse_scene(std::string_view text, const std::string& name, const std::string& base_dir = "",
                      std::vector<std::string>* warnings_on_error = nullptr);

// As load_scene, for sort-last rendering's shares: the OBJ and PLY files of mesh objects with a
// scene material are only checked and counted here (MeshShape::share, not yet read: `mesh` empty;
// the whole mesh's bounds under the object's transform), for each rank to read its share of them
// (distribute/scene_share.h).  Files the streaming reader would read whole, or with MTL
// materials, are read whole as load_scene reads them.  The same errors as load_scene.
SceneLoad load_scene_for_shares(const std::string& path, std::vector<std::string>* warnings_on_error = nullptr);

}  // namespace softgfx
