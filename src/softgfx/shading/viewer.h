// The viewer a surface is shaded for: the view vector v of the reflection models points from the
// surface to a local viewer at the eye (perspective) or against the projectors' direction (parallel).
#pragma once

#include <softgfx/math/vec.h>

namespace softgfx {

struct Viewer {
  bool perspective = true;
  Vec3 eye{0, 0, 0};        // world space: the centre of projection
  Vec3 direction{0, 0, 1};  // world space, parallel projection: the projectors' direction
};

}  // namespace softgfx
