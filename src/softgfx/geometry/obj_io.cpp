// Wavefront OBJ reading (one pass over the whole text, statements dispatched on their first
// letters) and writing.
#include <softgfx/geometry/obj_io.h>

#include <algorithm>
#include <charconv>
#include <filesystem>
#include <unordered_map>

#include <softgfx/geometry/detail/line_scanner.h>
#include <softgfx/geometry/detail/obj_vertex_line.h>
#include <softgfx/geometry/mesh_io.h>
#include <softgfx/geometry/mtl_io.h>

namespace softgfx {

namespace {

// Statements of the OBJ specification that carry no polygonal geometry; they are skipped.
bool skipped_statement(std::string_view kw) {
  static constexpr std::string_view kSkipped[] = {
      "l",     "p",       "s",       "curv", "curv2", "surf",   "cstype",     "deg",       "bmat",
      "step",  "parm",    "trim",    "hole", "scrv",  "sp",     "end",        "con",       "vp",
      "mg",    "lod",     "usemap",  "maplib", "shadow_obj", "trace_obj", "ctech", "stech", "bevel",
      "c_interp", "d_interp", "call", "csh", "bsp",  "bzp",    "cdc",        "cdp",       "res"};
  return std::find(std::begin(kSkipped), std::end(kSkipped), kw) != std::end(kSkipped);
}

// Resolves an OBJ index (1-based, or negative = relative to the `count` elements so far).
std::uint32_t resolve(long long i, std::size_t count, LineScanner& s, const char* what) {
  const auto n = static_cast<long long>(count);
  long long r = i > 0 ? i - 1 : n + i;
  if (i == 0) s.error(std::string(what) + " index 0 (OBJ indices start at 1)");
  if (r < 0 || r >= n)
    s.error(std::string(what) + " index " + std::to_string(i) + " out of range (" + std::to_string(n) + " " +
            (n == 1 ? std::string(what) : std::string_view(what) == "vertex" ? std::string("vertices") : std::string(what) + "s") +
            " defined so far)");
  return static_cast<std::uint32_t>(r);
}

class ObjParser {
 public:
  ObjParser(std::string_view text, const std::string& name, const ObjReadOptions& options,
            std::vector<std::string>* warnings)
      : s_(text, name), options_(options), warnings_(warnings) {
    // A cheap size guess saves most reallocations on large files: a typical "v" line is
    // ~25 bytes and there are about two faces per vertex.
    const std::size_t guess = text.size() / 64;
    m_.positions.reserve(guess);
    m_.face_offsets.reserve(2 * guess + 1);
    m_.position_indices.reserve(6 * guess);
  }

  Mesh parse() {
    while (s_.next_line()) {
      s_.skip_blanks();
      if (s_.p == s_.eol || *s_.p == '#') continue;
      const char c0 = *s_.p;
      const char c1 = s_.p + 1 < s_.eol ? s_.p[1] : ' ';
      // The hot statements first, recognised by their letters.
      if (c0 == 'v' && is_blank(c1)) {
        s_.p += 1;
        vertex();
      } else if (c0 == 'f' && is_blank(c1)) {
        s_.p += 1;
        face();
      } else if (c0 == 'v' && c1 == 'n' && (s_.p + 2 == s_.eol || is_blank(s_.p[2]))) {
        s_.p += 2;
        normal();
      } else if (c0 == 'v' && c1 == 't' && (s_.p + 2 == s_.eol || is_blank(s_.p[2]))) {
        s_.p += 2;
        texcoord();
      } else {
        statement();
      }
    }
    if (!m_.face_materials.empty() && m_.face_materials.size() < m_.face_count())
      m_.face_materials.resize(m_.face_count(), kNoIndex);
    return std::move(m_);
  }

 private:
  void vertex() {
    const ObjVertexLine v = scan_obj_vertex_line(s_);
    m_.positions.push_back(v.position);
    if (v.has_color()) {
      if (m_.colors.empty()) m_.colors.assign(m_.positions.size() - 1, Vec3{1, 1, 1});
      m_.colors.push_back(v.color());
    } else if (!m_.colors.empty()) {
      m_.colors.push_back({1, 1, 1});
    }
  }

  void normal() {
    Vec3 n;
    n.x = s_.number("x");
    n.y = s_.number("y");
    n.z = s_.number("z");
    s_.expect_eol("vn x y z");
    m_.normals.push_back(n);
  }

  void texcoord() {
    Vec2 t;
    t.x = s_.number("u");
    double v = 0, w = 0;
    if (s_.optional_number(v, "v")) s_.optional_number(w, "w");
    s_.expect_eol("vt u [v [w]]");
    t.y = v;
    m_.texcoords.push_back(t);
  }

