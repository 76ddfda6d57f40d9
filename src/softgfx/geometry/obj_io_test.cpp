// OBJ and MTL: every index form, polygons, objects/groups/materials, malformed lines naming
// file:line, round trips through the writer, and fuzzing (never a crash, always an Error).
#include <softgfx/geometry/obj_io.h>

#include <gtest/gtest.h>

#include <filesystem>
#include <random>

#include <sys/stat.h>

#include <softgfx/geometry/mesh_io.h>
#include <softgfx/geometry/mesh_primitives.h>
#include <softgfx/geometry/mtl_io.h>
#include <softgfx/util/error.h>

namespace softgfx {
namespace {

namespace fs = std::filesystem;

// A fresh directory under the system temp dir, removed at the end of the test.
struct TempDir {
  fs::path path;
  explicit TempDir(const std::string& tag) {
    std::random_device rd;
    path = fs::temp_directory_path() / ("softgfx_" + tag + "_" + std::to_string(rd()));
    fs::create_directories(path);
  }
  ~TempDir() {
    std::error_code ec;
    fs::remove_all(path, ec);
  }
  std::string file(const std::string& name) const { return (path / name).string(); }
};

// The error message of parsing `text`, or "" if it parses.
std::string obj_error(const std::string& text) {
  try {
    parse_obj(text, "t.obj");
  } catch (const Error& e) {
    EXPECT_EQ(e.exit_status(), 2) << text;
    return e.what();
  }
  return "";
}

const char* kQuadSquare =
    "v 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\n"
    "vt 0 0\nvt 1 0\nvt 1 1\nvt 0 1\n"
    "vn 0 0 1\n";

TEST(Obj, AllIndexFormsAgree) {
  // Five ways to write the same quad: plain, v/vt, v//vn, v/vt/vn, and negative indices
  // (−4 is the fourth-last vertex defined so far, i.e. vertex 1).
  const std::string text = std::string(kQuadSquare) +
                           "f 1 2 3 4\n"
                           "f 1/1 2/2 3/3 4/4\n"
                           "f 1//1 2//1 3//1 4//1\n"
                           "f 1/1/1 2/2/1 3/3/1 4/4/1\n"
                           "f -4/-4/-1 -3/-3/-1 -2/-2/-1 -1/-1/-1\n";
  const Mesh m = parse_obj(text, "t.obj");
  ASSERT_EQ(m.face_count(), 5u);
  ASSERT_EQ(m.corner_count(), 20u);
  for (std::size_t f = 0; f < 5; ++f)
    for (std::uint32_t k = 0; k < 4; ++k) EXPECT_EQ(m.face(f)[k], k) << "face " << f;
  ASSERT_TRUE(m.has_texcoords());
  ASSERT_TRUE(m.has_normals());
  // Corner c = 4f + k: texcoords on faces 1, 3, 4; normals on faces 2, 3, 4.
  for (std::uint32_t k = 0; k < 4; ++k) {
    EXPECT_EQ(m.texcoord_indices[0 + k], kNoIndex);
    EXPECT_EQ(m.texcoord_indices[4 + k], k);
    EXPECT_EQ(m.texcoord_indices[8 + k], kNoIndex);
    EXPECT_EQ(m.texcoord_indices[12 + k], k);
    EXPECT_EQ(m.texcoord_indices[16 + k], k);
    EXPECT_EQ(m.normal_indices[4 + k], kNoIndex);
    EXPECT_EQ(m.normal_indices[8 + k], 0u);
    EXPECT_EQ(m.normal_indices[16 + k], 0u);
  }
  m.validate();
}

TEST(Obj, NegativeIndicesAreRelativeToTheLineSoFar) {
  // After 3 vertices, −1 is vertex 3; after 4, −1 is vertex 4.
  const Mesh m = parse_obj("v 0 0 0\nv 1 0 0\nv 0 1 0\nf -3 -2 -1\nv 1 1 0\nf -3 -1 -2\n", "t.obj");
  EXPECT_EQ(std::vector<std::uint32_t>(m.face(0).begin(), m.face(0).end()), (std::vector<std::uint32_t>{0, 1, 2}));
  EXPECT_EQ(std::vector<std::uint32_t>(m.face(1).begin(), m.face(1).end()), (std::vector<std::uint32_t>{1, 3, 2}));
}

TEST(Obj, NumbersPolygonsAndLayout) {
  // Signs, exponents, leading and trailing dots, tabs, CRLF, comments (whole-line and after
  // the values), trailing blanks, no final newline.
  const Mesh p = parse_obj(
      "# a pentagon\r\n"
      "v +1 -0.5 .25\r\n"
      "v\t1e1  2E-1 -0\r\n"
      "v 3. 4 5 \r\n"
      "v 1 1 1 0.5\n"  // x y z w: w is accepted and ignored
      "v 2 2 2 # the last one\n"
      "\n"
      "   f 1 2 3 4 5   ",
      "t.obj");
  ASSERT_EQ(p.positions.size(), 5u);
  EXPECT_EQ(p.positions[0], (Vec3{1, -0.5, 0.25}));
  EXPECT_EQ(p.positions[1], (Vec3{10, 0.2, 0}));
  EXPECT_EQ(p.positions[2], (Vec3{3, 4, 5}));
  EXPECT_EQ(p.positions[4], (Vec3{2, 2, 2}));
  ASSERT_EQ(p.face_count(), 1u);
  EXPECT_EQ(p.face_size(0), 5u);
}

TEST(Obj, ByteOrderMarkIsSkipped) {
  const Mesh m = parse_obj("\xEF\xBB\xBFv 1 2 3\n", "t.obj");
  ASSERT_EQ(m.positions.size(), 1u);
  EXPECT_EQ(m.positions[0], (Vec3{1, 2, 3}));
}

TEST(Obj, VertexColours) {
  const Mesh m = parse_obj("v 0 0 0\nv 1 0 0 1 0.5 0\nv 0 1 0\n", "t.obj");
  ASSERT_EQ(m.colors.size(), 3u);
  EXPECT_EQ(m.colors[0], (Vec3{1, 1, 1}));
  EXPECT_EQ(m.colors[1], (Vec3{1, 0.5, 0}));
  EXPECT_EQ(m.colors[2], (Vec3{1, 1, 1}));
}

TEST(Obj, ObjectsGroupsAndMaterials) {
  std::vector<std::string> warnings;
  const Mesh m = parse_obj(std::string(kQuadSquare) +
                               "o first\ng a b\nusemtl red\nf 1 2 3\nf 1 3 4\n"
                               "g\nusemtl blue\nf 1 2 4\no second\nusemtl red\nf 2 3 4\ns 1\nl 1 2\n",
                           "t.obj", {}, &warnings);
  ASSERT_EQ(m.face_count(), 4u);
  ASSERT_EQ(m.materials.size(), 2u);
  EXPECT_EQ(m.materials[0].name, "red");
  EXPECT_EQ(m.materials[1].name, "blue");
  EXPECT_EQ(m.face_materials, (std::vector<std::uint32_t>{0, 0, 1, 0}));
  ASSERT_EQ(m.objects.size(), 2u);
  EXPECT_EQ(m.objects[0].name, "first");
  EXPECT_EQ(m.objects[1].name, "second");
  EXPECT_EQ(m.objects[1].first_face, 3u);
  ASSERT_EQ(m.groups.size(), 2u);
  EXPECT_EQ(m.groups[0].name, "a b");
  EXPECT_EQ(m.groups[1].name, "default");
  EXPECT_EQ(m.groups[1].first_face, 2u);
  // No mtllib defined them: two warnings, one per name.
  EXPECT_EQ(warnings.size(), 2u);
}

TEST(Obj, MaterialLibrary) {
  TempDir dir("mtl");
  write_file_atomically(dir.file("m.mtl"),
                        "# materials\nnewmtl shiny\nKa 0.1 0.2 0.3\nKd 0.5\nKs 1 1 1\nNs 64\nd 0.25\n"
                        "map_Kd -s 2 2 1 -o 0.5 0.5 -clamp on textures/wood grain.png\nillum 2\nNi 1.5\n"
                        "newmtl glass\nTr 0.9\nKd spectral file.rfl\n");
  write_file_atomically(dir.file("a.obj"), std::string("mtllib m.mtl\n") + kQuadSquare + "usemtl glass\nf 1 2 3\nusemtl shiny\nf 1 3 4\n");
  std::vector<std::string> warnings;
  const Mesh m = load_mesh(dir.file("a.obj"), &warnings);
  EXPECT_TRUE(warnings.empty());
  ASSERT_EQ(m.materials.size(), 2u);
  const MeshMaterial& s = m.materials[0];
  EXPECT_EQ(s.name, "shiny");
  EXPECT_EQ(s.ka, (Vec3{0.1, 0.2, 0.3}));
  EXPECT_EQ(s.kd, (Vec3{0.5, 0.5, 0.5}));
  EXPECT_EQ(s.ks, (Vec3{1, 1, 1}));
  EXPECT_EQ(s.ns, 64);
  EXPECT_EQ(s.d, 0.25);
  EXPECT_EQ(s.map_kd, "textures/wood grain.png");
  EXPECT_NEAR(m.materials[1].d, 0.1, 1e-15);
  EXPECT_EQ(m.materials[1].kd, (Vec3{0.8, 0.8, 0.8}));  // the spectral form is not read: default
  EXPECT_EQ(m.face_materials, (std::vector<std::uint32_t>{1, 0}));
}

TEST(Obj, MissingMaterialLibraryIsAWarning) {
  TempDir dir("nomtl");
  write_file_atomically(dir.file("a.obj"), std::string("mtllib nothere.mtl\n") + kQuadSquare + "f 1 2 3\n");
  std::vector<std::string> warnings;
  const Mesh m = load_mesh(dir.file("a.obj"), &warnings);
  EXPECT_EQ(m.face_count(), 1u);
  ASSERT_EQ(warnings.size(), 1u);
  EXPECT_NE(warnings[0].find("a.obj:1:"), std::string::npos) << warnings[0];
}

TEST(Obj, MalformedLinesNameFileAndLine) {
  struct Case {
    std::string text;
    int line;
  };
  const std::string v3 = "v 0 0 0\nv 1 0 0\nv 0 1 0\n";  // lines 1-3
  const std::vector<Case> cases = {
      {"v 1 2\n", 1},
      {"v 1 2 x\n", 1},
      {"v 1 2 3 4 5\n", 1},
      {"v 1 2 3 4 5 6 7 8\n", 1},
      {"v nan 0 0\n", 1},
      {"v inf 0 0\n", 1},
      {"v 1e400 0 0\n", 1},
      {"v 0x10 0 0\n", 1},
      {"v 1,5 0 0\n", 1},
      {"v +-1 0 0\n", 1},
      {"\n\nvn 1 2\n", 3},
      {"vn 1 2 3 4\n", 1},
      {"vt\n", 1},
      {"vt 1 2 3 4\n", 1},
      {v3 + "f 1 2 x\n", 4},
      {v3 + "f 0 1 2\n", 4},
      {v3 + "f 1 2 4\n", 4},
      {v3 + "f -4 1 2\n", 4},
      {v3 + "f 1/1 2 3\n", 4},      // no texture coordinates defined
      {v3 + "f 1//1 2 3\n", 4},     // no normals defined
      {v3 + "f 1/ 2 3\n", 4},
      {v3 + "f 1// 2 3\n", 4},
      {v3 + "f 1/x 2 3\n", 4},
      {v3 + "f 1 2 3#4\n", 4},
      {v3 + "f 1.5 2 3\n", 4},
      {v3 + "f 99999999999999999999 2 3\n", 4},
      {v3 + "f\n", 4},
      {v3 + "usemtl\n", 4},
      {v3 + "mtllib\n", 4},
      {v3 + "vertex 1 2 3\n", 4},
      {v3 + "\x01\x02\n", 4},
  };
  for (const Case& c : cases) {
    const std::string err = obj_error(c.text);
    ASSERT_FALSE(err.empty()) << "accepted: " << c.text;
    EXPECT_EQ(err.rfind("t.obj:" + std::to_string(c.line) + ": ", 0), 0u) << c.text << " -> " << err;
    EXPECT_EQ(err.find('\n'), std::string::npos) << err;
  }
}

// Messages say where, never what: a mesh path naming some other file (here a password file's
// first line) must not have that file's text echoed.
TEST(Obj, ErrorsDoNotQuoteTheFile) {
  EXPECT_EQ(obj_error("root:x:0:0:root:/root:/bin/bash\n"), "t.obj:1: unknown statement (not an OBJ keyword)");
  EXPECT_EQ(obj_error("v 1 2 secret\n"), "t.obj:1: expected a finite number for z (column 7)");
  EXPECT_EQ(obj_error("v 0 0 0\nf 1 secret\n"), "t.obj:2: expected a vertex index (column 5)");
  EXPECT_EQ(obj_error("vn 1 2 3 secret\n"), "t.obj:1: unexpected text after vn x y z (column 10)");
  EXPECT_EQ(obj_error("v 1 2\n"), "t.obj:1: expected a finite number for z, found the end of the line");
}

// An mtllib naming a device, a FIFO or a directory is skipped with a warning saying why, like a
// missing one: never read without end (/dev/zero) or waited on (a FIFO without a writer).
TEST(Obj, MaterialLibraryThatIsNoRegularFileIsSkipped) {
  TempDir dir("mtlspecial");
  ASSERT_EQ(::mkfifo(dir.file("fifo.mtl").c_str(), 0600), 0);
  fs::create_symlink("/dev/zero", dir.file("zero.mtl"));
  fs::create_directory(dir.file("dir.mtl"));
  for (const char* lib : {"fifo.mtl", "zero.mtl", "dir.mtl"}) {
    write_file_atomically(dir.file("a.obj"), "mtllib " + std::string(lib) + "\n" + kQuadSquare + "usemtl m\nf 1 2 3\n");
    std::vector<std::string> warnings;
    const Mesh m = load_mesh(dir.file("a.obj"), &warnings);
    EXPECT_EQ(m.face_count(), 1u);
    ASSERT_EQ(warnings.size(), 2u) << lib;  // the library, then the undefined material
    EXPECT_EQ(warnings[0].rfind(dir.file("a.obj") + ":1: material library skipped: cannot read '" + dir.file(lib) + "': ", 0), 0u)
        << warnings[0];
  }
  // A library over the size cap is an error (the size is known before a byte is read: sparse).
  write_file_atomically(dir.file("big.mtl"), "");
  fs::resize_file(dir.file("big.mtl"), kMaxMaterialFileBytes + 1);
  write_file_atomically(dir.file("a.obj"), std::string("mtllib big.mtl\n") + kQuadSquare + "f 1 2 3\n");
  try {
    load_mesh(dir.file("a.obj"));
    FAIL() << "accepted a material library over the cap";
  } catch (const Error& e) {
    EXPECT_EQ(e.exit_status(), 2);
    EXPECT_EQ(std::string(e.what()), dir.file("big.mtl") + ": the file has " + std::to_string(kMaxMaterialFileBytes + 1) +
                                         " bytes, more than the " + std::to_string(kMaxMaterialFileBytes) +
                                         " allowed for a material library");
  }
}

TEST(Obj, MalformedMaterialLibraryNamesItsLine) {
  EXPECT_THROW(parse_mtl("Kd 1 1 1\n", "m.mtl"), Error);  // before newmtl
  try {
    parse_mtl("newmtl a\nKd 1 1\n", "m.mtl");
    FAIL() << "accepted Kd with two values";
  } catch (const Error& e) {
    EXPECT_EQ(std::string(e.what()).rfind("m.mtl:2: ", 0), 0u) << e.what();
  }
  EXPECT_THROW(parse_mtl("newmtl a\nNs x\n", "m.mtl"), Error);
  EXPECT_THROW(parse_mtl("newmtl a\nmap_Kd -s\n", "m.mtl"), Error);
  EXPECT_THROW(parse_mtl("newmtl\n", "m.mtl"), Error);
}

TEST(Obj, MissingFileIsAnIoError) {
  try {
    load_mesh("/nonexistent/dir/model.obj");
    FAIL();
  } catch (const Error& e) {
    EXPECT_EQ(e.exit_status(), 1);
    EXPECT_NE(std::string(e.what()).find("/nonexistent/dir/model.obj"), std::string::npos);
  }
  EXPECT_EQ([] {
    try {
      load_mesh("model.3ds");
    } catch (const Error& e) {
      return e.exit_status();
    }
    return 0;
  }(), 2);
}

void expect_same_mesh(const Mesh& a, const Mesh& b) {
  EXPECT_EQ(a.positions, b.positions);
  EXPECT_EQ(a.texcoords, b.texcoords);
  EXPECT_EQ(a.normals, b.normals);
  EXPECT_EQ(a.colors, b.colors);
  EXPECT_EQ(a.face_offsets, b.face_offsets);
  EXPECT_EQ(a.position_indices, b.position_indices);
  EXPECT_EQ(a.texcoord_indices, b.texcoord_indices);
  EXPECT_EQ(a.normal_indices, b.normal_indices);
  EXPECT_EQ(a.face_materials, b.face_materials);
  ASSERT_EQ(a.materials.size(), b.materials.size());
  for (std::size_t i = 0; i < a.materials.size(); ++i) {
    EXPECT_EQ(a.materials[i].name, b.materials[i].name);
    EXPECT_EQ(a.materials[i].kd, b.materials[i].kd);
    EXPECT_EQ(a.materials[i].ns, b.materials[i].ns);
    EXPECT_EQ(a.materials[i].d, b.materials[i].d);
    EXPECT_EQ(a.materials[i].map_kd, b.materials[i].map_kd);
  }
  ASSERT_EQ(a.groups.size(), b.groups.size());
  for (std::size_t i = 0; i < a.groups.size(); ++i) {
    EXPECT_EQ(a.groups[i].name, b.groups[i].name);
    EXPECT_EQ(a.groups[i].first_face, b.groups[i].first_face);
  }
}

TEST(Obj, WriterRoundTrip) {
  // A torus with awkward coordinates (shortest round-trip text must reproduce every bit),
  // per-corner texcoords and normals, materials and groups.
  Mesh m = make_torus(7, 5, 1.1, 0.3);
  m.texcoords = {{0.1, 0.2}, {1.0 / 3, 2.0 / 3}};
  m.normals = {{0, 0, 1}, {0.6, 0.8, 0}};
  m.texcoord_indices.assign(m.corner_count(), kNoIndex);
  m.normal_indices.assign(m.corner_count(), kNoIndex);
  for (std::size_t c = 0; c < m.corner_count(); ++c) {
    if (c % 3 != 0) m.texcoord_indices[c] = static_cast<std::uint32_t>(c % 2);
    if (c % 4 < 2) m.normal_indices[c] = static_cast<std::uint32_t>((c / 4) % 2);
  }
  MeshMaterial red;
  red.name = "red";
  red.kd = {0.9, 0.1, 0.1};
  red.ns = 12.5;
  red.d = 0.5;
  red.map_kd = "red.png";
  MeshMaterial blue;
  blue.name = "blue";
  m.materials = {red, blue};
  m.face_materials.assign(m.face_count(), 0);
  for (std::size_t f = 10; f < m.face_count(); ++f) m.face_materials[f] = 1;
  m.groups = {{"outer", 0}, {"inner", 10}};
  TempDir dir("roundtrip");
  write_obj(m, dir.file("t.obj"));
  ASSERT_TRUE(fs::exists(dir.file("t.mtl")));
  EXPECT_FALSE(fs::exists(dir.file("t.obj.partial")));
  const Mesh back = load_mesh(dir.file("t.obj"));
  expect_same_mesh(m, back);
}

TEST(Obj, FuzzedInputNeverCrashes) {
  // Mutations of a valid file — byte flips, truncation, spliced garbage — must parse into a
  // valid mesh or throw Error; nothing else (no crash, no hang, no other exception).
  const std::string base = std::string(kQuadSquare) +
                           "o x\ng y\nusemtl m\nf 1/1/1 2/2/1 3/3/1 4/4/1\nf -4 -3 -2\nf 1//1 3//1 4//1\nvt 0.5 0.5\n";
  std::mt19937 rng(12345);
  const std::string alphabet = "0123456789 /-+.eE\nvtnfog#\tx\r\0";
  int errors = 0, parsed = 0;
  for (int trial = 0; trial < 4000; ++trial) {
    std::string t = base;
    const int kind = trial % 4;
    if (kind == 0) {
      t.resize(rng() % (t.size() + 1));
    } else if (kind == 1) {
      for (int k = 0; k < 1 + int(rng() % 6); ++k) t[rng() % t.size()] = alphabet[rng() % alphabet.size()];
    } else if (kind == 2) {
      std::string garbage;
      for (int k = 0; k < int(rng() % 40); ++k) garbage += static_cast<char>(rng() % 256);
      t.insert(rng() % t.size(), garbage);
    } else {
      for (int k = 0; k < 1 + int(rng() % 4); ++k) t.insert(rng() % t.size(), 1, alphabet[rng() % alphabet.size()]);
    }
    try {
      const Mesh m = parse_obj(t, "fuzz.obj");
      m.validate();
      ++parsed;
    } catch (const Error& e) {
      ++errors;
      EXPECT_EQ(std::string(e.what()).rfind("fuzz.obj", 0), 0u) << e.what();
    }
  }
  EXPECT_GT(errors, 100);
  EXPECT_GT(parsed, 100);
}

}  // namespace
}  // namespace softgfx
