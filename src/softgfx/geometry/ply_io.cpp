// PLY reading (header → element layout, then one reader per body encoding sharing the element
// logic) and writing.
#include <softgfx/geometry/ply_io.h>

#include <algorithm>
#include <bit>
#include <charconv>
#include <cmath>
#include <cstring>
#include <optional>
#include <type_traits>

#include <softgfx/geometry/detail/line_scanner.h>
#include <softgfx/geometry/detail/ply_stream.h>
#include <softgfx/geometry/mesh_io.h>
#include <softgfx/util/input_file.h>

namespace softgfx {

namespace {

enum class PlyType : std::uint8_t { Int8, UInt8, Int16, UInt16, Int32, UInt32, Float32, Float64 };

std::size_t type_size(PlyType t) {
  switch (t) {
    case PlyType::Int8: case PlyType::UInt8: return 1;
    case PlyType::Int16: case PlyType::UInt16: return 2;
    case PlyType::Int32: case PlyType::UInt32: case PlyType::Float32: return 4;
    case PlyType::Float64: return 8;
  }
  return 8;
}
bool is_integer(PlyType t) { return t != PlyType::Float32 && t != PlyType::Float64; }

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

// What a property feeds in the mesh.
enum class Target : std::uint8_t { None, X, Y, Z, NX, NY, NZ, U, V, R, G, B, VertexIndices, Texcoords };

struct Property {
  std::string name;
  long line = 0;  // of its header line
  bool list = false;
  PlyType type = PlyType::Float32;        // scalar type, or list item type
  PlyType count_type = PlyType::UInt8;    // list count type
  Target target = Target::None;
};

struct Element {
  std::string name;
  std::uint64_t count = 0;
  std::vector<Property> props;
  long line = 0;  // of its header line
};

Target vertex_target(std::string_view n) {
  if (n == "x") return Target::X;
  if (n == "y") return Target::Y;
  if (n == "z") return Target::Z;
  if (n == "nx") return Target::NX;
  if (n == "ny") return Target::NY;
  if (n == "nz") return Target::NZ;
  if (n == "u" || n == "s" || n == "texture_u" || n == "texture_s") return Target::U;
  if (n == "v" || n == "t" || n == "texture_v" || n == "texture_t") return Target::V;
  if (n == "red" || n == "r" || n == "diffuse_red") return Target::R;
  if (n == "green" || n == "g" || n == "diffuse_green") return Target::G;
  if (n == "blue" || n == "b" || n == "diffuse_blue") return Target::B;
  return Target::None;
}

// Colour values in [0, 1]: integer channels are divided by their type's maximum.
double color_divisor(PlyType t) {
  switch (t) {
    case PlyType::UInt8: case PlyType::Int8: return 255.0;
    case PlyType::UInt16: case PlyType::Int16: return 65535.0;
    case PlyType::UInt32: case PlyType::Int32: return 4294967295.0;
    default: return 1.0;
  }
}

template <typename U>
U byteswap_bits(U v) {
  U r = 0;
  for (std::size_t i = 0; i < sizeof(U); ++i) {
    r = static_cast<U>((r << 8) | (v & 0xff));
    v = static_cast<U>(v >> 8);
  }
  return r;
}

template <typename T, typename U>
T load(const unsigned char* p, bool swap) {
  static_assert(sizeof(T) == sizeof(U));
  U bits;
  std::memcpy(&bits, p, sizeof bits);
  if (swap) bits = byteswap_bits(bits);
  T v;
  std::memcpy(&v, &bits, sizeof v);
  return v;
}

// One binary value of type t at q, its bytes swapped when the file's order is not the machine's.
double ply_binary_value(PlyType t, const unsigned char* q, bool swap) {
  switch (t) {
    case PlyType::Int8: return static_cast<double>(static_cast<std::int8_t>(*q));
    case PlyType::UInt8: return static_cast<double>(*q);
    case PlyType::Int16: return static_cast<double>(load<std::int16_t, std::uint16_t>(q, swap));
    case PlyType::UInt16: return static_cast<double>(load<std::uint16_t, std::uint16_t>(q, swap));
    case PlyType::Int32: return static_cast<double>(load<std::int32_t, std::uint32_t>(q, swap));
    case PlyType::UInt32: return static_cast<double>(load<std::uint32_t, std::uint32_t>(q, swap));
    case PlyType::Float32: return static_cast<double>(load<float, std::uint32_t>(q, swap));
    case PlyType::Float64: return load<double, std::uint64_t>(q, swap);
  }
  return 0;
}

// The binary body: values at a cursor, errors naming the element and byte offset.
class BinaryReader {
 public:
  BinaryReader(std::string_view bytes, std::size_t offset, bool big_endian, const std::string& name)
      : begin_(reinterpret_cast<const unsigned char*>(bytes.data())),
        p_(begin_ + offset),
        end_(begin_ + bytes.size()),
        swap_(big_endian != (std::endian::native == std::endian::big)),
        name_(name) {}

