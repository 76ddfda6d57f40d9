// The streaming share reader's sources (mesh_share.cpp only): an OBJ file's or text's lines one at
// a time from 1 MiB chunks, a binary PLY body an element at a time (ply_stream.h), each as the
// passes of the share reader need them — a summary that validates everything, the faces, the
// vertices, both in an order where a face's vertices come first, and the kept elements.
// Invariant: after a summary that succeeded, every later pass sees the same faces and vertices
// (the summary pass is the one that validates; the others only read).
#pragma once

#include <algorithm>
#include <cstdio>
#include <memory>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include <softgfx/geometry/detail/drawn_triangles.h>
#include <softgfx/geometry/detail/line_scanner.h>
#include <softgfx/geometry/detail/obj_vertex_line.h>
#include <softgfx/geometry/detail/ply_stream.h>
#include <softgfx/geometry/mesh.h>
#include <softgfx/math/mat.h>
#include <softgfx/geometry/mesh_share.h>
#include <softgfx/util/error.h>
#include <softgfx/util/input_file.h>

namespace softgfx::share_detail {

// The OBJ lines of a file or of text in memory, one at a time (without '\n'; a '\r' before it
// stays, as LineScanner strips it).  A file is read in chunks: the memory is a chunk and the
// longest line, never the file.
class ShareLines {
 public:
  explicit ShareLines(std::string_view text) : text_(text) {}
  explicit ShareLines(const std::string& path) : file_(std::make_unique<InputFile>(path)) {}

  bool next(std::string_view& line) {
    if (!file_) {
      if (pos_ >= text_.size()) return false;
      const std::size_t nl = text_.find('\n', pos_);
      const std::size_t e = nl == std::string_view::npos ? text_.size() : nl;
      line = text_.substr(pos_, e - pos_);
      pos_ = nl == std::string_view::npos ? text_.size() : nl + 1;
      return true;
    }
    for (;;) {
      const std::size_t nl = buffer_.find('\n', pos_);
      if (nl != std::string::npos) {
        line = std::string_view(buffer_).substr(pos_, nl - pos_);
        pos_ = nl + 1;
        return true;
      }
      if (eof_) {
        if (pos_ >= buffer_.size()) return false;
        line = std::string_view(buffer_).substr(pos_);
        pos_ = buffer_.size();
        return true;
      }
      buffer_.erase(0, pos_);
      pos_ = 0;
      const std::size_t have = buffer_.size();
      buffer_.resize(have + kChunk);
      const std::size_t got = std::fread(buffer_.data() + have, 1, kChunk, file_->file());
      buffer_.resize(have + got);
      if (got < kChunk) {
        if (std::ferror(file_->file())) fail_io("cannot read a mesh file: read error");
        eof_ = true;
      }
    }
  }

