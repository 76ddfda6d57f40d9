// Mesh files by extension (.obj → Wavefront OBJ with its MTL materials, .ply → Stanford PLY),
// and the whole-file reads and atomic writes the format parsers share.
#pragma once

#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

#include <softgfx/geometry/mesh.h>
#include <softgfx/geometry/ply_io.h>

namespace softgfx {

// Size caps of the files the mesh readers load whole (a larger file is exit status 2): a mesh
// file 1 GiB (some 35 million OBJ vertices; the parsed mesh takes several times the text), an
// MTL material library 64 MiB.
inline constexpr std::uint64_t kMaxMeshFileBytes = std::uint64_t{1} << 30;
inline constexpr std::uint64_t kMaxMaterialFileBytes = std::uint64_t{64} << 20;

// The whole file as bytes (read_input_file: regular files only, at most `max_bytes`).  A file
// that cannot be opened or read, or is no regular file, is fail_io (exit status 1).
std::string read_file_bytes(const std::string& path, std::uint64_t max_bytes = kMaxMeshFileBytes,
                            std::string_view what = "a mesh file");
// Writes `data` to a temporary file beside `path` and renames it into place, so a failure never
// leaves a partial file.  fail_io when the directory is not writable.
void write_file_atomically(const std::string& path, std::string_view data);
// The directory part of a path ("" for a bare name), for resolving relative references.
std::string parent_directory(const std::string& path);

// Loads an OBJ or PLY file by its extension (case-insensitive).  Non-fatal remarks (a missing
// MTL library, an unknown material name) are appended to `warnings` when given.
Mesh load_mesh(const std::string& path, std::vector<std::string>* warnings = nullptr);

// Writes by extension: .obj (plus FILE.mtl beside it when the mesh has materials) or .ply
// (binary little-endian unless `ply_format` says otherwise).
void save_mesh(const Mesh& mesh, const std::string& path, PlyFormat ply_format = PlyFormat::BinaryLittleEndian);

}  // namespace softgfx