  void face() {
    fv_.clear();
    ft_.clear();
    fn_.clear();
    bool any_t = false, any_n = false;
    while (!s_.at_eol()) {
      long long i;
      if (!scan_integer(s_.p, s_.eol, i)) s_.error_at_token("expected a vertex index");
      fv_.push_back(resolve(i, m_.positions.size(), s_, "vertex"));
      std::uint32_t t = kNoIndex, n = kNoIndex;
      if (s_.p < s_.eol && *s_.p == '/') {
        ++s_.p;
        if (s_.p < s_.eol && *s_.p != '/') {  // v/vt
          if (!scan_integer(s_.p, s_.eol, i)) s_.error_at_token("expected a texture coordinate index");
          t = resolve(i, m_.texcoords.size(), s_, "texture coordinate");
          any_t = true;
        }
        if (s_.p < s_.eol && *s_.p == '/') {  // v//vn or v/vt/vn
          ++s_.p;
          if (!scan_integer(s_.p, s_.eol, i)) s_.error_at_token("expected a normal index");
          n = resolve(i, m_.normals.size(), s_, "normal");
          any_n = true;
        } else if (t == kNoIndex) {
          s_.error("a face corner 'v/' needs a texture coordinate index");
        }
      }
      if (s_.p < s_.eol && !is_blank(*s_.p)) s_.error_at_token("malformed face corner");
      ft_.push_back(t);
      fn_.push_back(n);
    }
    if (fv_.empty()) s_.error("face without vertices");
    if (fv_.size() >= kNoIndex / 2) s_.error("face too large");
    m_.add_face(fv_, any_t ? std::span<const std::uint32_t>(ft_) : std::span<const std::uint32_t>{},
                any_n ? std::span<const std::uint32_t>(fn_) : std::span<const std::uint32_t>{});
    if (current_material_ != kNoIndex || !m_.face_materials.empty()) {
      if (m_.face_materials.empty()) m_.face_materials.assign(m_.face_count(), kNoIndex);
      m_.face_materials.back() = current_material_;
    }
  }

  void range(std::vector<FaceRange>& ranges, std::string name) {
    const auto f = static_cast<std::uint32_t>(m_.face_count());
    if (!ranges.empty() && ranges.back().first_face == f) ranges.back().name = std::move(name);
    else ranges.push_back({std::move(name), f});
  }

  void statement() {
    const std::string_view kw = s_.token();
    if (kw == "o") {
      range(m_.objects, std::string(s_.rest()));
    } else if (kw == "g") {
      const std::string_view names = s_.rest();
      range(m_.groups, names.empty() ? std::string("default") : std::string(names));
    } else if (kw == "usemtl") {
      const std::string_view n = s_.rest();
      if (n.empty()) s_.error("usemtl needs a material name");
      current_material_ = material(std::string(n));
    } else if (kw == "mtllib") {
      const std::string_view files = s_.rest();
      if (files.empty()) s_.error("mtllib needs a file name");
      if (options_.load_materials) mtllib(files);
    } else if (skipped_statement(kw)) {
      s_.p = s_.eol;
    } else {
      // Not quoted: a path that names some other file must not have its text echoed.
      s_.error("unknown statement (not an OBJ keyword)");
    }
  }

  std::uint32_t material(const std::string& name) {
    if (auto it = material_index_.find(name); it != material_index_.end()) return it->second;
    if (options_.load_materials && warnings_)
      warnings_->push_back(s_.name() + ":" + std::to_string(s_.line()) + ": material '" + name +
                           "' is not defined in a material library; using defaults");
    MeshMaterial mat;
    mat.name = name;
    return add_material(std::move(mat));
  }

  std::uint32_t add_material(MeshMaterial mat) {
    if (auto it = material_index_.find(mat.name); it != material_index_.end()) {
      m_.materials[it->second] = std::move(mat);  // a later definition replaces an earlier one
      return it->second;
    }
    const auto idx = static_cast<std::uint32_t>(m_.materials.size());
    material_index_.emplace(mat.name, idx);
    m_.materials.push_back(std::move(mat));
    return idx;
  }

  void mtllib(std::string_view files) {
    namespace fs = std::filesystem;
    // One file name with blanks in it, if such a file exists; else blank-separated names.
    std::vector<std::string> names;
    const fs::path whole = fs::path(options_.base_dir) / std::string(files);
    std::error_code ec;
    if (fs::is_regular_file(whole, ec)) {
      names.emplace_back(files);
    } else {
      LineScanner split(files, s_.name());
      split.next_line();
      for (std::string_view t = split.token(); !t.empty(); t = split.token()) names.emplace_back(t);
    }
    for (const std::string& n : names) {
      const std::string path = (fs::path(options_.base_dir) / n).string();
      std::string text;
      try {
        text = read_file_bytes(path, kMaxMaterialFileBytes, "a material library");
      } catch (const Error& e) {
        // A missing (or unreadable, or non-regular) library leaves the faces their default
        // material, as other OBJ readers do; a library over the size cap is an error.
        if (e.kind() != ErrorKind::Io) throw;
        if (warnings_)
          warnings_->push_back(s_.name() + ":" + std::to_string(s_.line()) + ": material library skipped: " + e.what());
        continue;
      }
      // map_Kd is relative to the library; keep it relative to the OBJ file instead.
      const fs::path library_dir = fs::path(n).parent_path();
      for (MeshMaterial& mat : parse_mtl(text, path)) {
        if (!mat.map_kd.empty() && !library_dir.empty() && fs::path(mat.map_kd).is_relative())
          mat.map_kd = (library_dir / mat.map_kd).string();
        add_material(std::move(mat));
      }
    }
  }

