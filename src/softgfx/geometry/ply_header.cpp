// The PLY header (Turk 1994) read line by line into the element layout (detail/ply_header.h);
// property names map to the mesh attributes they feed, and the declared counts are checked against
// the body's bytes (at least two characters per ASCII property, the scalar sizes in binary).
#include <softgfx/geometry/detail/ply_header.h>

#include <string>

#include <softgfx/util/error.h>

namespace softgfx::ply_detail {

namespace {

bool parse_type(std::string_view s, PlyType& t) {
  struct Name { std::string_view name; PlyType type; };
  static constexpr Name kNames[] = {
      {"char", PlyType::Int8},     {"int8", PlyType::Int8},     {"uchar", PlyType::UInt8},
      {"uint8", PlyType::UInt8},   {"short", PlyType::Int16},   {"int16", PlyType::Int16},
      {"ushort", PlyType::UInt16}, {"uint16", PlyType::UInt16}, {"int", PlyType::Int32},
      {"int32", PlyType::Int32},   {"uint", PlyType::UInt32},   {"uint32", PlyType::UInt32},
      {"float", PlyType::Float32}, {"float32", PlyType::Float32}, {"double", PlyType::Float64},
      {"float64", PlyType::Float64}};
  for (const Name& n : kNames)
    if (n.name == s) {
      t = n.type;
      return true;
    }
  return false;
}

PlyTarget vertex_target(std::string_view n) {
  if (n == "x") return PlyTarget::X;
  if (n == "y") return PlyTarget::Y;
  if (n == "z") return PlyTarget::Z;
  if (n == "nx") return PlyTarget::NX;
  if (n == "ny") return PlyTarget::NY;
  if (n == "nz") return PlyTarget::NZ;
  if (n == "u" || n == "s" || n == "texture_u" || n == "texture_s") return PlyTarget::U;
  if (n == "v" || n == "t" || n == "texture_v" || n == "texture_t") return PlyTarget::V;
  if (n == "red" || n == "r" || n == "diffuse_red") return PlyTarget::R;
  if (n == "green" || n == "g" || n == "diffuse_green") return PlyTarget::G;
  if (n == "blue" || n == "b" || n == "diffuse_blue") return PlyTarget::B;
  return PlyTarget::None;
}

}  // namespace

PlyHeader parse_ply_header(std::string_view bytes, const std::string& name, LineScanner& s, std::vector<std::string>* warnings,
                           std::uint64_t file_size) {
  PlyHeader h;
  long unknown_lines = 0, first_unknown = 0;
  if (!s.next_line() || s.rest() != "ply") fail(name + ": not a PLY file (the first line must be 'ply')");
  bool have_format = false;
  for (;;) {
    if (!s.next_line()) fail(name + ": the PLY header has no end_header line");
    const std::string_view kw = s.token();
    if (kw == "format") {
      const std::string_view f = s.token();
      if (f == "ascii") h.format = PlyFormat::Ascii;
      else if (f == "binary_little_endian") h.format = PlyFormat::BinaryLittleEndian;
      else if (f == "binary_big_endian") h.format = PlyFormat::BinaryBigEndian;
      else s.error("unknown PLY format (expected ascii, binary_little_endian or binary_big_endian)");
      if (s.token() != "1.0") s.error("unsupported PLY version (expected 1.0)");
      s.expect_eol("format");
      have_format = true;
    } else if (kw == "comment" || kw == "obj_info") {
      s.p = s.eol;
    } else if (kw == "element") {
      PlyElement e;
      e.name = std::string(s.token());
      e.line = s.line();
      if (e.name.empty()) s.error("element needs a name");
      // A second element of a name would make its entries ambiguous (which 'vertex' do the
      // faces index?): refused, whatever the name.
      for (const PlyElement& other : h.elements)
        if (other.name == e.name)
          s.error("the element of this name is declared a second time (first at line " + std::to_string(other.line) + ")");
      s.skip_blanks();
      long long count;
      if (!scan_integer(s.p, s.eol, count) || count < 0) s.error_at_token("expected a non-negative element count");
      s.expect_eol("element NAME COUNT");
      e.count = static_cast<std::uint64_t>(count);
      h.elements.push_back(std::move(e));
    } else if (kw == "property") {
      if (h.elements.empty()) s.error("property before any element");
      PlyElement& e = h.elements.back();
      PlyProperty p;
      std::string_view t = s.token();
      if (t == "list") {
        p.list = true;
        if (!parse_type(s.token(), p.count_type) || !is_integer(p.count_type)) s.error("list count type must be an integer type");
        t = s.token();
      }
      if (!parse_type(t, p.type))
        s.error("unknown property type (expected char, uchar, short, ushort, int, uint, float, double or int8 ... float64)");
      p.name = std::string(s.token());
      p.line = s.line();
      if (p.name.empty()) s.error("property needs a name");
      for (const PlyProperty& other : e.props)
        if (other.name == p.name)
          s.error("the property of this name is declared a second time in its element (first at line " +
                  std::to_string(other.line) + ")");
      s.expect_eol("property");
      if (e.name == "vertex" && !p.list) p.target = vertex_target(p.name);
      if (e.name == "face" && p.list && (p.name == "vertex_indices" || p.name == "vertex_index")) {
        if (!is_integer(p.type)) s.error("face vertex indices must have an integer type");
        p.target = PlyTarget::VertexIndices;
      }
      if (e.name == "face" && p.list && p.name == "texcoord") p.target = PlyTarget::Texcoords;
      e.props.push_back(std::move(p));
    } else if (kw == "end_header") {
      s.expect_eol("end_header");
      break;
    } else {
      // Lines other writers add (Blender 2.4x: "Created by Blender3D 247 - www.blender.org, ...")
      // carry nothing a reader needs; skipped, with one warning for them all.
      if (unknown_lines++ == 0) first_unknown = s.line();
      s.p = s.eol;
    }
  }
  if (!have_format) fail(name + ": the PLY header has no format line");
  if (unknown_lines > 0 && warnings)
    warnings->push_back(name + ":" + std::to_string(first_unknown) + ": skipped " +
                        (unknown_lines == 1 ? std::string("an unknown PLY header line")
                                            : std::to_string(unknown_lines) + " unknown PLY header lines, the first") +
                        " (not comment, obj_info, element, property or end_header)");
  for (const PlyElement& e : h.elements)
    if (e.name == "vertex") h.vertex_count = e.count;
  h.body_offset = static_cast<std::size_t>(s.next_line_start() - bytes.data());

  // Bound every count by the bytes that follow, before anything is allocated: a binary
  // element takes at least the sum of its scalar sizes (lists at least their count), an ASCII
  // one at least two characters per property.
  const std::uint64_t body = (file_size > 0 ? file_size : bytes.size()) - h.body_offset;
  std::uint64_t needed = 0;
  for (const PlyElement& e : h.elements) {
    std::uint64_t min_size = 0;
    for (const PlyProperty& p : e.props)
      min_size += h.format == PlyFormat::Ascii ? 2 : type_size(p.list ? p.count_type : p.type);
    if (e.count > 0xfffffff0u) fail(name + ": element '" + e.name + "' has too many entries (" + std::to_string(e.count) + ")");
    if (min_size == 0) continue;
    if (e.count > (body + 1) / min_size || needed + e.count * min_size > body + 1)
      fail(name + ": element '" + e.name + "' claims " + std::to_string(e.count) +
           " entries, more than the file's " + std::to_string(body) + " body bytes can hold");
    needed += e.count * min_size;
  }
  return h;
}

}  // namespace softgfx::ply_detail
