// PLY reading (Turk 1994): the header into the element layout (ply_header.cpp), then one reader per
// body encoding (detail/ply_body.h) driving the element logic that fills the mesh; writing is
// ply_write.cpp.  Invariant: every face index is checked where it is read, so the mesh validates.
#include <softgfx/geometry/ply_io.h>

#include <cstdint>
#include <string>
#include <vector>

#include <softgfx/geometry/detail/line_scanner.h>
#include <softgfx/geometry/detail/ply_body.h>
#include <softgfx/geometry/detail/ply_header.h>
#include <softgfx/geometry/mesh_io.h>
#include <softgfx/util/error.h>
#include <softgfx/util/input_file.h>

namespace softgfx {

namespace ply_detail {
namespace {

template <typename Reader>
void read_ply_body(Reader& r, const PlyHeader& h, Mesh& m, const std::string& name) {
  bool have_normals = false, have_uv = false, have_colors = false, face_uv = false;
  // Face indices name entries of the one 'vertex' element, whose count the header gives even when
  // the faces come first: every index is checked where it is read.
  const std::uint64_t vertex_count = h.vertex_count.value_or(0);
  std::vector<double> uv;
  for (const PlyElement& e : h.elements) {
    const bool is_vertex = e.name == "vertex", is_face = e.name == "face";
    if (is_vertex) {
      bool hx = false, hy = false, hz = false;
      for (const PlyProperty& p : e.props) {
        hx |= p.target == PlyTarget::X;
        hy |= p.target == PlyTarget::Y;
        hz |= p.target == PlyTarget::Z;
        have_normals |= p.target == PlyTarget::NX || p.target == PlyTarget::NY || p.target == PlyTarget::NZ;
        have_uv |= p.target == PlyTarget::U || p.target == PlyTarget::V;
        have_colors |= p.target == PlyTarget::R || p.target == PlyTarget::G || p.target == PlyTarget::B;
      }
      if (!(hx && hy && hz)) fail(name + ": element 'vertex' needs properties x, y and z");
      m.positions.resize(e.count);
      if (have_normals) m.normals.resize(e.count);
      if (have_uv) m.texcoords.resize(e.count);
      if (have_colors) m.colors.assign(e.count, Vec3{1, 1, 1});
    }
    bool has_indices = false;
    for (const PlyProperty& p : e.props) {
      has_indices |= p.target == PlyTarget::VertexIndices;
      face_uv |= p.target == PlyTarget::Texcoords;
    }
    if (is_face && !has_indices) fail(name + ": element 'face' has no vertex_indices list");
    if (is_face) {
      m.face_offsets.reserve(e.count + 1);
      m.position_indices.reserve(3 * e.count);
    }

    if (e.props.empty()) continue;  // an element without properties occupies no bytes
    for (std::uint64_t i = 0; i < e.count; ++i) {
      r.begin_element(e, i);
      std::size_t corners = 0, uv_values = 0;
      for (const PlyProperty& p : e.props) {
        if (p.list) {
          const std::uint64_t n = r.list_count(p.count_type, p.type);
          if (p.target == PlyTarget::VertexIndices) {
            for (std::uint64_t k = 0; k < n; ++k) {
              const double v = r.value(p.type);
              if (v < 0 || v >= static_cast<double>(vertex_count) || v >= static_cast<double>(kNoIndex))
                r.error("vertex index " + std::to_string(static_cast<long long>(v)) + " out of range (" +
                        (h.vertex_count ? std::to_string(vertex_count) + " vertices" : std::string("the file has no element 'vertex'")) +
                        ")");
              m.position_indices.push_back(static_cast<std::uint32_t>(v));
            }
            corners += n;
          } else if (p.target == PlyTarget::Texcoords) {
            for (std::uint64_t k = 0; k < n; ++k) uv.push_back(r.finite_value(p.type));
            uv_values += n;
          } else {
            for (std::uint64_t k = 0; k < n; ++k) r.value(p.type);
          }
          continue;
        }
        const double v = p.target == PlyTarget::None ? r.value(p.type) : r.finite_value(p.type);
        if (!is_vertex) continue;
        switch (p.target) {
          case PlyTarget::X: m.positions[i].x = v; break;
          case PlyTarget::Y: m.positions[i].y = v; break;
          case PlyTarget::Z: m.positions[i].z = v; break;
          case PlyTarget::NX: m.normals[i].x = v; break;
          case PlyTarget::NY: m.normals[i].y = v; break;
          case PlyTarget::NZ: m.normals[i].z = v; break;
          case PlyTarget::U: m.texcoords[i].x = v; break;
          case PlyTarget::V: m.texcoords[i].y = v; break;
          case PlyTarget::R: m.colors[i].x = v / color_divisor(p.type); break;
          case PlyTarget::G: m.colors[i].y = v / color_divisor(p.type); break;
          case PlyTarget::B: m.colors[i].z = v / color_divisor(p.type); break;
          default: break;
        }
      }
      if (is_face) {
        if (face_uv && uv_values != 2 * corners)
          r.error("texcoord list has " + std::to_string(uv_values) + " values for " + std::to_string(corners) + " corners");
        m.face_offsets.push_back(static_cast<std::uint32_t>(m.position_indices.size()));
      }
      r.end_element();
    }
  }
  // PLY attributes are per vertex: every corner uses its vertex's.  A per-corner texcoord list
  // takes precedence over per-vertex u, v.
  if (have_normals) m.normal_indices = m.position_indices;
  if (face_uv) {
    m.texcoords.resize(uv.size() / 2);
    for (std::size_t k = 0; k < m.texcoords.size(); ++k) m.texcoords[k] = {uv[2 * k], uv[2 * k + 1]};
    m.texcoord_indices.resize(m.position_indices.size());
    for (std::size_t c = 0; c < m.texcoord_indices.size(); ++c) m.texcoord_indices[c] = static_cast<std::uint32_t>(c);
  } else if (have_uv) {
    m.texcoord_indices = m.position_indices;
  }
}

}  // namespace
}  // namespace ply_detail

Mesh parse_ply(std::string_view bytes, const std::string& name, std::vector<std::string>* warnings) {
  LineScanner s(bytes, name);
  const ply_detail::PlyHeader h = ply_detail::parse_ply_header(bytes, name, s, warnings);
  Mesh m;
  if (h.format == PlyFormat::Ascii) {
    ply_detail::AsciiReader r(s);
    ply_detail::read_ply_body(r, h, m, name);
  } else {
    ply_detail::BinaryReader r(bytes, h.body_offset, h.format == PlyFormat::BinaryBigEndian, name);
    ply_detail::read_ply_body(r, h, m, name);
  }
  // The checks above are meant to leave nothing for this to find; it stays as the guarantee that
  // no command ever gets a mesh with an index out of range.
  try {
    m.validate();
  } catch (const Error& e) {
    fail(name + ": " + e.what());
  }
  return m;
}

Mesh read_ply(const std::string& path, std::vector<std::string>* warnings) {
  return parse_ply(read_file_bytes(path), path, warnings);
}

}  // namespace softgfx
