// Test helper of the scene stage (used by *_test.cpp files only): an object appended to a scene
// under the name a scene file would give it, "objects[N]" (N its index), so that messages name it.
#pragma once

#include <cstdint>
#include <string>
#include <utility>

#include <softgfx/scene/scene.h>

namespace softgfx {

inline SceneObject& add_test_object(Scene& s, Shape shape, std::uint32_t material, Mat4 transform = Mat4::identity()) {
  SceneObject o;
  o.shape = std::move(shape);
  o.material = material;
  o.transform = transform;
  o.name = "objects[" + std::to_string(s.objects.size()) + "]";
  s.objects.push_back(std::move(o));
  return s.objects.back();
}

}  // namespace softgfx