  LineScanner s_;
  const ObjReadOptions& options_;
  std::vector<std::string>* warnings_;
  Mesh m_;
  std::vector<std::uint32_t> fv_, ft_, fn_;
  std::uint32_t current_material_ = kNoIndex;
  std::unordered_map<std::string, std::uint32_t> material_index_;
};

void append_index(std::string& out, std::uint32_t i) {
  char buf[16];
  const auto r = std::to_chars(buf, buf + sizeof buf, i + 1);
  out.append(buf, r.ptr);
}

}  // namespace

Mesh parse_obj(std::string_view text, const std::string& name, const ObjReadOptions& options,
               std::vector<std::string>* warnings) {
  return ObjParser(text, name, options, warnings).parse();
}

Mesh read_obj(const std::string& path, std::vector<std::string>* warnings) {
  const std::string text = read_file_bytes(path);
  ObjReadOptions options;
  options.base_dir = parent_directory(path);
  return parse_obj(text, path, options, warnings);
}

std::string format_obj(const Mesh& mesh, const std::string& mtl_file) {
  mesh.validate();
  std::string out;
  out.reserve(32 * (mesh.positions.size() + mesh.normals.size() + mesh.texcoords.size()) + 12 * mesh.corner_count());
  if (!mtl_file.empty()) out += "mtllib " + mtl_file + "\n";
  for (std::size_t i = 0; i < mesh.positions.size(); ++i) {
    const Vec3 p = mesh.positions[i];
    if (mesh.colors.empty()) {
      append_statement(out, "v", {p.x, p.y, p.z});
    } else {
      const Vec3 c = mesh.colors[i];
      append_statement(out, "v", {p.x, p.y, p.z, c.x, c.y, c.z});
    }
  }
  for (Vec2 t : mesh.texcoords) append_statement(out, "vt", {t.x, t.y});
  for (Vec3 n : mesh.normals) append_statement(out, "vn", {n.x, n.y, n.z});
  std::size_t next_object = 0, next_group = 0;
  std::uint32_t material = kNoIndex;
  for (std::size_t f = 0; f < mesh.face_count(); ++f) {
    while (next_object < mesh.objects.size() && mesh.objects[next_object].first_face <= f)
      out += "o " + mesh.objects[next_object++].name + "\n";
    while (next_group < mesh.groups.size() && mesh.groups[next_group].first_face <= f)
      out += "g " + mesh.groups[next_group++].name + "\n";
    if (mesh.face_material(f) != material) {
      material = mesh.face_material(f);
      // A face after materialed ones but without material: OBJ has no "no material", so
      // name the default one.
      out += "usemtl " + (material == kNoIndex ? std::string("default") : mesh.materials[material].name) + "\n";
    }
    out += 'f';
    for (std::uint32_t c = mesh.face_offsets[f]; c < mesh.face_offsets[f + 1]; ++c) {
      out += ' ';
      append_index(out, mesh.position_indices[c]);
      const std::uint32_t t = mesh.has_texcoords() ? mesh.texcoord_indices[c] : kNoIndex;
      const std::uint32_t n = mesh.has_normals() ? mesh.normal_indices[c] : kNoIndex;
      if (t != kNoIndex || n != kNoIndex) {
        out += '/';
        if (t != kNoIndex) append_index(out, t);
        if (n != kNoIndex) {
          out += '/';
          append_index(out, n);
        }
      }
    }
    out += '\n';
  }
  for (; next_object < mesh.objects.size(); ++next_object) out += "o " + mesh.objects[next_object].name + "\n";
  for (; next_group < mesh.groups.size(); ++next_group) out += "g " + mesh.groups[next_group].name + "\n";
  return out;
}

void write_obj(const Mesh& mesh, const std::string& path) {
  std::string mtl_name;
  if (!mesh.materials.empty()) {
    std::filesystem::path mtl = path;
    mtl.replace_extension(".mtl");
    write_file_atomically(mtl.string(), format_mtl(mesh.materials));
    mtl_name = mtl.filename().string();
  }
  write_file_atomically(path, format_obj(mesh, mtl_name));
}

}  // namespace softgfx
