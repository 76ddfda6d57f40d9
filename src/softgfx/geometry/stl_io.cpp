// STL reading: the binary/ASCII decision by size, the two bodies, and corner welding (a hash map
// from exact coordinates to the first vertex that had them).
#include <softgfx/geometry/stl_io.h>

#include <cctype>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <unordered_map>

#include <softgfx/geometry/detail/line_scanner.h>
#include <softgfx/geometry/mesh_io.h>

namespace softgfx {

namespace {

constexpr std::size_t kHeaderBytes = 84;
constexpr std::size_t kTriangleBytes = 50;

std::uint32_t read_u32le(const char* p) {
  const auto* b = reinterpret_cast<const unsigned char*>(p);
  return std::uint32_t{b[0]} | std::uint32_t{b[1]} << 8 | std::uint32_t{b[2]} << 16 | std::uint32_t{b[3]} << 24;
}
float read_f32le(const char* p) {
  const std::uint32_t u = read_u32le(p);
  float f;
  std::memcpy(&f, &u, sizeof f);
  return f;
}

// Joins corners of exactly equal coordinates (−0 and +0 count as equal) into one vertex.
class Welder {
 public:
  explicit Welder(Mesh& mesh) : mesh_(mesh) {}
  std::uint32_t vertex(Vec3 p) {
    const Key k{p.x + 0.0, p.y + 0.0, p.z + 0.0};  // (+ 0.0 turns −0 into +0)
    const auto [it, inserted] = index_.try_emplace(k, static_cast<std::uint32_t>(mesh_.positions.size()));
    if (inserted) mesh_.positions.push_back(p);
    return it->second;
  }

 private:
  struct Key {
    double x, y, z;
    bool operator==(const Key&) const = default;
  };
  struct Hash {
    std::size_t operator()(const Key& k) const {
      std::uint64_t h = 1469598103934665603ull;
      for (double d : {k.x, k.y, k.z}) {
        std::uint64_t u;
        std::memcpy(&u, &d, sizeof u);
        h = (h ^ u) * 1099511628211ull;
        h ^= h >> 29;
      }
      return static_cast<std::size_t>(h);
    }
  };
  Mesh& mesh_;
  std::unordered_map<Key, std::uint32_t, Hash> index_;
};

Mesh parse_binary(std::string_view bytes, const std::string& name) {
  const std::size_t n = read_u32le(bytes.data() + 80);  // the size check made n·50 fit the file
  Mesh mesh;
  mesh.reserve(0, n, 3 * n);
  Welder weld(mesh);
  for (std::size_t t = 0; t < n; ++t) {
    const char* rec = bytes.data() + kHeaderBytes + t * kTriangleBytes + 12;  // past the normal
    std::uint32_t v[3];
    for (int c = 0; c < 3; ++c) {
      const Vec3 p{read_f32le(rec + 12 * c), read_f32le(rec + 12 * c + 4), read_f32le(rec + 12 * c + 8)};
      if (!std::isfinite(p.x) || !std::isfinite(p.y) || !std::isfinite(p.z))
        fail(name + ": triangle " + std::to_string(t) + ": vertex " + std::to_string(c) + " is not finite");
      v[c] = weld.vertex(p);
    }
    mesh.add_face({v[0], v[1], v[2]});
  }
  return mesh;
}

Mesh parse_ascii(std::string_view text, const std::string& name) {
  Mesh mesh;
  Welder weld(mesh);
  LineScanner s(text, name);
  // The states of the grammar, in the order their keywords come.
  enum class At { Start, Solid, Facet, Loop, EndLoop } at = At::Start;
  std::vector<std::uint32_t> loop;
  while (s.next_line()) {
    if (s.at_eol()) continue;
    const std::string_view kw = s.token();
    if (kw == "solid" && (at == At::Start)) {
      s.rest();  // the solid's name (any text)
      at = At::Solid;
    } else if (kw == "endsolid" && at == At::Solid) {
      s.rest();
      at = At::Start;
    } else if (kw == "facet" && at == At::Solid) {
      // "facet normal nx ny nz": the normal is checked but not kept (see the header).
      if (s.token() != "normal") s.error_at_token("expected 'normal' after 'facet'");
      for (const char* c : {"the normal's x", "the normal's y", "the normal's z"}) s.number(c);
      s.expect_eol("the facet normal");
      at = At::Facet;
    } else if (kw == "outer" && at == At::Facet) {
      if (s.token() != "loop") s.error_at_token("expected 'loop' after 'outer'");
      s.expect_eol("outer loop");
      loop.clear();
      at = At::Loop;
    } else if (kw == "vertex" && at == At::Loop) {
      const double x = s.number("x"), y = s.number("y"), z = s.number("z");
      s.expect_eol("the vertex");
      loop.push_back(weld.vertex({x, y, z}));
    } else if (kw == "endloop" && at == At::Loop) {
      if (loop.size() < 3) s.error("a facet needs at least 3 vertices, found " + std::to_string(loop.size()));
      mesh.add_face(loop);
      at = At::EndLoop;
    } else if (kw == "endfacet" && at == At::EndLoop) {
      at = At::Solid;
    } else {
      static constexpr const char* kExpected[] = {"'solid'", "'facet' or 'endsolid'", "'outer loop'",
                                                  "'vertex' or 'endloop'", "'endfacet'"};
      s.error("expected " + std::string(kExpected[static_cast<int>(at)]) + " (column 1 of the statement)");
    }
  }
  if (at != At::Start) s.error("the file ends inside a solid (missing 'endsolid')");
  return mesh;
}

bool starts_with_solid(std::string_view bytes) {
  std::size_t i = 0;
  while (i < bytes.size() && is_blank(bytes[i])) ++i;
  return bytes.substr(i, 5) == "solid" && (i + 5 == bytes.size() || std::isspace(static_cast<unsigned char>(bytes[i + 5])));
}

}  // namespace

bool is_binary_stl(std::string_view bytes) {
  if (bytes.size() < kHeaderBytes) return false;
  const std::uint64_t n = read_u32le(bytes.data() + 80);
  return kHeaderBytes + kTriangleBytes * n == bytes.size();
}

Mesh parse_stl(std::string_view bytes, const std::string& name, std::vector<std::string>* /*warnings*/) {
  if (is_binary_stl(bytes)) return parse_binary(bytes, name);
  if (starts_with_solid(bytes)) return parse_ascii(bytes, name);
  if (bytes.size() < kHeaderBytes)
    fail(name + ": not an STL file (" + std::to_string(bytes.size()) +
         " bytes: too short for a binary STL, and no ASCII 'solid' line)");
  const std::uint64_t n = read_u32le(bytes.data() + 80);
  fail(name + ": not an STL file (a binary STL of " + std::to_string(n) + " triangles has 84 + 50·" + std::to_string(n) +
       " = " + std::to_string(kHeaderBytes + kTriangleBytes * n) + " bytes, this file " + std::to_string(bytes.size()) +
       "; and it has no ASCII 'solid' line)");
}

Mesh read_stl(const std::string& path, std::vector<std::string>* warnings) {
  return parse_stl(read_file_bytes(path), path, warnings);
}

}  // namespace softgfx