  void begin_element(const Element& e, std::uint64_t index) {
    element_ = &e;
    index_ = index;
  }
  void end_element() {}

  double value(PlyType t) {
    const std::size_t n = type_size(t);
    if (static_cast<std::size_t>(end_ - p_) < n) error("the file ends inside the element");
    const unsigned char* q = p_;
    p_ += n;
    return ply_binary_value(t, q, swap_);
  }
  double finite_value(PlyType t) {
    const double v = value(t);
    if (!std::isfinite(v)) error("value is not a finite number");
    return v;
  }
  // A list count, checked against the bytes left so a corrupt count cannot allocate.
  std::uint64_t list_count(PlyType count_type, PlyType item_type) {
    const double c = value(count_type);
    if (c < 0) error("negative list count");
    const auto n = static_cast<std::uint64_t>(c);
    if (n > static_cast<std::uint64_t>(end_ - p_) / type_size(item_type))
      error("list of " + std::to_string(n) + " items runs past the end of the file");
    return n;
  }

  [[noreturn]] void error(const std::string& message) const {
    fail(name_ + ": element '" + element_->name + "' " + std::to_string(index_) + " (byte offset " +
         std::to_string(p_ - begin_) + "): " + message);
  }
  std::size_t remaining() const { return static_cast<std::size_t>(end_ - p_); }

 private:
  const unsigned char* begin_;
  const unsigned char* p_;
  const unsigned char* end_;
  bool swap_;
  const std::string& name_;
  const Element* element_ = nullptr;
  std::uint64_t index_ = 0;
};

// The ASCII body: one element per line, errors naming file:line.
class AsciiReader {
 public:
  AsciiReader(LineScanner& s) : s_(s) {}

  void begin_element(const Element& e, std::uint64_t) {
    // Elements start on a new line; blank lines between them are allowed.
    do {
      if (!s_.next_line()) fail(s_.name() + ": the file ends before all of element '" + e.name + "' is read");
    } while (s_.at_eol());
  }
  void end_element() { s_.expect_eol("the element's last property"); }

  double value(PlyType t) {
    if (s_.at_eol()) s_.error("the line ends before the element's properties do");
    if (!is_integer(t)) return s_.number("a property");
    long long v;
    const char* q = s_.p;
    if (!scan_integer(q, s_.eol, v) || (q < s_.eol && !is_blank(*q))) s_.error_at_token("expected an integer");
    s_.p = q;
    return static_cast<double>(v);
  }
  double finite_value(PlyType t) { return value(t); }
  std::uint64_t list_count(PlyType count_type, PlyType) {
    const double c = value(count_type);
    if (c < 0) s_.error("negative list count");
    // Each item takes at least two characters of the line.
    if (c > static_cast<double>(s_.eol - s_.p) / 2 + 1) s_.error("list count larger than the line");
    return static_cast<std::uint64_t>(c);
  }
  [[noreturn]] void error(const std::string& message) const { s_.error(message); }

