// The scene cut into radiosity patches ("petice" / "elemente de suprafață" of the notes): every
// object's polygons in world space, quads split into a grid and other polygons into triangles
// whose edges are at most the patch size; each area light becomes an emitting patch grid of the
// same total power (the contract: the light's `color` is its power, so its emitted radiosity
// is E = color / area).  Patches carry the diffuse reflectance ρ = kd · colour of their material.
// Invariants: patches are planar convex triangles or quads, counterclockwise seen from their
// front; their corners index a shared vertex list where patches of one surface meet (same object,
// same position, same plane orientation), which is what vertex radiosities average over.
#pragma once

#include <cstdint>
#include <vector>

#include <softgfx/color/color.h>
#include <softgfx/math/vec.h>
#include <softgfx/radiosity/hemicube.h>
#include <softgfx/scene/scene.h>

namespace softgfx::radiosity {

inline constexpr std::uint32_t kLightPatch = 0xffffffffu;

struct Patch {
  PatchPolygon polygon;           // world space
  std::array<std::uint32_t, 4> corners{};  // into PatchSet::vertices (polygon.count of them)
  Vec3 centre, normal, tangent;   // area centroid, unit front normal, unit tangent (first edge)
  double area = 0;
  Color reflectance;              // ρ per channel, in [0, 1)
  Color emission;                 // E: emitted radiosity (power per unit area)
  std::uint32_t object = 0;       // the scene object it comes from, or kLightPatch
};

struct PatchSet {
  std::vector<Patch> patches;
  std::vector<Vec3> vertices;          // shared patch corners
  std::vector<std::uint32_t> vertex_object;  // per vertex: the object (or kLightPatch) it belongs to
  double patch_size = 0;               // the size used
};

struct PatchOptions {
  // Longest patch edge in scene units; 0 = automatic: the longest side of the scene's bounds / 24.
  double patch_size = 0;
  std::size_t max_patches = 200000;    // more is an Error (say which patch size would do)
};

// The patches of `scene`: objects (sphere and curved-patch tessellation at TessellationLevels'
// defaults) and area lights.  Point, spot and directional lights have no area and emit nothing here.
PatchSet make_patches(const Scene& scene, const PatchOptions& options = {});

// The automatic patch size for a scene.
double automatic_patch_size(const Scene& scene);

}  // namespace softgfx::radiosity
