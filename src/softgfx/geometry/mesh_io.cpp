// Mesh files by extension, whole-file reads and atomic writes.
#include <softgfx/geometry/mesh_io.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <memory>

#include <softgfx/geometry/gltf_io.h>
#include <softgfx/geometry/obj_io.h>
#include <softgfx/geometry/off_io.h>
#include <softgfx/geometry/stl_io.h>
#include <softgfx/util/error.h>
#include <softgfx/util/input_file.h>

namespace softgfx {

namespace {

struct FileCloser {
  void operator()(std::FILE* f) const { std::fclose(f); }
};
using File = std::unique_ptr<std::FILE, FileCloser>;

std::string lower_extension(const std::string& path) {
  std::string ext = std::filesystem::path(path).extension().string();
  for (char& c : ext)
    if (c >= 'A' && c <= 'Z') c = static_cast<char>(c - 'A' + 'a');
  return ext;
}

}  // namespace

std::string read_file_bytes(const std::string& path, std::uint64_t max_bytes, std::string_view what) {
  return read_input_file(path, max_bytes, what);
}

void write_file_atomically(const std::string& path, std::string_view data) {
  const std::string tmp = path + ".partial";
  {
    File f(std::fopen(tmp.c_str(), "wb"));
    if (!f) fail_io("cannot write " + path + ": " + std::strerror(errno));
    const bool ok = std::fwrite(data.data(), 1, data.size(), f.get()) == data.size() && std::fflush(f.get()) == 0;
    if (!ok) {
      f.reset();
      std::remove(tmp.c_str());
      fail_io("cannot write " + path + ": write error");
    }
  }
  std::error_code ec;
  std::filesystem::rename(tmp, path, ec);
  if (ec) {
    std::remove(tmp.c_str());
    fail_io("cannot write " + path + ": " + ec.message());
  }
}

std::string parent_directory(const std::string& path) { return std::filesystem::path(path).parent_path().string(); }

Mesh load_mesh(const std::string& path, std::vector<std::string>* warnings) {
  const std::string ext = lower_extension(path);
  if (ext == ".obj") return read_obj(path, warnings);
  if (ext == ".ply") return read_ply(path, warnings);
  if (ext == ".stl") return read_stl(path, warnings);
  if (ext == ".off") return read_off(path, warnings);
  if (ext == ".gltf" || ext == ".glb") {
    GltfScene g = read_gltf(path);
    if (warnings) warnings->insert(warnings->end(), g.warnings.begin(), g.warnings.end());
    return std::move(g.mesh);
  }
  fail(path + ": unknown mesh format '" + ext + "' (expected .obj, .ply, .stl, .off, .gltf or .glb)");
}

void save_mesh(const Mesh& mesh, const std::string& path, PlyFormat ply_format) {
  const std::string ext = lower_extension(path);
  if (ext == ".obj") write_obj(mesh, path);
  else if (ext == ".ply") write_ply(mesh, path, ply_format);
  else fail(path + ": unknown mesh format '" + ext + "' (expected .obj or .ply)");
}

}  // namespace softgfx
