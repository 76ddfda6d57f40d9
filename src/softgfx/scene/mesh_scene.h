// A scene made from a bare mesh file (`softgfx render model.obj`): the mesh with its own MTL
// materials (or a light grey default), a camera fitted to its bounds and a default light, so a
// mesh can be looked at without writing a scene file.  Invariants: the camera sees the whole
// bounding box of the mesh on the scene's image (the box's bounding sphere lies inside both the
// vertical and the horizontal field of view), and the scene is lit (ambient 0.15 plus a
// directional key light from behind the camera's upper left).
#pragma once

#include <string>

#include <softgfx/scene/scene.h>
#include <softgfx/scene/scene_json.h>

namespace softgfx {

// The crease angle of a mesh file's scene (degrees): vertex normals are shared across edges whose
// faces meet at less than this.
inline constexpr double kMeshSceneCreaseAngle = 60;

// True for the files scene_from_mesh_file reads: .obj, .ply, .stl and .off (case-insensitive).
bool is_mesh_file(const std::string& path);

// A perspective camera looking at the centre of `bounds` from the front, a little from the right
// and above (the direction (0.35, 0.45, 1) from the target, or (0.35, 1, 0.45) when `up` is
// along z), far enough that the sphere around the box fits the vertical field of view
// `fov_y_deg` and the horizontal one of the aspect width/height, with a 5% margin.  An empty or
// point-like box gets a unit sphere.
SceneCamera camera_framing_bounds(const MeshBounds& bounds, double fov_y_deg, double aspect, Vec3 up = {0, 1, 0});

// The scene of a mesh file: the mesh (its usemtl materials and map_Kd textures when it has an
// MTL library, else one default material of colour 0.8 and ks 0.2; crease angle
// kMeshSceneCreaseAngle), the fitted camera for the
// default 640×480 image, ambient 0.15 and a white directional light from behind the eye's upper
// left.  The loader's remarks (a missing MTL library) are its warnings.  Errors as load_mesh's:
// Io for a file that cannot be read, BadInput (file:line) for a malformed one.
SceneLoad scene_from_mesh_file(const std::string& path);

}  // namespace softgfx