 private:
  LineScanner& s_;
};

struct Header {
  PlyFormat format = PlyFormat::Ascii;
  std::vector<Element> elements;
  std::size_t body_offset = 0;
  std::optional<std::uint64_t> vertex_count;  // of the one element 'vertex', if any
};

// `file_size`: the bytes of the whole file when `bytes` is its beginning only (0: `bytes` is all).
Header parse_header(std::string_view bytes, const std::string& name, LineScanner& s, std::vector<std::string>* warnings,
                    std::uint64_t file_size = 0) {
  Header h;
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
      Element e;
      e.name = std::string(s.token());
      e.line = s.line();
      if (e.name.empty()) s.error("element needs a name");
      // A second element of a name would make its entries ambiguous (which 'vertex' do the
      // faces index?): refused, whatever the name.
      for (const Element& other : h.elements)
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
      Element& e = h.elements.back();
      Property p;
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
      for (const Property& other : e.props)
        if (other.name == p.name)
          s.error("the property of this name is declared a second time in its element (first at line " +
                  std::to_string(other.line) + ")");
      s.expect_eol("property");
      if (e.name == "vertex" && !p.list) p.target = vertex_target(p.name);
      if (e.name == "face" && p.list && (p.name == "vertex_indices" || p.name == "vertex_index")) {
        if (!is_integer(p.type)) s.error("face vertex indices must have an integer type");
        p.target = Target::VertexIndices;
      }
      if (e.name == "face" && p.list && p.name == "texcoord") p.target = Target::Texcoords;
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
  for (const Element& e : h.elements)
    if (e.name == "vertex") h.vertex_count = e.count;
  h.body_offset = static_cast<std::size_t>(s.next_line_start() - bytes.data());

  // Bound every count by the bytes that follow, before anything is allocated: a binary
  // element takes at least the sum of its scalar sizes (lists at least their count), an ASCII
  // one at least two characters per property.
  const std::uint64_t body = (file_size > 0 ? file_size : bytes.size()) - h.body_offset;
  std::uint64_t needed = 0;
  for (const Element& e : h.elements) {
    std::uint64_t min_size = 0;
    for (const Property& p : e.props)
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

template <typename Reader>
void read_body(Reader& r, const Header& h, Mesh& m, const std::string& name) {
  bool have_normals = false, have_uv = false, have_colors = false, face_uv = false;
  // Face indices name entries of the one 'vertex' element, whose count the header gives even when
  // the faces come first: every index is checked where it is read.
  const std::uint64_t vertex_count = h.vertex_count.value_or(0);
  std::vector<double> uv;
  for (const Element& e : h.elements) {
    const bool is_vertex = e.name == "vertex", is_face = e.name == "face";
    if (is_vertex) {
      bool hx = false, hy = false, hz = false;
      for (const Property& p : e.props) {
        hx |= p.target == Target::X;
        hy |= p.target == Target::Y;
        hz |= p.target == Target::Z;
        have_normals |= p.target == Target::NX || p.target == Target::NY || p.target == Target::NZ;
        have_uv |= p.target == Target::U || p.target == Target::V;
        have_colors |= p.target == Target::R || p.target == Target::G || p.target == Target::B;
      }
      if (!(hx && hy && hz)) fail(name + ": element 'vertex' needs properties x, y and z");
      m.positions.resize(e.count);
      if (have_normals) m.normals.resize(e.count);
      if (have_uv) m.texcoords.resize(e.count);
      if (have_colors) m.colors.assign(e.count, Vec3{1, 1, 1});
    }
    bool has_indices = false;
    for (const Property& p : e.props) {
      has_indices |= p.target == Target::VertexIndices;
      face_uv |= p.target == Target::Texcoords;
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
      for (const Property& p : e.props) {
        if (p.list) {
          const std::uint64_t n = r.list_count(p.count_type, p.type);
          if (p.target == Target::VertexIndices) {
            for (std::uint64_t k = 0; k < n; ++k) {
              const double v = r.value(p.type);
              if (v < 0 || v >= static_cast<double>(vertex_count) || v >= static_cast<double>(kNoIndex))
                r.error("vertex index " + std::to_string(static_cast<long long>(v)) + " out of range (" +
                        (h.vertex_count ? std::to_string(vertex_count) + " vertices" : std::string("the file has no element 'vertex'")) +
                        ")");
              m.position_indices.push_back(static_cast<std::uint32_t>(v));
            }
            corners += n;
          } else if (p.target == Target::Texcoords) {
            for (std::uint64_t k = 0; k < n; ++k) uv.push_back(r.finite_value(p.type));
            uv_values += n;
          } else {
            for (std::uint64_t k = 0; k < n; ++k) r.value(p.type);
          }
          continue;
        }
        const double v = p.target == Target::None ? r.value(p.type) : r.finite_value(p.type);
        if (!is_vertex) continue;
        switch (p.target) {
          case Target::X: m.positions[i].x = v; break;
          case Target::Y: m.positions[i].y = v; break;
          case Target::Z: m.positions[i].z = v; break;
          case Target::NX: m.normals[i].x = v; break;
          case Target::NY: m.normals[i].y = v; break;
          case Target::NZ: m.normals[i].z = v; break;
          case Target::U: m.texcoords[i].x = v; break;
          case Target::V: m.texcoords[i].y = v; break;
          case Target::R: m.colors[i].x = v / color_divisor(p.type); break;
          case Target::G: m.colors[i].y = v / color_divisor(p.type); break;
          case Target::B: m.colors[i].z = v / color_divisor(p.type); break;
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

// Per position, the single attribute index its corners use, or nothing if they disagree.
bool per_vertex_attribute(const Mesh& m, const std::vector<std::uint32_t>& idx, std::vector<std::uint32_t>& out) {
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

class Writer {
 public:
  Writer(PlyFormat f) : format_(f), swap_((f == PlyFormat::BinaryBigEndian) != (std::endian::native == std::endian::big)) {}
  void value(double v, bool last) {
    if (format_ == PlyFormat::Ascii) {
      ascii(v, last);
      return;
    }
    std::uint64_t bits;
    std::memcpy(&bits, &v, 8);
    if (swap_) bits = byteswap_bits(bits);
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
    if (swap_) v = byteswap_bits(v);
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

Mesh parse_ply(std::string_view bytes, const std::string& name, std::vector<std::string>* warnings) {
  LineScanner s(bytes, name);
  const Header h = parse_header(bytes, name, s, warnings);
  Mesh m;
  if (h.format == PlyFormat::Ascii) {
    AsciiReader r(s);
    read_body(r, h, m, name);
  } else {
    BinaryReader r(bytes, h.body_offset, h.format == PlyFormat::BinaryBigEndian, name);
    read_body(r, h, m, name);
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

std::string format_ply(const Mesh& mesh, PlyFormat format) {
  mesh.validate();
  std::vector<std::uint32_t> vn, vt;
  const bool normals = per_vertex_attribute(mesh, mesh.normal_indices, vn);
  const bool uvs = per_vertex_attribute(mesh, mesh.texcoord_indices, vt);
  const bool colors = !mesh.colors.empty();
  std::uint32_t max_face = 0;
  for (std::size_t f = 0; f < mesh.face_count(); ++f) max_face = std::max(max_face, mesh.face_size(f));
  const bool byte_count = max_face <= 255;

  Writer w(format);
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

// ---- The streamed body (detail/ply_stream.h) ----------------------------------------------------

namespace {

// BinaryReader's values from a file read in chunks: the same checks, the offset counted in the file.
class ChunkedBinaryReader {
 public:
  ChunkedBinaryReader(std::FILE* f, std::uint64_t offset, std::uint64_t file_size, bool big_endian, const std::string& name)
      : f_(f), offset_(offset), size_(file_size), swap_(big_endian != (std::endian::native == std::endian::big)), name_(name) {
    if (std::fseek(f_, static_cast<long>(offset), SEEK_SET) != 0) fail_io(name + ": cannot seek in the file");
  }
  void begin_element(const Element& e, std::uint64_t index) {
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
  const Element* element_ = nullptr;
  std::uint64_t index_ = 0;
};

// The header of a binary PLY file, from its first chunk.
Header streamed_header(const InputFile& file, const std::string& path) {
  std::string head(static_cast<std::size_t>(std::min<std::uint64_t>(file.size(), std::uint64_t{1} << 20)), '\0');
  head.resize(std::fread(head.data(), 1, head.size(), file.file()));
  if (head.find("end_header") == std::string::npos) fail(path + ": the PLY header does not end in its first MiB");
  LineScanner s(head, path);
  const Header h = parse_header(head, path, s, nullptr, file.size());
  if (h.format == PlyFormat::Ascii) fail(path + ": an ASCII PLY body is read whole");
  return h;
}

// What read_body checks of the elements before their entries, and the layout.
ply_detail::PlyBodyLayout ply_layout_of(const Header& h, const std::string& name) {
  ply_detail::PlyBodyLayout l;
  for (const Element& e : h.elements) {
    if (e.name == "vertex") {
      bool hx = false, hy = false, hz = false;
      for (const Property& p : e.props) {
        hx |= p.target == Target::X;
        hy |= p.target == Target::Y;
        hz |= p.target == Target::Z;
        l.normals |= p.target == Target::NX || p.target == Target::NY || p.target == Target::NZ;
        l.vertex_uvs |= p.target == Target::U || p.target == Target::V;
        l.colors |= p.target == Target::R || p.target == Target::G || p.target == Target::B;
      }
      if (!(hx && hy && hz)) fail(name + ": element 'vertex' needs properties x, y and z");
      l.vertices = e.count;
    }
    bool has_indices = false;
    for (const Property& p : e.props) {
      has_indices |= p.target == Target::VertexIndices;
      l.face_uvs |= p.target == Target::Texcoords;
    }
    if (e.name == "face" && !has_indices) fail(name + ": element 'face' has no vertex_indices list");
    if (e.name == "face") l.faces = e.count;
  }
  return l;
}

}  // namespace

namespace ply_detail {

PlyBodyLayout ply_body_layout(const std::string& path) {
  const InputFile file(path);
  return ply_layout_of(streamed_header(file, path), path);
}

void walk_ply_body(const std::string& path, const PlyVertexVisit* on_vertex, const PlyFaceVisit* on_face) {
  const InputFile file(path);
  const Header h = streamed_header(file, path);
  const PlyBodyLayout l = ply_layout_of(h, path);
  ChunkedBinaryReader r(file.file(), h.body_offset, file.size(), h.format == PlyFormat::BinaryBigEndian, path);
  // read_body's loop, visiting instead of storing (the same checks, in the same order).
  const std::uint64_t vertex_count = h.vertex_count.value_or(0);
  bool face_uv = false;
  std::vector<std::uint32_t> indices;
  std::vector<double> uv;
  for (const Element& e : h.elements) {
    const bool is_vertex = e.name == "vertex", is_face = e.name == "face";
    for (const Property& p : e.props) face_uv |= p.target == Target::Texcoords;
    if (e.props.empty()) continue;
    for (std::uint64_t i = 0; i < e.count; ++i) {
      r.begin_element(e, i);
      PlyVertex v;
      indices.clear();
      uv.clear();
      std::size_t corners = 0;
      for (const Property& p : e.props) {
        if (p.list) {
          const std::uint64_t n = r.list_count(p.count_type, p.type);
          if (p.target == Target::VertexIndices) {
            for (std::uint64_t k = 0; k < n; ++k) {
              const double x = r.value(p.type);
              if (x < 0 || x >= static_cast<double>(vertex_count) || x >= static_cast<double>(kNoIndex))
                r.error("vertex index out of range");
              indices.push_back(static_cast<std::uint32_t>(x));
            }
            corners += n;
          } else if (p.target == Target::Texcoords) {
            for (std::uint64_t k = 0; k < n; ++k) uv.push_back(r.finite_value(p.type));
          } else {
            for (std::uint64_t k = 0; k < n; ++k) r.value(p.type);
          }
          continue;
        }
        const double x = p.target == Target::None ? r.value(p.type) : r.finite_value(p.type);
        if (!is_vertex) continue;
        switch (p.target) {
          case Target::X: v.position.x = x; break;
          case Target::Y: v.position.y = x; break;
          case Target::Z: v.position.z = x; break;
          case Target::NX: v.normal.x = x; break;
          case Target::NY: v.normal.y = x; break;
          case Target::NZ: v.normal.z = x; break;
          case Target::U: v.uv.x = x; break;
          case Target::V: v.uv.y = x; break;
          case Target::R: v.color.x = x / color_divisor(p.type); break;
          case Target::G: v.color.y = x / color_divisor(p.type); break;
          case Target::B: v.color.z = x / color_divisor(p.type); break;
          default: break;
        }
      }
      if (is_face && face_uv && uv.size() != 2 * corners) r.error("texcoord list size");
      if (is_vertex && on_vertex) (*on_vertex)(static_cast<std::size_t>(i), v);
      if (is_face && on_face) (*on_face)(static_cast<std::size_t>(i), indices, l.face_uvs ? std::span<const double>(uv) : std::span<const double>{});
    }
  }
}

}  // namespace ply_detail

}  // namespace softgfx
