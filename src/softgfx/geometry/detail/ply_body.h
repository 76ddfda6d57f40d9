// The PLY body encodings (Turk 1994): binary values of the eight scalar types in either byte order,
// and the in-memory value reader per encoding that read_ply_body drives.  Invariant: no read passes
// the body's end, and no list count exceeds the bytes (ASCII: the line) left, so none can over-allocate.
#pragma once

#include <bit>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstring>
#include <string>
#include <string_view>

#include <softgfx/geometry/detail/line_scanner.h>
#include <softgfx/geometry/detail/ply_header.h>
#include <softgfx/util/error.h>

namespace softgfx::ply_detail {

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
inline double ply_binary_value(PlyType t, const unsigned char* q, bool swap) {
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

  void begin_element(const PlyElement& e, std::uint64_t index) {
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
  const PlyElement* element_ = nullptr;
  std::uint64_t index_ = 0;
};

// The ASCII body: one element per line, errors naming file:line.
class AsciiReader {
 public:
  AsciiReader(LineScanner& s) : s_(s) {}

  void begin_element(const PlyElement& e, std::uint64_t) {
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

}  // namespace softgfx::ply_detail
