// OFF reading: the keyword's prefixes say which vertex fields follow, then a token stream over
// the lines (comments skipped) feeds the counts, the vertices and the faces.
#include <softgfx/geometry/off_io.h>

#include <algorithm>

#include <softgfx/geometry/detail/line_scanner.h>
#include <softgfx/geometry/mesh_io.h>

namespace softgfx {

namespace {

// The tokens of an OFF file across line breaks, each error naming the line of its token.
class Tokens {
 public:
  Tokens(std::string_view text, const std::string& name) : s_(text, name) {}
  bool at_end() {
    while (s_.at_eol())
      if (!s_.next_line()) return true;
    return false;
  }
  std::string_view token(const char* what) {
    if (at_end()) s_.error(std::string("the file ends where ") + what + " should be");
    return s_.token();
  }
  double number(const char* what) {
    if (at_end()) s_.error(std::string("the file ends where ") + what + " should be");
    return s_.number(what);
  }
  long long integer(const char* what, long long lo, long long hi) {
    if (at_end()) s_.error(std::string("the file ends where ") + what + " should be");
    long long v = 0;
    s_.skip_blanks();
    const char* start = s_.p;
    if (!scan_integer(s_.p, s_.eol, v) || (s_.p < s_.eol && !is_blank(*s_.p))) {
      s_.p = start;
      s_.error_at_token(std::string("expected a whole number for ") + what);
    }
    if (v < lo || v > hi) {
      s_.p = start;
      s_.error_at_token(std::string(what) + " must be from " + std::to_string(lo) + " to " + std::to_string(hi));
    }
    return v;
  }
  // The tokens left on the current line (before a comment), the cursor unmoved.
  std::size_t tokens_on_line() {
    const char* keep = s_.p;
    std::size_t n = 0;
    while (!s_.at_eol()) {
      s_.token();
      ++n;
    }
    s_.p = keep;
    return n;
  }
  // True when more tokens follow on the current line (before a comment).
  bool more_on_line() { return !s_.at_eol(); }
  void skip_line() { s_.p = s_.eol; }
  void start() { s_.next_line(); }
  LineScanner& scanner() { return s_; }
  // The bytes from the cursor to the end of the text.
  std::size_t remaining(std::string_view text) const {
    return static_cast<std::size_t>(text.data() + text.size() - s_.p);
  }

 private:
  LineScanner s_;
};

}  // namespace

Mesh parse_off(std::string_view text, const std::string& name, std::vector<std::string>* warnings) {
  Tokens t(text, name);
  t.start();
  const std::string_view kw = t.token("the OFF keyword");
  // [ST][C][N][4][n]OFF: what each vertex line carries.
  std::string_view k = kw;
  const bool st = k.starts_with("ST");
  if (st) k.remove_prefix(2);
  const bool color = k.starts_with("C");
  if (color) k.remove_prefix(1);
  const bool normal = k.starts_with("N");
  if (normal) k.remove_prefix(1);
  if (k == "4OFF" || k == "nOFF") t.scanner().error("4OFF and nOFF (not 3D) are not read");
  if (k != "OFF") t.scanner().error("not an OFF file (expected the keyword OFF, COFF, NOFF, STOFF, ... on line 1)");
  if (t.more_on_line()) {
    if (t.token("") == "BINARY") t.scanner().error("binary OFF is not read (convert it to the text form)");
    t.scanner().error("unexpected text after the OFF keyword");
  }
  constexpr long long kMaxCount = 0x7fffffff;
  const long long nv = t.integer("the vertex count", 0, kMaxCount);
  const long long nf = t.integer("the face count", 0, kMaxCount);
  t.integer("the edge count", 0, kMaxCount * 4);
  // Each vertex takes at least 3 numbers of 2 bytes ("0 "), each face at least one: a count
  // beyond that cannot be true, and nothing is reserved from it.
  const std::size_t left = t.remaining(text);
  if (static_cast<unsigned long long>(nv) * 6 > left + 1 || static_cast<unsigned long long>(nf) * 2 > left + 1)
    t.scanner().error("the counts (" + std::to_string(nv) + " vertices, " + std::to_string(nf) +
                      " faces) do not fit in the " + std::to_string(left) + " bytes that follow");
  Mesh mesh;
  mesh.reserve(static_cast<std::size_t>(nv), static_cast<std::size_t>(nf), 0);
  bool codes = false;  // colours written as 0..255
  for (long long i = 0; i < nv; ++i) {
    const double x = t.number("x"), y = t.number("y"), z = t.number("z");
    mesh.add_vertex({x, y, z});
    if (normal) {
      const double a = t.number("nx"), b = t.number("ny"), c = t.number("nz");
      mesh.normals.push_back({a, b, c});
    }
    if (color) {
      const double r = t.number("red"), g = t.number("green"), b = t.number("blue");
      // r g b [a]: the alpha is there when the line holds more than the texture coordinates.
      if (t.tokens_on_line() > (st ? 2u : 0u)) t.number("alpha");
      codes = codes || r > 1 || g > 1 || b > 1;
      mesh.colors.push_back({r, g, b});
    }
    if (st) {
      const double u = t.number("u"), v = t.number("v");
      mesh.texcoords.push_back({u, v});
    }
  }
  if (codes)
    for (Vec3& c : mesh.colors) c = c / 255.0;
  bool face_colours = false;
  std::vector<std::uint32_t> face;
  for (long long f = 0; f < nf; ++f) {
    const long long n = t.integer("the face's vertex count", 0, nv);
    face.clear();
    for (long long c = 0; c < n; ++c)
      face.push_back(static_cast<std::uint32_t>(t.integer("a vertex index", 0, nv - 1)));
    // The rest of the line (a face colour) is not read.
    if (t.more_on_line()) {
      face_colours = true;
      t.skip_line();
    }
    if (normal || st)
      mesh.add_face(face, st ? std::span<const std::uint32_t>(face) : std::span<const std::uint32_t>{},
                    normal ? std::span<const std::uint32_t>(face) : std::span<const std::uint32_t>{});
    else
      mesh.add_face(face);
  }
  if (!t.at_end()) t.scanner().error_at_token("unexpected text after the last face");
  if (face_colours && warnings) warnings->push_back("face colours are not read");
  return mesh;
}

Mesh read_off(const std::string& path, std::vector<std::string>* warnings) {
  return parse_off(read_file_bytes(path), path, warnings);
}

}  // namespace softgfx
