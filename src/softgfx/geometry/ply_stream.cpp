// The binary PLY body streamed from 1 MiB chunks (detail/ply_stream.h): parse_ply's header and
// read_ply_body's element loop, visiting instead of storing.  Invariant: it makes the checks parse_ply
// makes, in the same order, so a file it walks through is one parse_ply accepts.
#include <softgfx/geometry/detail/ply_stream.h>

#include <algorithm>
#include <bit>
#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include <softgfx/geometry/detail/line_scanner.h>
#include <softgfx/geometry/detail/ply_body.h>
#include <softgfx/geometry/detail/ply_header.h>
#include <softgfx/geometry/mesh.h>
#include <softgfx/util/error.h>
#include <softgfx/util/input_file.h>

namespace softgfx::ply_detail {

namespace {

// BinaryReader's values from a file read in chunks: the same checks, the offset counted in the file.
class ChunkedBinaryReader {
 public:
  ChunkedBinaryReader(std::FILE* f, std::uint64_t offset, std::uint64_t file_size, bool big_endian, const std::string& name)
      : f_(f), offset_(offset), size_(file_size), swap_(big_endian != (std::endian::native == std::endian::big)), name_(name) {
    if (std::fseek(f_, static_cast<long>(offset), SEEK_SET) != 0) fail_io(name + ": cannot seek in the file");
  }
  void begin_element(const PlyElement& e, std::uint64_t index) {
    element_ = &e;
    index_ = index;
  }
  void end_element() {}
  double value(PlyType t) {
    const std::size_t n = type_size(t);
    const unsigned char* q = need(n);
    return ply_binary_value(t, q, swap_);
  }
  double finite_value(PlyType t) {
    const double v = value(t);
    if (!std::isfinite(v)) error("value is not a finite number");
    return v;
  }
  std::uint64_t list_count(PlyType count_type, PlyType item_type) {
    const double c = value(count_type);
    if (c < 0) error("negative list count");
    const auto n = static_cast<std::uint64_t>(c);
    if (n > (size_ - offset_) / type_size(item_type)) error("list of " + std::to_string(n) + " items runs past the end of the file");
    return n;
  }
  [[noreturn]] void error(const std::string& message) const {
    fail(name_ + ": element '" + (element_ ? element_->name : std::string()) + "' " + std::to_string(index_) +
         " (byte offset " + std::to_string(offset_) + "): " + message);
  }

