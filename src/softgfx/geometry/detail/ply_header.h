// The PLY header (Turk, "The PLY Polygon File Format", 1994): "ply", the format line, then element
// and property declarations up to end_header, read into the element layout both body readers use.
// Invariants: element and property names are unique; every count fits the body bytes that follow.
#pragma once

#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include <softgfx/geometry/detail/line_scanner.h>
#include <softgfx/geometry/ply_io.h>

namespace softgfx::ply_detail {

enum class PlyType : std::uint8_t { Int8, UInt8, Int16, UInt16, Int32, UInt32, Float32, Float64 };

inline std::size_t type_size(PlyType t) {
  switch (t) {
    case PlyType::Int8: case PlyType::UInt8: return 1;
    case PlyType::Int16: case PlyType::UInt16: return 2;
    case PlyType::Int32: case PlyType::UInt32: case PlyType::Float32: return 4;
    case PlyType::Float64: return 8;
  }
  return 8;
}
inline bool is_integer(PlyType t) { return t != PlyType::Float32 && t != PlyType::Float64; }

// What a property feeds in the mesh.
enum class PlyTarget : std::uint8_t { None, X, Y, Z, NX, NY, NZ, U, V, R, G, B, VertexIndices, Texcoords };

struct PlyProperty {
  std::string name;
  long line = 0;  // of its header line
  bool list = false;
  PlyType type = PlyType::Float32;        // scalar type, or list item type
  PlyType count_type = PlyType::UInt8;    // list count type
  PlyTarget target = PlyTarget::None;
};

struct PlyElement {
  std::string name;
  std::uint64_t count = 0;
  std::vector<PlyProperty> props;
  long line = 0;  // of its header line
};

// Colour values in [0, 1]: integer channels are divided by their type's maximum.
inline double color_divisor(PlyType t) {
  switch (t) {
    case PlyType::UInt8: case PlyType::Int8: return 255.0;
    case PlyType::UInt16: case PlyType::Int16: return 65535.0;
    case PlyType::UInt32: case PlyType::Int32: return 4294967295.0;
    default: return 1.0;
  }
}

struct PlyHeader {
  PlyFormat format = PlyFormat::Ascii;
  std::vector<PlyElement> elements;
  std::size_t body_offset = 0;
  std::optional<std::uint64_t> vertex_count;  // of the one element 'vertex', if any
};

// Reads the header from s (a scanner over `bytes`) and bounds every element's count by the bytes
// that follow, before anything is allocated.  `file_size`: the bytes of the whole file when `bytes`
// is its beginning only (0: `bytes` is all).  Unknown header lines are skipped with one warning.
PlyHeader parse_ply_header(std::string_view bytes, const std::string& name, LineScanner& s,
                           std::vector<std::string>* warnings, std::uint64_t file_size = 0);

}  // namespace softgfx::ply_detail
