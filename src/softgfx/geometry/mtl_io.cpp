// MTL material libraries: the statements the renderer uses, with texture-map options skipped.
#include <softgfx/geometry/mtl_io.h>

#include <softgfx/geometry/detail/line_scanner.h>

namespace softgfx {

namespace {

Vec3 color(LineScanner& s, const char* what) {
  // "Kd r [g b]": one value is a grey.  The spectral and CIEXYZ forms are not read.
  Vec3 c;
  c.x = s.number(what);
  double g, b;
  if (s.optional_number(g, what)) {
    b = s.number(what);
    c.y = g;
    c.z = b;
  } else {
    c.y = c.z = c.x;
  }
  s.expect_eol(what);
  return c;
}

// The file name of a map statement after its options (-blendu on, -o u v w, -mm base gain ...).
std::string map_file(LineScanner& s) {
  for (;;) {
    s.skip_blanks();
    if (s.p == s.eol || *s.p != '-') break;
    const std::string_view opt = s.token();
    int args = 1;  // -blendu -blendv -cc -clamp -bm -boost -texres -imfchan -type: one value
    if (opt == "-mm") args = 2;
    if (opt == "-o" || opt == "-s" || opt == "-t") {
      // One to three numbers.
      s.number("a map option value");
      double ignored;
      for (int k = 0; k < 2; ++k) {
        const char* save = s.p;
        s.skip_blanks();
        const char* q = s.p;
        if (q < s.eol && scan_double(q, s.eol, ignored)) s.p = q;
        else {
          s.p = save;
          break;
        }
      }
      continue;
    }
    for (int k = 0; k < args; ++k)
      if (s.token().empty()) s.error("map option " + std::string(opt) + " needs a value");
  }
  const std::string_view f = s.rest();
  if (f.empty()) s.error("map statement needs a file name");
  return std::string(f);
}

}  // namespace

std::vector<MeshMaterial> parse_mtl(std::string_view text, const std::string& name) {
  std::vector<MeshMaterial> out;
  LineScanner s(text, name);
  auto current = [&]() -> MeshMaterial& {
    if (out.empty()) s.error("material statement before the first newmtl");
    return out.back();
  };
  while (s.next_line()) {
    if (s.at_eol() || *s.p == '#') continue;
    const std::string_view kw = s.token();
    if (kw == "newmtl") {
      const std::string_view n = s.rest();
      if (n.empty()) s.error("newmtl needs a name");
      out.push_back({});
      out.back().name = std::string(n);
    } else if (kw == "Ka" || kw == "Kd" || kw == "Ks") {
      MeshMaterial& m = current();
      s.skip_blanks();
      if (s.p < s.eol && (*s.p == 's' || *s.p == 'x')) {  // "spectral file" / "xyz x y z"
        s.p = s.eol;
        continue;
      }
      const Vec3 c = color(s, kw == "Ka" ? "Ka" : kw == "Kd" ? "Kd" : "Ks");
      (kw == "Ka" ? m.ka : kw == "Kd" ? m.kd : m.ks) = c;
    } else if (kw == "Ns") {
      MeshMaterial& m = current();
      m.ns = s.number("Ns");
      s.expect_eol("Ns");
    } else if (kw == "d") {
      MeshMaterial& m = current();
      s.skip_blanks();
      if (s.eol - s.p >= 5 && std::string_view(s.p, 5) == "-halo") s.token();
      m.d = s.number("d");
      s.expect_eol("d");
    } else if (kw == "Tr") {
      MeshMaterial& m = current();
      m.d = 1.0 - s.number("Tr");
      s.expect_eol("Tr");
    } else if (kw == "map_Kd") {
      current().map_kd = map_file(s);
    } else {
      s.p = s.eol;  // illum, Ni, Ke, map_Ks, bump, PBR extensions ...: not used
    }
  }
  return out;
}

std::string format_mtl(const std::vector<MeshMaterial>& materials) {
  std::string out;
  for (const MeshMaterial& m : materials) {
    out += "newmtl " + m.name + "\n";
    append_statement(out, "Ka", {m.ka.x, m.ka.y, m.ka.z});
    append_statement(out, "Kd", {m.kd.x, m.kd.y, m.kd.z});
    append_statement(out, "Ks", {m.ks.x, m.ks.y, m.ks.z});
    append_statement(out, "Ns", {m.ns});
    append_statement(out, "d", {m.d});
    if (!m.map_kd.empty()) out += "map_Kd " + m.map_kd + "\n";
    out += '\n';
  }
  return out;
}

}  // namespace softgfx
