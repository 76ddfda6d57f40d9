// PLY writing (Turk 1994): a header declaring double x y z, the per-vertex attributes the mesh has
// one of per position, and a face list, then the body in the asked encoding.  Invariant: ASCII
// numbers read back to exactly the written doubles; the file appears whole or not at all.
#include <softgfx/geometry/ply_io.h>

#include <algorithm>
#include <bit>
#include <charconv>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <string>
#include <type_traits>
#include <vector>

#include <softgfx/geometry/detail/ply_body.h>
#include <softgfx/geometry/mesh_io.h>
#include <softgfx/util/double_chars.h>

namespace softgfx {

namespace {

// Per position, the single attribute index its corners use, or nothing if they disagree.
bool ply_per_vertex_attribute(const Mesh& m, const std::vector<std::uint32_t>& idx, std::vector<std::uint32_t>& out) {
  if (idx.empty()) return false;
  out.assign(m.positions.size(), kNoIndex);
  for (std::size_t c = 0; c < idx.size(); ++c) {
    const std::uint32_t v = m.position_indices[c];
    if (idx[c] == kNoIndex) return false;
    if (out[v] == kNoIndex) out[v] = idx[c];
    else if (out[v] != idx[c]) return false;
  }
  return true;
}

class PlyBodyWriter {
 public:
  PlyBodyWriter(PlyFormat f) : format_(f), swap_((f == PlyFormat::BinaryBigEndian) != (std::endian::native == std::endian::big)) {}
  void value(double v, bool last) {
    if (format_ == PlyFormat::Ascii) {
      ascii(v, last);
      return;
    }
    std::uint64_t bits;
    std::memcpy(&bits, &v, 8);
    if (swap_) bits = ply_detail::byteswap_bits(bits);
    out.append(reinterpret_cast<const char*>(&bits), 8);
  }
  void u8(unsigned v, bool last) {
    if (format_ == PlyFormat::Ascii) ascii(v, last);
    else out.push_back(static_cast<char>(v));
  }
  void i32(std::uint32_t v, bool last) {
    if (format_ == PlyFormat::Ascii) {
      ascii(v, last);
      return;
    }
    if (swap_) v = ply_detail::byteswap_bits(v);
    out.append(reinterpret_cast<const char*>(&v), 4);
  }
  std::string out;

 private:
  template <typename T>
  void ascii(T v, bool last) {
    char buf[32];
    std::to_chars_result r;
    if constexpr (std::is_floating_point_v<T>) {
      if (v == 0) v = 0;
      r = double_to_chars(buf, buf + sizeof buf, v);
    } else {
      r = std::to_chars(buf, buf + sizeof buf, v);
    }
    out.append(buf, r.ptr);
    out.push_back(last ? '\n' : ' ');
  }
  PlyFormat format_;
  bool swap_;
};

}  // namespace

std::string format_ply(const Mesh& mesh, PlyFormat format) {
  mesh.validate();
  std::vector<std::uint32_t> vn, vt;
  const bool normals = ply_per_vertex_attribute(mesh, mesh.normal_indices, vn);
  const bool uvs = ply_per_vertex_attribute(mesh, mesh.texcoord_indices, vt);
  const bool colors = !mesh.colors.empty();
  std::uint32_t max_face = 0;
  for (std::size_t f = 0; f < mesh.face_count(); ++f) max_face = std::max(max_face, mesh.face_size(f));
  const bool byte_count = max_face <= 255;

  PlyBodyWriter w(format);
  w.out = "ply\nformat ";
  w.out += format == PlyFormat::Ascii ? "ascii" : format == PlyFormat::BinaryLittleEndian ? "binary_little_endian"
                                                                                          : "binary_big_endian";
  w.out += " 1.0\ncomment softgfx\nelement vertex " + std::to_string(mesh.positions.size()) + "\n";
  w.out += "property double x\nproperty double y\nproperty double z\n";
  if (normals) w.out += "property double nx\nproperty double ny\nproperty double nz\n";
  if (uvs) w.out += "property double u\nproperty double v\n";
  if (colors) w.out += "property uchar red\nproperty uchar green\nproperty uchar blue\n";
  w.out += "element face " + std::to_string(mesh.face_count()) + "\n";
  w.out += byte_count ? "property list uchar int vertex_indices\n" : "property list int int vertex_indices\n";
  w.out += "end_header\n";
  w.out.reserve(w.out.size() + mesh.positions.size() * 80 + mesh.corner_count() * 12);

  for (std::size_t i = 0; i < mesh.positions.size(); ++i) {
    const Vec3 p = mesh.positions[i];
    const bool more = normals || uvs || colors;
    w.value(p.x, false);
    w.value(p.y, false);
    w.value(p.z, !more);
    if (normals) {
      const Vec3 n = vn[i] == kNoIndex ? Vec3{} : mesh.normals[vn[i]];
      w.value(n.x, false);
      w.value(n.y, false);
      w.value(n.z, !(uvs || colors));
    }
    if (uvs) {
      const Vec2 t = vt[i] == kNoIndex ? Vec2{} : mesh.texcoords[vt[i]];
      w.value(t.x, false);
      w.value(t.y, !colors);
    }
    if (colors) {
      auto byte = [](double c) { return static_cast<unsigned>(std::lround(std::clamp(c, 0.0, 1.0) * 255.0)); };
      w.u8(byte(mesh.colors[i].x), false);
      w.u8(byte(mesh.colors[i].y), false);
      w.u8(byte(mesh.colors[i].z), true);
    }
  }
  for (std::size_t f = 0; f < mesh.face_count(); ++f) {
    const auto face = mesh.face(f);
    if (byte_count) w.u8(static_cast<unsigned>(face.size()), face.empty());
    else w.i32(static_cast<std::uint32_t>(face.size()), face.empty());
    for (std::size_t k = 0; k < face.size(); ++k) w.i32(face[k], k + 1 == face.size());
  }
  return std::move(w.out);
}

void write_ply(const Mesh& mesh, const std::string& path, PlyFormat format) {
  write_file_atomically(path, format_ply(mesh, format));
}

}  // namespace softgfx
