// Fuzz target: the streaming OBJ share reader against the whole reader.  The first byte picks
// the share (K = 1 … 5 ranks, one rank r), the rest is OBJ text.  Either both readers reject the
// text with the same message, or the streamed share is the one cut from the whole mesh, bit for
// bit; anything else is a finding (an abort).
#include <softgfx/geometry/mesh_share.h>
#include <softgfx/geometry/obj_io.h>

#include <cstdlib>
#include <cstring>
#include <optional>

#include "fuzz_util.h"

namespace {

template <class T>
bool same_bits(const std::vector<T>& a, const std::vector<T>& b) {
  return a.size() == b.size() && (a.empty() || std::memcmp(a.data(), b.data(), a.size() * sizeof(T)) == 0);
}

bool same_share(const softgfx::MeshShare& a, const softgfx::MeshShare& b) {
  return a.first_face == b.first_face && a.end_face == b.end_face && a.first_triangle == b.first_triangle &&
         a.file_position == b.file_position && same_bits(a.mesh.positions, b.mesh.positions) &&
         same_bits(a.mesh.colors, b.mesh.colors) && same_bits(a.mesh.texcoords, b.mesh.texcoords) &&
         same_bits(a.mesh.normals, b.mesh.normals) && a.mesh.face_offsets == b.mesh.face_offsets &&
         a.mesh.position_indices == b.mesh.position_indices && a.mesh.texcoord_indices == b.mesh.texcoord_indices &&
         a.mesh.normal_indices == b.mesh.normal_indices && a.whole.drawn_triangles == b.whole.drawn_triangles;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size == 0) return 0;
  const std::size_t k = 1 + data[0] % 5, r = (data[0] / 5) % k;
  const std::string_view text = softgfx::fuzz::as_text(data + 1, size - 1);
  softgfx::ObjReadOptions options;
  options.load_materials = false;
  std::optional<softgfx::Mesh> whole;
  std::string whole_error;
  try {
    whole = softgfx::parse_obj(text, "fuzz.obj", options);
  } catch (const softgfx::Error& e) {
    whole_error = e.what();
  }
  const std::size_t t = whole ? softgfx::triangle_count(*whole) : 0;
  const softgfx::VertexNormalOptions normals{softgfx::NormalWeighting::Area, data[0] % 2 ? 180.0 : 40.0};
  try {
    const softgfx::MeshShare s = softgfx::parse_obj_share(text, "fuzz.obj", t * r / k, t * (r + 1) / k, normals);
    if (!whole || !same_share(s, softgfx::mesh_share_of(*whole, t * r / k, t * (r + 1) / k, normals))) std::abort();
  } catch (const softgfx::Error& e) {
    if (whole || whole_error != e.what()) std::abort();
  }
  return 0;
}