 private:
  static constexpr std::size_t kChunk = std::size_t{1} << 20;
  std::string_view text_;
  std::unique_ptr<InputFile> file_;
  std::string buffer_;
  std::size_t pos_ = 0;
  bool eof_ = false;
};

// Where the streaming reader gives up (a statement it does not take, or an error): the whole
// read then decides, with its own messages.
struct NotStreamed {};

// One OBJ line, classified as ObjParser::parse does.
enum class ObjLine { Blank, Vertex, Normal, Texcoord, Face, Ignored };

inline ObjLine classify_obj_line(LineScanner& s) {
  s.skip_blanks();
  if (s.p == s.eol || *s.p == '#') return ObjLine::Blank;
  const char c0 = *s.p;
  const char c1 = s.p + 1 < s.eol ? s.p[1] : ' ';
  if (c0 == 'v' && is_blank(c1)) {
    s.p += 1;
    return ObjLine::Vertex;
  }
  if (c0 == 'f' && is_blank(c1)) {
    s.p += 1;
    return ObjLine::Face;
  }
  if (c0 == 'v' && c1 == 'n' && (s.p + 2 == s.eol || is_blank(s.p[2]))) {
    s.p += 2;
    return ObjLine::Normal;
  }
  if (c0 == 'v' && c1 == 't' && (s.p + 2 == s.eol || is_blank(s.p[2]))) {
    s.p += 2;
    return ObjLine::Texcoord;
  }
  // Object and group names and smoothing groups change nothing that a share draws; materials and
  // every other statement are left to the whole read.
  const std::string_view kw = s.token();
  if (kw == "o" || kw == "g" || kw == "s") return ObjLine::Ignored;
  throw NotStreamed{};
}

// An index of a face corner resolved as obj_io's resolve() does (out of range: the whole read).
inline std::uint32_t resolve_index(long long i, std::size_t count) {
  const auto n = static_cast<long long>(count);
  const long long r = i > 0 ? i - 1 : n + i;
  if (i == 0 || r < 0 || r >= n) throw NotStreamed{};
  return static_cast<std::uint32_t>(r);
}

// A face line's corners (ObjParser::face's syntax): position, texcoord and normal indices.
struct FaceCorners {
  std::vector<std::uint32_t> v, t, n;
};
inline void scan_face(LineScanner& s, std::size_t positions, std::size_t texcoords, std::size_t normals, FaceCorners& out) {
  out.v.clear();
  out.t.clear();
  out.n.clear();
  while (!s.at_eol()) {
    long long i;
    if (!scan_integer(s.p, s.eol, i)) throw NotStreamed{};
    out.v.push_back(resolve_index(i, positions));
    std::uint32_t t = kNoIndex, n = kNoIndex;
    if (s.p < s.eol && *s.p == '/') {
      ++s.p;
      if (s.p < s.eol && *s.p != '/') {
        if (!scan_integer(s.p, s.eol, i)) throw NotStreamed{};
        t = resolve_index(i, texcoords);
      }
      if (s.p < s.eol && *s.p == '/') {
        ++s.p;
        if (!scan_integer(s.p, s.eol, i)) throw NotStreamed{};
        n = resolve_index(i, normals);
      } else if (t == kNoIndex) {
        throw NotStreamed{};
      }
    }
    if (s.p < s.eol && !is_blank(*s.p)) throw NotStreamed{};
    out.t.push_back(t);
    out.n.push_back(n);
  }
  if (out.v.empty() || out.v.size() >= kNoIndex / 2) throw NotStreamed{};
}

inline std::size_t face_triangles(std::size_t corners) { return corners >= 3 ? corners - 2 : 0; }

// The element counts of a walk so far (the indices the next elements get).
struct ObjLineCounts {
  std::size_t positions = 0, texcoords = 0, normals = 0, faces = 0;
};

// The walk every pass over the OBJ lines shares: the first line's byte order mark, each line
// classified as ObjParser::parse does, the running counts, and each face's corners resolved against
// them.  The visitor gets vertex(i, sc), normal(i, sc) and texcoord(i, sc) with the scanner past the
// keyword, and, with kFaces, face(f, corners) (without, face lines are not read).
template <bool kFaces, class Visitor>
ObjLineCounts walk_obj_lines(ShareLines& lines, Visitor& visitor) {
  ObjLineCounts c;
  std::string_view line;
  FaceCorners fc;
  bool first_line = true;
  while (lines.next(line)) {
    if (first_line && line.substr(0, 3) == "\xEF\xBB\xBF") line.remove_prefix(3);
    // (A scanner of one line would skip a byte order mark that starts a later line; the whole
    // reader does not.)
    if (line.substr(0, 3) == "\xEF\xBB\xBF") throw NotStreamed{};
    first_line = false;
    LineScanner sc(line, "");
    sc.next_line();
    switch (classify_obj_line(sc)) {
      case ObjLine::Vertex:
        visitor.vertex(c.positions++, sc);
        break;
      case ObjLine::Normal:
        visitor.normal(c.normals++, sc);
        break;
      case ObjLine::Texcoord:
        visitor.texcoord(c.texcoords++, sc);
        break;
      case ObjLine::Face:
        if constexpr (kFaces) {
          scan_face(sc, c.positions, c.texcoords, c.normals, fc);
          visitor.face(c.faces++, fc);
        }
        break;
      case ObjLine::Blank:
      case ObjLine::Ignored:
        break;
    }
  }
  return c;
}

// The streaming reader's passes over `open()`'s lines.  nullopt where it gives up.
template <class Open>
std::optional<MeshFileSummary> stream_summary(Open open, const Mat4& transform) {
  try {
    ShareLines lines = open();
    // The pass that validates: every statement as ObjParser reads it.
    struct Summarize {
      MeshFileSummary& s;
      const Mat4& transform;
      share_detail::DrawnTriangleCount drawn;
      bool every_t = true, every_n = true;
      void vertex(std::size_t, LineScanner& sc) {
        const ObjVertexLine v = scan_obj_vertex_line(sc);
        s.colors = s.colors || v.has_color();
        s.bounds.add(v.position);
        s.world_bounds.add(apply_affine(transform, v.position));
      }
      void normal(std::size_t, LineScanner& sc) {
        for (int k = 0; k < 3; ++k) sc.number("");
        sc.expect_eol("");
      }
      void texcoord(std::size_t, LineScanner& sc) {
        sc.number("");
        double v = 0, w = 0;
        if (sc.optional_number(v, "")) sc.optional_number(w, "");
        sc.expect_eol("");
      }
      void face(std::size_t, const FaceCorners& fc) {
        s.corners += fc.v.size();
        s.triangles += face_triangles(fc.v.size());
        if (!drawn.add_face(fc.v, fc.t, fc.n)) throw NotStreamed{};
        every_t = every_t && std::find(fc.t.begin(), fc.t.end(), kNoIndex) == fc.t.end();
        every_n = every_n && std::find(fc.n.begin(), fc.n.end(), kNoIndex) == fc.n.end();
      }
    };
    MeshFileSummary s;
    Summarize visitor{s, transform, {}};
    const ObjLineCounts c = walk_obj_lines<true>(lines, visitor);
    s.positions = c.positions;
    s.texcoords = c.texcoords;
    s.normals = c.normals;
    s.faces = c.faces;
    if (s.positions >= kNoIndex || s.corners >= kNoIndex || s.faces >= kNoIndex) throw NotStreamed{};
    s.uvs = s.faces > 0 && visitor.every_t;
    s.own_normals = s.faces > 0 && visitor.every_n;
    s.drawn_triangles = visitor.drawn.drawn(s.triangles, s.uvs, s.own_normals);
    s.streamed = true;
    return s;
  } catch (const NotStreamed&) {
    return std::nullopt;
  } catch (const Error& e) {
    if (e.kind() == ErrorKind::Io) throw;
    return std::nullopt;  // (a malformed line: the whole read names it)
  }
}

// What pass 4 keeps: per file position, texture coordinate and normal its new index, or kNoIndex.
struct KeptElements {
  std::vector<std::uint32_t> positions, texcoords, normals;
  bool colors = false;  // some vertex of the file has a colour
};

// Calls visit(f, corners) for every face line, after the summary pass has validated the text; with
// keep and kept, also copies the vertex elements keep marks into kept.
template <class Visit>
void for_each_face_line(ShareLines lines, Visit visit, const KeptElements* keep = nullptr, Mesh* kept = nullptr) {
  struct FacesAndKept {
    Visit& visit;
    const KeptElements* keep;
    Mesh* kept;
    void vertex(std::size_t i, LineScanner& sc) {
      if (!kept || keep->positions[i] == kNoIndex) return;
      const ObjVertexLine v = scan_obj_vertex_line(sc);
      kept->positions.push_back(v.position);
      if (keep->colors) kept->colors.push_back(v.color());
    }
    void normal(std::size_t i, LineScanner& sc) {
      if (!kept || keep->normals.empty() || keep->normals[i] == kNoIndex) return;
      Vec3 n;
      n.x = sc.number("");
      n.y = sc.number("");
      n.z = sc.number("");
      kept->normals.push_back(n);
    }
    void texcoord(std::size_t i, LineScanner& sc) {
      if (!kept || keep->texcoords.empty() || keep->texcoords[i] == kNoIndex) return;
      Vec2 t;
      t.x = sc.number("");
      double v = 0;
      sc.optional_number(v, "");
      t.y = v;
      kept->texcoords.push_back(t);
    }
    void face(std::size_t f, const FaceCorners& fc) { visit(f, fc); }
  };
  FacesAndKept visitor{visit, keep, kept};
  walk_obj_lines<true>(lines, visitor);
}

// Calls on_vertex(p, position) for every vertex line and, with kWithFaces, on_face(f, corners) for
// every face line (after the summary pass validated the text).
template <bool kWithFaces, class OnVertex, class OnFace>
void for_each_vertex_and_face(ShareLines lines, OnVertex on_vertex, OnFace on_face) {
  struct VerticesAndFaces {
    OnVertex& on_vertex;
    OnFace& on_face;
    void vertex(std::size_t i, LineScanner& sc) { on_vertex(i, scan_obj_vertex_line(sc).position); }
    void normal(std::size_t, LineScanner&) {}
    void texcoord(std::size_t, LineScanner&) {}
    void face(std::size_t f, const FaceCorners& fc) { on_face(f, fc); }
  };
  VerticesAndFaces visitor{on_vertex, on_face};
  walk_obj_lines<kWithFaces>(lines, visitor);
}

// The streaming reader's view of an OBJ file or text: its passes (a fresh ShareLines each).
template <class Open>
class ObjShareSource {
 public:
  explicit ObjShareSource(Open open) : open_(open) {}
  std::optional<MeshFileSummary> summary(const Mat4& transform) { return stream_summary(open_, transform); }
  template <class F> void faces(F visit) { for_each_face_line(open_(), visit); }
  template <class V> void vertices(V visit) {
    for_each_vertex_and_face<false>(open_(), visit, [](std::size_t, const FaceCorners&) {});
  }
  // A face's positions come before it in an OBJ file: one pass.
  template <class V, class F> void vertices_and_faces(V on_vertex, F on_face) {
    for_each_vertex_and_face<true>(open_(), on_vertex, on_face);
  }
  template <class F> void keep(const KeptElements& keep, Mesh& kept, F visit) { for_each_face_line(open_(), visit, &keep, &kept); }

