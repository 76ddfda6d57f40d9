#include <softgfx/geometry/face_positions.h>

#include <cstdint>

namespace softgfx {

std::vector<Vec3> face_positions(const Mesh& mesh) {
  std::vector<char> used(mesh.positions.size(), 0);
  std::size_t count = 0;
  for (std::uint32_t i : mesh.position_indices)
    if (i < used.size() && !used[i]) {
      used[i] = 1;
      ++count;
    }
  std::vector<Vec3> out;
  out.reserve(count);
  for (std::size_t i = 0; i < used.size(); ++i)
    if (used[i]) out.push_back(mesh.positions[i]);
  return out;
}

}  // namespace softgfx
