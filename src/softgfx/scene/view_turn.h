// Orbit, zoom and pan of a scene's camera about its target (what a viewer's mouse does): the eye
// moves on the sphere about the target by an azimuth about the world y axis and an elevation,
// its distance r = |eye − target| is scaled, and eye and target move together across the view.
// Invariants: the identity turn keeps the camera as it is; the target moves only by the pan.
#pragma once

#include <softgfx/scene/scene.h>

namespace softgfx {

struct ViewTurn {
  double azimuth_deg = 0;    // about +y, added to θ = atan2(v_x, v_z), v = eye − target
  double elevation_deg = 0;  // added to φ = asin(v_y / r), the result clamped to ±1.5 rad
  double zoom = 1;           // the new distance is r · zoom (> 0)
  double pan_x = 0, pan_y = 0;  // the target moves by (pan_x · right + pan_y · y) · 0.1 · r · zoom

  bool identity() const { return azimuth_deg == 0 && elevation_deg == 0 && zoom == 1 && pan_x == 0 && pan_y == 0; }
};

// The camera after the turn; up, the field of view and the rest are kept.  right = (cos θ', 0, −sin θ').
SceneCamera turned_camera(const SceneCamera& camera, const ViewTurn& turn);

// The scene's camera turned, its near and far planes fitted again around the scene for the new
// eye (fit_camera; planes a scene gave are replaced too, as they were set for the old eye).
void turn_scene_view(Scene& scene, const ViewTurn& turn);

}  // namespace softgfx