 private:
  static constexpr std::size_t kChunk = std::size_t{1} << 20;
  const unsigned char* need(std::size_t n) {
    if (have_ - at_ < n) {
      buffer_.erase(buffer_.begin(), buffer_.begin() + static_cast<std::ptrdiff_t>(at_));
      have_ -= at_;
      at_ = 0;
      buffer_.resize(have_ + kChunk);
      have_ += std::fread(buffer_.data() + have_, 1, kChunk, f_);
      if (have_ < n) error("the file ends inside the element");
    }
    const unsigned char* q = buffer_.data() + at_;
    at_ += n;
    offset_ += n;
    return q;
  }
  std::FILE* f_;
  std::uint64_t offset_, size_;
  bool swap_;
  const std::string& name_;
  std::vector<unsigned char> buffer_;
  std::size_t at_ = 0, have_ = 0;
  const PlyElement* element_ = nullptr;
  std::uint64_t index_ = 0;
};

// The header of a binary PLY file, from its first chunk.
PlyHeader streamed_header(const InputFile& file, const std::string& path) {
  std::string head(static_cast<std::size_t>(std::min<std::uint64_t>(file.size(), std::uint64_t{1} << 20)), '\0');
  head.resize(std::fread(head.data(), 1, head.size(), file.file()));
  if (head.find("end_header") == std::string::npos) fail(path + ": the PLY header does not end in its first MiB");
  LineScanner s(head, path);
  const PlyHeader h = parse_ply_header(head, path, s, nullptr, file.size());
  if (h.format == PlyFormat::Ascii) fail(path + ": an ASCII PLY body is read whole");
  return h;
}

// What read_ply_body checks of the elements before their entries, and the layout.
ply_detail::PlyBodyLayout ply_layout_of(const PlyHeader& h, const std::string& name) {
  ply_detail::PlyBodyLayout l;
  for (const PlyElement& e : h.elements) {
    if (e.name == "vertex") {
      bool hx = false, hy = false, hz = false;
      for (const PlyProperty& p : e.props) {
        hx |= p.target == PlyTarget::X;
        hy |= p.target == PlyTarget::Y;
        hz |= p.target == PlyTarget::Z;
        l.normals |= p.target == PlyTarget::NX || p.target == PlyTarget::NY || p.target == PlyTarget::NZ;
        l.vertex_uvs |= p.target == PlyTarget::U || p.target == PlyTarget::V;
        l.colors |= p.target == PlyTarget::R || p.target == PlyTarget::G || p.target == PlyTarget::B;
      }
      if (!(hx && hy && hz)) fail(name + ": element 'vertex' needs properties x, y and z");
      l.vertices = e.count;
    }
    bool has_indices = false;
    for (const PlyProperty& p : e.props) {
      has_indices |= p.target == PlyTarget::VertexIndices;
      l.face_uvs |= p.target == PlyTarget::Texcoords;
    }
    if (e.name == "face" && !has_indices) fail(name + ": element 'face' has no vertex_indices list");
    if (e.name == "face") l.faces = e.count;
  }
  return l;
}

}  // namespace

PlyBodyLayout ply_body_layout(const std::string& path) {
  const InputFile file(path);
  return ply_layout_of(streamed_header(file, path), path);
}

void walk_ply_body(const std::string& path, const PlyVertexVisit* on_vertex, const PlyFaceVisit* on_face) {
  const InputFile file(path);
  const PlyHeader h = streamed_header(file, path);
  const PlyBodyLayout l = ply_layout_of(h, path);
  ChunkedBinaryReader r(file.file(), h.body_offset, file.size(), h.format == PlyFormat::BinaryBigEndian, path);
  // read_ply_body's loop, visiting instead of storing (the same checks, in the same order).
  const std::uint64_t vertex_count = h.vertex_count.value_or(0);
  bool face_uv = false;
  std::vector<std::uint32_t> indices;
  std::vector<double> uv;
  for (const PlyElement& e : h.elements) {
    const bool is_vertex = e.name == "vertex", is_face = e.name == "face";
    for (const PlyProperty& p : e.props) face_uv |= p.target == PlyTarget::Texcoords;
    if (e.props.empty()) continue;
    for (std::uint64_t i = 0; i < e.count; ++i) {
      r.begin_element(e, i);
      PlyVertex v;
      indices.clear();
      uv.clear();
      std::size_t corners = 0;
      for (const PlyProperty& p : e.props) {
        if (p.list) {
          const std::uint64_t n = r.list_count(p.count_type, p.type);
          if (p.target == PlyTarget::VertexIndices) {
            for (std::uint64_t k = 0; k < n; ++k) {
              const double x = r.value(p.type);
              if (x < 0 || x >= static_cast<double>(vertex_count) || x >= static_cast<double>(kNoIndex))
                r.error("vertex index out of range");
              indices.push_back(static_cast<std::uint32_t>(x));
            }
            corners += n;
          } else if (p.target == PlyTarget::Texcoords) {
            for (std::uint64_t k = 0; k < n; ++k) uv.push_back(r.finite_value(p.type));
          } else {
            for (std::uint64_t k = 0; k < n; ++k) r.value(p.type);
          }
          continue;
        }
        const double x = p.target == PlyTarget::None ? r.value(p.type) : r.finite_value(p.type);
        if (!is_vertex) continue;
        switch (p.target) {
          case PlyTarget::X: v.position.x = x; break;
          case PlyTarget::Y: v.position.y = x; break;
          case PlyTarget::Z: v.position.z = x; break;
          case PlyTarget::NX: v.normal.x = x; break;
          case PlyTarget::NY: v.normal.y = x; break;
          case PlyTarget::NZ: v.normal.z = x; break;
          case PlyTarget::U: v.uv.x = x; break;
          case PlyTarget::V: v.uv.y = x; break;
          case PlyTarget::R: v.color.x = x / color_divisor(p.type); break;
          case PlyTarget::G: v.color.y = x / color_divisor(p.type); break;
          case PlyTarget::B: v.color.z = x / color_divisor(p.type); break;
          default: break;
        }
      }
      if (is_face && face_uv && uv.size() != 2 * corners) r.error("texcoord list size");
      if (is_vertex && on_vertex) (*on_vertex)(static_cast<std::size_t>(i), v);
      if (is_face && on_face) (*on_face)(static_cast<std::size_t>(i), indices, l.face_uvs ? std::span<const double>(uv) : std::span<const double>{});
    }
  }
}

}  // namespace softgfx::ply_detail