 private:
  Open open_;
};

// The same of a binary PLY file (detail/ply_stream.h).  A PLY vertex carries its normal and
// texture coordinate (their indices are the position's), unless the faces carry texcoord lists
// (one per corner, numbered in file order).
class PlyShareSource {
 public:
  explicit PlyShareSource(const std::string& path) : path_(path) {}
  std::optional<MeshFileSummary> summary(const Mat4& transform) {
    try {
      layout_ = ply_detail::ply_body_layout(path_);
      MeshFileSummary s;
      share_detail::DrawnTriangleCount drawn;
      bool drawable = true;
      const ply_detail::PlyVertexVisit v = [&](std::size_t, const ply_detail::PlyVertex& x) {
        s.bounds.add(x.position);
        s.world_bounds.add(apply_affine(transform, x.position));
      };
      const ply_detail::PlyFaceVisit f = [&](std::size_t, std::span<const std::uint32_t> idx, std::span<const double>) {
        ++s.faces;
        s.corners += idx.size();
        s.triangles += face_triangles(idx.size());
        // A PLY file's normals and vertex texture coordinates are per position; face texture
        // coordinates are per corner, each its own (parse_ply).
        const std::uint32_t corner[3] = {0, 1, 2};
        const std::span<const std::uint32_t> t = layout_.face_uvs && idx.size() == 3 ? std::span<const std::uint32_t>(corner) : idx;
        drawable = drawable && drawn.add_face(idx, t, idx);
      };
      ply_detail::walk_ply_body(path_, &v, &f);
      if (s.corners >= kNoIndex || !drawable) return std::nullopt;
      s.positions = layout_.vertices;
      s.texcoords = layout_.face_uvs ? s.corners : layout_.vertex_uvs ? s.positions : 0;
      s.normals = layout_.normals ? s.positions : 0;
      s.uvs = (layout_.face_uvs || layout_.vertex_uvs) && s.corners > 0;
      s.own_normals = layout_.normals && s.corners > 0;
      s.drawn_triangles = drawn.drawn(s.triangles, s.uvs, s.own_normals);
      s.colors = layout_.colors;
      s.streamed = true;
      return s;
    } catch (const Error& e) {
      if (e.kind() == ErrorKind::Io) throw;
      return std::nullopt;  // (the whole read names what is wrong)
    }
  }
  template <class F> void faces(F visit) { walk(nullptr, &visit, nullptr); }
  template <class V> void vertices(V visit) {
    const ply_detail::PlyVertexVisit v = [&](std::size_t i, const ply_detail::PlyVertex& x) { visit(i, x.position); };
    ply_detail::walk_ply_body(path_, &v, nullptr);
  }
  // The faces may come before the vertices in a PLY file: two walks.
  template <class V, class F> void vertices_and_faces(V on_vertex, F on_face) {
    vertices(on_vertex);
    faces(on_face);
  }
  template <class F> void keep(const KeptElements& keep, Mesh& kept, F visit) { walk(&keep, &visit, &kept); }

 private:
  // One walk: the faces as FaceCorners to `visit` and, with `kept`, the kept elements into it.
  template <class F>
  void walk(const KeptElements* keep, F* visit, Mesh* kept) {
    FaceCorners fc;
    std::size_t corner = 0;
    const ply_detail::PlyFaceVisit f = [&](std::size_t i, std::span<const std::uint32_t> idx, std::span<const double> uv) {
      fc.v.assign(idx.begin(), idx.end());
      fc.t.clear();
      fc.n.clear();
      for (std::size_t k = 0; k < idx.size(); ++k, ++corner) {
        const auto c = static_cast<std::uint32_t>(corner);
        fc.t.push_back(layout_.face_uvs ? c : layout_.vertex_uvs ? idx[k] : kNoIndex);
        fc.n.push_back(layout_.normals ? idx[k] : kNoIndex);
        if (kept && layout_.face_uvs && !keep->texcoords.empty() && keep->texcoords[c] != kNoIndex)
          kept->texcoords.push_back({uv[2 * k], uv[2 * k + 1]});
      }
      (*visit)(i, fc);
    };
    const ply_detail::PlyVertexVisit v = [&](std::size_t i, const ply_detail::PlyVertex& x) {
      if (keep->positions[i] != kNoIndex) {
        kept->positions.push_back(x.position);
        if (keep->colors) kept->colors.push_back(x.color);
      }
      if (!keep->normals.empty() && keep->normals[i] != kNoIndex) kept->normals.push_back(x.normal);
      if (!layout_.face_uvs && !keep->texcoords.empty() && keep->texcoords[i] != kNoIndex) kept->texcoords.push_back(x.uv);
    };
    ply_detail::walk_ply_body(path_, kept ? &v : nullptr, &f);
  }
  std::string path_;
  ply_detail::PlyBodyLayout layout_;
};

}  // namespace softgfx::share_detail
