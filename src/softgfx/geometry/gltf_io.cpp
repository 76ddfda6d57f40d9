// glTF reading: tinygltf parses the JSON / GLB container and decodes the buffers (its whole
// implementation lives in this one translation unit, the only one that includes tiny_gltf.h);
// this file checks every accessor range, walks the default scene's node trees and flattens the
// triangle primitives into one mesh.  Images are not decoded here: their bytes or paths are kept
// for the scene to read with the project's own image readers.
#include <softgfx/geometry/gltf_io.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <filesystem>
#include <functional>
#include <map>
#include <set>

#include <nlohmann/json.hpp>

#define TINYGLTF_IMPLEMENTATION
#define TINYGLTF_NO_STB_IMAGE
#define TINYGLTF_NO_STB_IMAGE_WRITE
#define TINYGLTF_NO_INCLUDE_STB_IMAGE
#define TINYGLTF_NO_INCLUDE_STB_IMAGE_WRITE
#define TINYGLTF_NO_INCLUDE_JSON
#define TINYGLTF_NO_EXTERNAL_IMAGE
#include <tiny_gltf.h>

#include <softgfx/geometry/mesh_io.h>
#include <softgfx/util/error.h>

namespace softgfx {

namespace {

namespace tg = tinygltf;

// ---- Files through the project's reader (size caps, regular files only, Io errors) ----------

struct FsState {
  std::string io_error;  // the first external file that could not be read
};

// Every path "exists", so that tinygltf asks read_whole_file for it and a missing file is
// reported as the I/O failure it is (exit status 1), with the reader's message.
bool file_exists(const std::string&, void*) { return true; }
std::string expand_path(const std::string& path, void*) { return path; }  // (no shell expansion)
bool read_whole_file(std::vector<unsigned char>* out, std::string* err, const std::string& path, void* user) {
  try {
    const std::string bytes = read_file_bytes(path, kMaxMeshFileBytes, "a glTF buffer");
    out->assign(bytes.begin(), bytes.end());
    return true;
  } catch (const Error& e) {
    auto* state = static_cast<FsState*>(user);
    if (state->io_error.empty() && e.kind() == ErrorKind::Io) state->io_error = e.what();
    if (err) *err += std::string(e.what()) + "\n";
    return false;
  }
}
bool write_whole_file(std::string*, const std::string&, const std::vector<unsigned char>&, void*) { return false; }

// Embedded images (data: URIs) keep their bytes; those in buffer views are read after the range
// checks below, so the loader is not trusted with them.
bool keep_image_bytes(tg::Image* image, const int, std::string*, std::string*, int, int, const unsigned char* bytes,
                      int size, void*) {
  if (image->bufferView < 0 && bytes && size > 0) image->image.assign(bytes, bytes + size);
  return true;
}

// ---- Accessors ----------------------------------------------------------------------------

std::string at(const char* array, std::size_t i) { return std::string(array) + "[" + std::to_string(i) + "]"; }

std::size_t component_size(int type) {
  switch (type) {
    case TINYGLTF_COMPONENT_TYPE_BYTE: case TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE: return 1;
    case TINYGLTF_COMPONENT_TYPE_SHORT: case TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT: return 2;
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT: case TINYGLTF_COMPONENT_TYPE_FLOAT: return 4;
    default: return 0;  // (5124 INT and 5130 DOUBLE are not glTF 2.0 component types)
  }
}

// Component c of type `type` at p, as the specification's normalisation maps it:
// unsigned n-bit → c / (2^n − 1), signed → max(c / (2^(n−1) − 1), −1).
double component(const unsigned char* p, int type, bool normalized) {
  switch (type) {
    case TINYGLTF_COMPONENT_TYPE_BYTE: {
      const double v = static_cast<std::int8_t>(p[0]);
      return normalized ? std::max(v / 127.0, -1.0) : v;
    }
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE: return normalized ? p[0] / 255.0 : p[0];
    case TINYGLTF_COMPONENT_TYPE_SHORT: {
      std::int16_t s;
      std::memcpy(&s, p, 2);
      return normalized ? std::max(s / 32767.0, -1.0) : s;
    }
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT: {
      std::uint16_t s;
      std::memcpy(&s, p, 2);
      return normalized ? s / 65535.0 : s;
    }
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT: {
      std::uint32_t u;
      std::memcpy(&u, p, 4);
      return normalized ? u / 4294967295.0 : u;
    }
    default: {
      float f;
      std::memcpy(&f, p, 4);
      return f;
    }
  }
}

class Reader {
 public:
  Reader(const tg::Model& model, const std::string& name) : m_(model), name_(name) {}

  [[noreturn]] void error(const std::string& where, const std::string& what) const {
    fail(name_ + ": " + where + ": " + what);
  }

  // The bytes [offset, offset + length) of buffer view v, checked against its buffer.
  const unsigned char* view_bytes(int v, std::size_t offset, std::size_t length, const std::string& where) const {
    if (v < 0 || static_cast<std::size_t>(v) >= m_.bufferViews.size())
      error(where, "bufferView " + std::to_string(v) + " does not exist");
    const tg::BufferView& bv = m_.bufferViews[static_cast<std::size_t>(v)];
    if (bv.buffer < 0 || static_cast<std::size_t>(bv.buffer) >= m_.buffers.size())
      error(at("bufferViews", static_cast<std::size_t>(v)), "buffer " + std::to_string(bv.buffer) + " does not exist");
    const std::size_t size = m_.buffers[static_cast<std::size_t>(bv.buffer)].data.size();
    if (bv.byteOffset > size || bv.byteLength > size - bv.byteOffset)
      error(at("bufferViews", static_cast<std::size_t>(v)),
            "bytes " + std::to_string(bv.byteOffset) + " + " + std::to_string(bv.byteLength) + " lie outside its buffer of " +
                std::to_string(size) + " bytes");
    if (offset > bv.byteLength || length > bv.byteLength - offset)
      error(where, "reads bytes " + std::to_string(offset) + " + " + std::to_string(length) + " of a buffer view of " +
                       std::to_string(bv.byteLength) + " bytes");
    return m_.buffers[static_cast<std::size_t>(bv.buffer)].data.data() + bv.byteOffset + offset;
  }

  // Accessor a as count × components doubles (normalised as its flag says), sparse
  // substitutions applied; `components` is what the attribute needs (an accessor of another
  // type is an Error).
  std::vector<double> read(int a, int components, const std::string& where) const {
    if (a < 0 || static_cast<std::size_t>(a) >= m_.accessors.size())
      error(where, "accessor " + std::to_string(a) + " does not exist");
    const std::string self = at("accessors", static_cast<std::size_t>(a));
    const tg::Accessor& acc = m_.accessors[static_cast<std::size_t>(a)];
    const int n = tg::GetNumComponentsInType(static_cast<std::uint32_t>(acc.type));
    if (n != components)
      error(self, "has " + std::to_string(n) + " components per element where " + where + " needs " +
                      std::to_string(components));
    const std::size_t cs = component_size(acc.componentType);
    if (cs == 0) error(self, "componentType " + std::to_string(acc.componentType) + " is not a glTF 2.0 type");
    const std::size_t elem = cs * static_cast<std::size_t>(n);
    // The bytes are checked before anything is allocated: an accessor with a buffer view needs
    // count elements inside it; one without (zeros, then sparse substitutions) at most
    // kMaxZeroElements, as no buffer bounds it.
    constexpr std::size_t kMaxZeroElements = std::size_t{1} << 22;
    const unsigned char* p = nullptr;
    std::size_t stride = elem;
    if (acc.bufferView >= 0 && acc.count > 0) {
      const tg::BufferView* bv = static_cast<std::size_t>(acc.bufferView) < m_.bufferViews.size()
                                     ? &m_.bufferViews[static_cast<std::size_t>(acc.bufferView)]
                                     : nullptr;
      if (bv && bv->byteStride) stride = bv->byteStride;
      if (stride < elem || stride > 252) error(self, "byteStride " + std::to_string(stride) + " is not from the element size to 252");
      if (static_cast<std::uint64_t>(acc.count) > (std::uint64_t{1} << 40)) error(self, "count " + std::to_string(acc.count) + " is too large");
      p = view_bytes(acc.bufferView, acc.byteOffset, stride * (acc.count - 1) + elem, self);
    } else if (acc.count > kMaxZeroElements) {
      error(self, "count " + std::to_string(acc.count) + " exceeds " + std::to_string(kMaxZeroElements) +
                      " for an accessor without a bufferView");
    }
    std::vector<double> out(acc.count * static_cast<std::size_t>(n), 0.0);
    if (p)
      for (std::size_t i = 0; i < acc.count; ++i)
        for (int c = 0; c < n; ++c)
          out[i * static_cast<std::size_t>(n) + static_cast<std::size_t>(c)] =
              component(p + i * stride + static_cast<std::size_t>(c) * cs, acc.componentType, acc.normalized);
    if (acc.sparse.isSparse) {
      const std::string sp = self + ".sparse";
      if (acc.sparse.count < 0 || static_cast<std::size_t>(acc.sparse.count) > acc.count)
        error(sp, "count " + std::to_string(acc.sparse.count) + " is not from 0 to the accessor's count");
      const std::size_t k = static_cast<std::size_t>(acc.sparse.count);
      const int it = acc.sparse.indices.componentType;
      const std::size_t is = component_size(it);
      if (is == 0 || it == TINYGLTF_COMPONENT_TYPE_FLOAT || it == TINYGLTF_COMPONENT_TYPE_BYTE ||
          it == TINYGLTF_COMPONENT_TYPE_SHORT)
        error(sp + ".indices", "componentType must be an unsigned integer type");
      if (acc.sparse.indices.byteOffset < 0 || acc.sparse.values.byteOffset < 0) error(sp, "byteOffset is negative");
      const unsigned char* ip = view_bytes(acc.sparse.indices.bufferView,
                                           static_cast<std::size_t>(acc.sparse.indices.byteOffset), k * is, sp + ".indices");
      const unsigned char* vp = view_bytes(acc.sparse.values.bufferView,
                                           static_cast<std::size_t>(acc.sparse.values.byteOffset), k * elem, sp + ".values");
      for (std::size_t j = 0; j < k; ++j) {
        const double index = component(ip + j * is, it, false);
        if (!(index < static_cast<double>(acc.count))) error(sp + ".indices", "index " + std::to_string(index) + " is out of range");
        const std::size_t e = static_cast<std::size_t>(index);
        for (int c = 0; c < n; ++c)
          out[e * static_cast<std::size_t>(n) + static_cast<std::size_t>(c)] =
              component(vp + j * elem + static_cast<std::size_t>(c) * cs, acc.componentType, acc.normalized);
      }
    }
    for (double v : out)
      if (!std::isfinite(v)) error(self, "holds a value that is not finite");
    return out;
  }

  // Index accessor: unsigned integers only (the specification's UNSIGNED_BYTE/SHORT/INT).
  std::vector<std::uint32_t> indices(int a, const std::string& where) const {
    if (a >= 0 && static_cast<std::size_t>(a) < m_.accessors.size()) {
      const int t = m_.accessors[static_cast<std::size_t>(a)].componentType;
      if (t != TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE && t != TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT &&
          t != TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT)
        error(at("accessors", static_cast<std::size_t>(a)), "indices must be of an unsigned integer type");
      if (m_.accessors[static_cast<std::size_t>(a)].normalized)
        error(at("accessors", static_cast<std::size_t>(a)), "indices must not be normalized");
    }
    const std::vector<double> v = read(a, 1, where);
    return {v.begin(), v.end()};
  }

 private:
  const tg::Model& m_;
  const std::string& name_;
};

// ---- Nodes --------------------------------------------------------------------------------

Mat4 node_matrix(const tg::Node& n, const Reader& r, const std::string& where) {
  Mat4 m = Mat4::identity();
  if (n.matrix.size() == 16) {
    for (int c = 0; c < 4; ++c)
      for (int row = 0; row < 4; ++row) m(row, c) = n.matrix[static_cast<std::size_t>(4 * c + row)];  // column-major
    for (double v : n.matrix)
      if (!std::isfinite(v)) r.error(where, "matrix holds a value that is not finite");
    return m;
  }
  // M = T · R · S, R the rotation of the unit quaternion (x, y, z, w).
  Vec3 t{0, 0, 0}, s{1, 1, 1};
  double qx = 0, qy = 0, qz = 0, qw = 1;
  if (n.translation.size() == 3) t = {n.translation[0], n.translation[1], n.translation[2]};
  if (n.scale.size() == 3) s = {n.scale[0], n.scale[1], n.scale[2]};
  if (n.rotation.size() == 4) {
    qx = n.rotation[0], qy = n.rotation[1], qz = n.rotation[2], qw = n.rotation[3];
    const double len = std::sqrt(qx * qx + qy * qy + qz * qz + qw * qw);
    if (!(len > 0) || !std::isfinite(len)) r.error(where, "rotation is not a unit quaternion");
    qx /= len, qy /= len, qz /= len, qw /= len;
  }
  if (!std::isfinite(t.x + t.y + t.z + s.x + s.y + s.z)) r.error(where, "translation or scale is not finite");
  const double rot[3][3] = {{1 - 2 * (qy * qy + qz * qz), 2 * (qx * qy - qz * qw), 2 * (qx * qz + qy * qw)},
                            {2 * (qx * qy + qz * qw), 1 - 2 * (qx * qx + qz * qz), 2 * (qy * qz - qx * qw)},
                            {2 * (qx * qz - qy * qw), 2 * (qy * qz + qx * qw), 1 - 2 * (qx * qx + qy * qy)}};
  const double sc[3] = {s.x, s.y, s.z};
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) m(i, j) = rot[i][j] * sc[j];
  m(0, 3) = t.x, m(1, 3) = t.y, m(2, 3) = t.z;
  return m;
}

class Flattener {
 public:
  Flattener(const tg::Model& model, const std::string& name, GltfScene& out) : m_(model), r_(model, name), out_(out) {}

  void warn_once(const std::string& w) {
    if (warned_.insert(w).second) out_.warnings.push_back(w);
  }

  void run() {
    std::vector<int> roots;
    if (!m_.scenes.empty()) {
      std::size_t s = m_.defaultScene >= 0 ? static_cast<std::size_t>(m_.defaultScene) : 0;
      if (s >= m_.scenes.size()) r_.error("scene", "scene " + std::to_string(s) + " does not exist");
      roots = m_.scenes[s].nodes;
    } else {
      // No scene: every node that is no other node's child, as a viewer shows such a file.
      std::vector<bool> child(m_.nodes.size(), false);
      for (const tg::Node& n : m_.nodes)
        for (int c : n.children)
          if (c >= 0 && static_cast<std::size_t>(c) < child.size()) child[static_cast<std::size_t>(c)] = true;
      for (std::size_t i = 0; i < child.size(); ++i)
        if (!child[i]) roots.push_back(static_cast<int>(i));
      if (!m_.nodes.empty()) warn_once("the file has no scene: every root node is drawn");
    }
    visited_.assign(m_.nodes.size(), false);
    for (int n : roots) visit(n, Mat4::identity(), 0);
    if (!m_.animations.empty()) warn_once("animations are not read (the nodes are drawn at rest)");
    std::vector<std::uint32_t>& fm = out_.mesh.face_materials;
    if (std::any_of(face_material_.begin(), face_material_.end(), [](std::uint32_t v) { return v != kNoIndex; }))
      fm = face_material_;
    else
      fm.clear();
  }

 private:
  void visit(int index, const Mat4& parent, std::size_t depth) {
    if (index < 0 || static_cast<std::size_t>(index) >= m_.nodes.size())
      r_.error("nodes", "node " + std::to_string(index) + " does not exist");
    const std::size_t ni = static_cast<std::size_t>(index);
    const std::string where = at("nodes", ni);
    if (visited_[ni]) r_.error(where, "is reached twice (a node has at most one parent and no cycles)");
    if (depth >= kMaxGltfNodeDepth) r_.error(where, "lies deeper than " + std::to_string(kMaxGltfNodeDepth) + " nodes");
    visited_[ni] = true;
    const tg::Node& n = m_.nodes[ni];
    const Mat4 world = parent * node_matrix(n, r_, where);
    if (n.skin >= 0) warn_once("skins are not read (skinned meshes are drawn in their bind pose)");
    if (!n.weights.empty()) warn_once("morph targets are not read (meshes are drawn without them)");
    if (n.mesh >= 0) add_mesh(n.mesh, world, where);
    if (n.camera >= 0) add_camera(n.camera, world, where);
    if (auto it = n.extensions.find("KHR_lights_punctual"); it != n.extensions.end() && it->second.Has("light"))
      add_light(it->second.Get("light"), world, where);
    for (int c : n.children) visit(c, world, depth + 1);
  }

  void add_camera(int c, const Mat4& world, const std::string& where) {
    if (c < 0 || static_cast<std::size_t>(c) >= m_.cameras.size())
      r_.error(where, "camera " + std::to_string(c) + " does not exist");
    if (out_.camera) return;  // the first one only
    const tg::Camera& tc = m_.cameras[static_cast<std::size_t>(c)];
    GltfCamera cam;
    cam.eye = apply_point(world, {0, 0, 0});
    cam.forward = apply_direction(world, {0, 0, -1});
    cam.up = apply_direction(world, {0, 1, 0});
    if (!(length(cam.forward) > 0) || !(length(cross(cam.forward, cam.up)) > 0))
      r_.error(where, "the camera's transform is singular");
    cam.forward = normalize(cam.forward);
    cam.up = normalize(cam.up);
    const std::string cw = at("cameras", static_cast<std::size_t>(c));
    if (tc.type == "orthographic") {
      cam.orthographic = true;
      cam.ymag = std::abs(tc.orthographic.ymag);
      cam.znear = tc.orthographic.znear;
      cam.zfar = tc.orthographic.zfar;
      if (!(cam.ymag > 0) || !std::isfinite(cam.ymag)) r_.error(cw, "orthographic.ymag must be positive");
    } else {
      cam.yfov_deg = tc.perspective.yfov * 180.0 / 3.14159265358979323846;
      cam.aspect = tc.perspective.aspectRatio;
      cam.znear = tc.perspective.znear;
      cam.zfar = tc.perspective.zfar;
      if (!(cam.yfov_deg > 0 && cam.yfov_deg < 180)) r_.error(cw, "perspective.yfov must be an angle from 0 to π");
      if (!(cam.aspect >= 0) || !std::isfinite(cam.aspect)) r_.error(cw, "perspective.aspectRatio must be positive");
    }
    if (!(cam.znear >= 0) || !(cam.zfar >= 0) || !std::isfinite(cam.znear) || !std::isfinite(cam.zfar) ||
        (cam.zfar > 0 && cam.zfar <= cam.znear))
      r_.error(cw, "znear and zfar must be 0 ≤ znear < zfar");
    out_.camera = cam;
  }

  void add_light(const tg::Value& v, const Mat4& world, const std::string& where) {
    if (!v.IsNumber()) r_.error(where + ".extensions.KHR_lights_punctual.light", "must be a light index");
    const double li = v.GetNumberAsDouble();
    if (!(li >= 0 && li < static_cast<double>(m_.lights.size())))
      r_.error(where + ".extensions.KHR_lights_punctual.light", "light " + std::to_string(li) + " does not exist");
    const tg::Light& tl = m_.lights[static_cast<std::size_t>(li)];
    GltfLight l;
    l.name = tl.name;
    if (tl.type == "directional") l.type = GltfLight::Type::Directional;
    else if (tl.type == "point") l.type = GltfLight::Type::Point;
    else if (tl.type == "spot") l.type = GltfLight::Type::Spot;
    else {
      warn_once("lights of type '" + tl.type.substr(0, 32) + "' are not read");
      return;
    }
    if (tl.color.size() == 3) l.color = {tl.color[0], tl.color[1], tl.color[2]};
    l.intensity = tl.intensity;
    l.range = tl.range;
    l.inner_cone = tl.spot.innerConeAngle;
    l.outer_cone = tl.spot.outerConeAngle;
    const std::string lw = at("KHR_lights_punctual.lights", static_cast<std::size_t>(li));
    if (!std::isfinite(l.color.x + l.color.y + l.color.z) || l.color.x < 0 || l.color.y < 0 || l.color.z < 0)
      r_.error(lw, "color must be three non-negative numbers");
    if (!(l.intensity >= 0) || !std::isfinite(l.intensity)) r_.error(lw, "intensity must be a non-negative number");
    if (!(l.inner_cone >= 0 && l.inner_cone < l.outer_cone && l.outer_cone <= 1.5707963267948966))
      r_.error(lw, "spot cone angles must be 0 ≤ innerConeAngle < outerConeAngle ≤ π/2");
    l.position = apply_point(world, {0, 0, 0});
    l.direction = apply_direction(world, {0, 0, -1});
    if (!(length(l.direction) > 0)) r_.error(where, "the light's transform is singular");
    l.direction = normalize(l.direction);
    out_.lights.push_back(l);
  }

  void add_mesh(int mi, const Mat4& world, const std::string& where) {
    if (mi < 0 || static_cast<std::size_t>(mi) >= m_.meshes.size()) r_.error(where, "mesh " + std::to_string(mi) + " does not exist");
    const tg::Mesh& tm = m_.meshes[static_cast<std::size_t>(mi)];
    for (std::size_t p = 0; p < tm.primitives.size(); ++p) {
      const std::string pw = at("meshes", static_cast<std::size_t>(mi)) + "." + at("primitives", p);
      add_primitive(tm.primitives[p], world, pw);
    }
  }

  void add_primitive(const tg::Primitive& prim, const Mat4& world, const std::string& where) {
    if (prim.extensions.count("KHR_draco_mesh_compression")) {
      warn_once("KHR_draco_mesh_compression is not read: its compressed primitives are not drawn");
      return;
    }
    if (!prim.targets.empty()) warn_once("morph targets are not read (meshes are drawn without them)");
    const int mode = prim.mode < 0 ? TINYGLTF_MODE_TRIANGLES : prim.mode;
    if (mode != TINYGLTF_MODE_TRIANGLES && mode != TINYGLTF_MODE_TRIANGLE_STRIP && mode != TINYGLTF_MODE_TRIANGLE_FAN) {
      warn_once("primitives of mode " + std::to_string(mode) + " (points and lines) are not drawn");
      return;
    }
    const auto pos_it = prim.attributes.find("POSITION");
    if (pos_it == prim.attributes.end()) {
      warn_once("primitives without POSITION are not drawn");
      return;
    }
    const std::vector<double> pos = r_.read(pos_it->second, 3, where + ".attributes.POSITION");
    const std::size_t nv = pos.size() / 3;
    std::vector<double> nrm, uv;
    if (auto it = prim.attributes.find("NORMAL"); it != prim.attributes.end()) {
      nrm = r_.read(it->second, 3, where + ".attributes.NORMAL");
      if (nrm.size() / 3 != nv) r_.error(where, "NORMAL and POSITION have different counts");
    }
    std::uint32_t material = kNoIndex;
    int texcoord_set = 0;
    if (prim.material >= 0) {
      if (static_cast<std::size_t>(prim.material) >= m_.materials.size())
        r_.error(where, "material " + std::to_string(prim.material) + " does not exist");
      material = static_cast<std::uint32_t>(prim.material);
      texcoord_set = std::max(0, m_.materials[static_cast<std::size_t>(prim.material)].pbrMetallicRoughness.baseColorTexture.texCoord);
    }
    const std::string tc_name = "TEXCOORD_" + std::to_string(texcoord_set);
    if (auto it = prim.attributes.find(tc_name); it != prim.attributes.end()) {
      uv = r_.read(it->second, 2, where + ".attributes." + tc_name);
      if (uv.size() / 2 != nv) r_.error(where, tc_name + " and POSITION have different counts");
    }
    // The vertex sequence the mode turns into triangles.
    std::vector<std::uint32_t> seq;
    if (prim.indices >= 0) {
      seq = r_.indices(prim.indices, where + ".indices");
      for (std::uint32_t i : seq)
        if (i >= nv) r_.error(where + ".indices", "index " + std::to_string(i) + " is out of range (" + std::to_string(nv) + " vertices)");
    } else {
      seq.resize(nv);
      for (std::size_t i = 0; i < nv; ++i) seq[i] = static_cast<std::uint32_t>(i);
    }
    std::vector<std::array<std::uint32_t, 3>> tris;
    const std::size_t n = seq.size();
    if (mode == TINYGLTF_MODE_TRIANGLES)
      for (std::size_t i = 0; i + 2 < n; i += 3) tris.push_back({seq[i], seq[i + 1], seq[i + 2]});
    else if (mode == TINYGLTF_MODE_TRIANGLE_STRIP)  // triangle i: v_i, v_{i+1+i%2}, v_{i+2−i%2}
      for (std::size_t i = 0; i + 2 < n; ++i) tris.push_back({seq[i], seq[i + 1 + i % 2], seq[i + 2 - i % 2]});
    else  // fan: v_{i+1}, v_{i+2}, v_0
      for (std::size_t i = 0; i + 2 < n; ++i) tris.push_back({seq[i + 1], seq[i + 2], seq[0]});
    triangles_ += tris.size();
    if (triangles_ > kMaxGltfTriangles)
      r_.error(where, "the scene has more than " + std::to_string(kMaxGltfTriangles) + " triangles");

    const double det = determinant(world);
    if (det == 0 || !std::isfinite(det)) {
      warn_once("meshes under a singular node transform (a zero scale) are not drawn");
      return;
    }
    // The primitive as a mesh of its own, then moved into the scene's space (mesh.h's transform:
    // normals by the inverse transpose, windings reversed where det < 0).
    Mesh part;
    part.reserve(nv, tris.size(), 3 * tris.size());
    for (std::size_t i = 0; i < nv; ++i) part.positions.push_back({pos[3 * i], pos[3 * i + 1], pos[3 * i + 2]});
    for (std::size_t i = 0; i < nrm.size() / 3; ++i) {
      const Vec3 v{nrm[3 * i], nrm[3 * i + 1], nrm[3 * i + 2]};
      part.normals.push_back(length(v) > 0 ? normalize(v) : Vec3{0, 0, 1});
    }
    for (std::size_t i = 0; i < uv.size() / 2; ++i) part.texcoords.push_back({uv[2 * i], 1.0 - uv[2 * i + 1]});
    for (const auto& t : tris) {
      const std::span<const std::uint32_t> idx(t.data(), 3);
      part.add_face(idx, uv.empty() ? std::span<const std::uint32_t>{} : idx,
                    nrm.empty() ? std::span<const std::uint32_t>{} : idx);
    }
    transform(part, world);
    append(part, material);
  }

  void append(const Mesh& part, std::uint32_t material) {
    Mesh& m = out_.mesh;
    const auto base_p = static_cast<std::uint32_t>(m.positions.size());
    const auto base_t = static_cast<std::uint32_t>(m.texcoords.size());
    const auto base_n = static_cast<std::uint32_t>(m.normals.size());
    m.positions.insert(m.positions.end(), part.positions.begin(), part.positions.end());
    m.texcoords.insert(m.texcoords.end(), part.texcoords.begin(), part.texcoords.end());
    m.normals.insert(m.normals.end(), part.normals.begin(), part.normals.end());
    std::uint32_t p[3], t[3], n[3];
    for (std::size_t f = 0; f < part.face_count(); ++f) {
      const std::uint32_t c0 = part.face_begin(f);
      for (std::uint32_t k = 0; k < 3; ++k) {
        p[k] = base_p + part.position_indices[c0 + k];
        if (part.has_texcoords()) t[k] = base_t + part.texcoord_indices[c0 + k];
        if (part.has_normals()) n[k] = base_n + part.normal_indices[c0 + k];
      }
      m.add_face(std::span<const std::uint32_t>(p, 3),
                 part.has_texcoords() ? std::span<const std::uint32_t>(t, 3) : std::span<const std::uint32_t>{},
                 part.has_normals() ? std::span<const std::uint32_t>(n, 3) : std::span<const std::uint32_t>{});
      face_material_.push_back(material);
    }
  }

  const tg::Model& m_;
  Reader r_;
  GltfScene& out_;
  std::vector<bool> visited_;
  std::vector<std::uint32_t> face_material_;
  std::set<std::string> warned_;
  std::uint64_t triangles_ = 0;
};

// ---- Materials and images -------------------------------------------------------------------

std::string percent_decoded(const std::string& uri) {
  std::string out;
  for (std::size_t i = 0; i < uri.size(); ++i) {
    auto hex = [](char c) { return c >= '0' && c <= '9' ? c - '0' : c >= 'a' && c <= 'f' ? c - 'a' + 10 : c >= 'A' && c <= 'F' ? c - 'A' + 10 : -1; };
    if (uri[i] == '%' && i + 2 < uri.size() && hex(uri[i + 1]) >= 0 && hex(uri[i + 2]) >= 0) {
      out += static_cast<char>(hex(uri[i + 1]) * 16 + hex(uri[i + 2]));
      i += 2;
    } else {
      out += uri[i];
    }
  }
  return out;
}

void read_materials(const tg::Model& model, const std::string& name, const std::string& base_dir, GltfScene& out,
                    const std::function<void(const std::string&)>& warn) {
  const Reader r(model, name);
  std::set<std::string> names;
  std::map<int, int> image_of;  // glTF image → GltfScene::images
  for (std::size_t i = 0; i < model.materials.size(); ++i) {
    const tg::Material& tm = model.materials[i];
    const tg::PbrMetallicRoughness& pbr = tm.pbrMetallicRoughness;
    const std::string where = at("materials", i);
    GltfMaterial g;
    g.name = !tm.name.empty() && names.insert(tm.name).second ? tm.name : "material " + std::to_string(i);
    names.insert(g.name);
    if (pbr.baseColorFactor.size() == 4) {
      g.base_color = {pbr.baseColorFactor[0], pbr.baseColorFactor[1], pbr.baseColorFactor[2]};
      g.alpha = pbr.baseColorFactor[3];
    }
    g.metallic = pbr.metallicFactor;
    g.roughness = pbr.roughnessFactor;
    if (tm.emissiveFactor.size() == 3) g.emissive = {tm.emissiveFactor[0], tm.emissiveFactor[1], tm.emissiveFactor[2]};
    if (auto it = tm.extensions.find("KHR_materials_emissive_strength");
        it != tm.extensions.end() && it->second.Has("emissiveStrength") && it->second.Get("emissiveStrength").IsNumber())
      g.emissive = g.emissive * it->second.Get("emissiveStrength").GetNumberAsDouble();
    const double values[] = {g.base_color.x, g.base_color.y, g.base_color.z, g.alpha, g.metallic, g.roughness};
    for (double v : values)
      if (!(v >= 0 && v <= 1)) r.error(where, "baseColorFactor, metallicFactor and roughnessFactor must lie in [0, 1]");
    if (!std::isfinite(g.emissive.x + g.emissive.y + g.emissive.z) || g.emissive.x < 0 || g.emissive.y < 0 || g.emissive.z < 0)
      r.error(where, "emissiveFactor must be non-negative");
    g.blend = tm.alphaMode == "BLEND";
    if (tm.alphaMode == "MASK") warn("alphaMode MASK is not read (such materials are drawn opaque)");
    if (pbr.metallicRoughnessTexture.index >= 0) {
      // The factors then scale a texture that is not read; metals are rare where a texture
      // varies the metalness, so such a material is drawn as a dielectric of the roughness factor.
      warn("metallicRoughnessTexture is not read (such materials are drawn with metallic 0 and the roughness factor)");
      g.metallic = 0;
    }
    if (tm.normalTexture.index >= 0) warn("normalTexture is not read");
    if (tm.occlusionTexture.index >= 0) warn("occlusionTexture is not read");
    if (tm.emissiveTexture.index >= 0) warn("emissiveTexture is not read (emissiveFactor alone is used)");
    for (const auto& [ext, v] : tm.extensions)
      if (ext != "KHR_materials_emissive_strength") warn("material extension " + ext.substr(0, 64) + " is not read");
    if (const int ti = pbr.baseColorTexture.index; ti >= 0) {
      if (static_cast<std::size_t>(ti) >= model.textures.size()) r.error(where, "texture " + std::to_string(ti) + " does not exist");
      const tg::Texture& tex = model.textures[static_cast<std::size_t>(ti)];
      if (tex.sampler >= 0 && static_cast<std::size_t>(tex.sampler) < model.samplers.size())
        g.clamp = model.samplers[static_cast<std::size_t>(tex.sampler)].wrapS == TINYGLTF_TEXTURE_WRAP_CLAMP_TO_EDGE;
      if (tex.source < 0) {
        warn("textures without a source image (as in KHR_texture_basisu) are not read");
      } else if (static_cast<std::size_t>(tex.source) >= model.images.size()) {
        r.error(at("textures", static_cast<std::size_t>(ti)), "image " + std::to_string(tex.source) + " does not exist");
      } else {
        auto [it, inserted] = image_of.try_emplace(tex.source, static_cast<int>(out.images.size()));
        if (inserted) {
          const tg::Image& ti_img = model.images[static_cast<std::size_t>(tex.source)];
          GltfImage img;
          img.key = name + "#" + at("images", static_cast<std::size_t>(tex.source));
          img.mime_type = ti_img.mimeType;
          if (ti_img.bufferView >= 0) {
            const tg::BufferView* bv = static_cast<std::size_t>(ti_img.bufferView) < model.bufferViews.size()
                                           ? &model.bufferViews[static_cast<std::size_t>(ti_img.bufferView)]
                                           : nullptr;
            const std::size_t len = bv ? bv->byteLength : 0;
            const unsigned char* p = r.view_bytes(ti_img.bufferView, 0, len, at("images", static_cast<std::size_t>(tex.source)));
            img.bytes.assign(reinterpret_cast<const char*>(p), len);
          } else if (!ti_img.image.empty()) {
            img.bytes.assign(ti_img.image.begin(), ti_img.image.end());
          } else if (!ti_img.uri.empty()) {
            const std::filesystem::path u(percent_decoded(ti_img.uri));
            img.path = (u.is_absolute() || base_dir.empty() ? u : std::filesystem::path(base_dir) / u).string();
          } else {
            r.error(at("images", static_cast<std::size_t>(tex.source)), "has neither a uri nor a bufferView");
          }
          out.images.push_back(std::move(img));
        }
        g.base_color_image = it->second;
      }
    }
    MeshMaterial mm;
    mm.name = g.name;
    mm.kd = g.base_color;
    mm.d = g.blend ? g.alpha : 1.0;
    out.mesh.materials.push_back(mm);
    out.materials.push_back(std::move(g));
  }
}

// The first line of tinygltf's message, without its trailing newline.
std::string first_line(const std::string& s) {
  std::string line = s.substr(0, s.find('\n'));
  while (!line.empty() && (line.back() == '\r' || line.back() == ' ')) line.pop_back();
  return line.empty() ? std::string("malformed glTF") : line.substr(0, 300);
}

}  // namespace

bool is_gltf_file(const std::string& path) {
  std::string ext = std::filesystem::path(path).extension().string();
  for (char& c : ext) c = static_cast<char>(c >= 'A' && c <= 'Z' ? c - 'A' + 'a' : c);
  return ext == ".gltf" || ext == ".glb";
}

GltfScene parse_gltf(std::string_view bytes, const std::string& name, const std::string& base_dir) {
  if (bytes.size() > kMaxMeshFileBytes) fail(name + ": the file is larger than 1 GiB");
  tg::TinyGLTF loader;
  FsState fs;
  loader.SetFsCallbacks({&file_exists, &expand_path, &read_whole_file, &write_whole_file, &fs});
  loader.SetImageLoader(&keep_image_bytes, nullptr);
  tg::Model model;
  std::string err, warn;
  const bool glb = bytes.size() >= 4 && bytes.substr(0, 4) == "glTF";
  bool ok = false;
  try {
    ok = glb ? loader.LoadBinaryFromMemory(&model, &err, &warn, reinterpret_cast<const unsigned char*>(bytes.data()),
                                           static_cast<unsigned int>(bytes.size()), base_dir)
             : loader.LoadASCIIFromString(&model, &err, &warn, bytes.data(), static_cast<unsigned int>(bytes.size()), base_dir);
  } catch (const std::exception& e) {  // (a JSON value of an unexpected type, deep in the parser)
    fail(name + ": " + first_line(e.what()));
  }
  if (!fs.io_error.empty()) fail_io(name + ": " + fs.io_error);
  if (!ok) fail(name + ": " + first_line(err));

  GltfScene out;
  std::set<std::string> warned;
  auto warn_once = [&](const std::string& w) {
    if (warned.insert(w).second) out.warnings.push_back(w);
  };
  static const std::set<std::string> kRead = {"KHR_lights_punctual", "KHR_materials_emissive_strength"};
  for (const std::string& e : model.extensionsUsed)
    if (!kRead.count(e) && e != "KHR_draco_mesh_compression") warn_once("extension " + e.substr(0, 64) + " is not read");
  for (const std::string& e : model.extensionsRequired)
    if (!kRead.count(e) && e != "KHR_draco_mesh_compression")
      warn_once("required extension " + e.substr(0, 64) + " is not read (the picture may be wrong)");
  read_materials(model, name, base_dir, out, warn_once);
  Flattener flat(model, name, out);
  flat.run();
  // (The flattener's warnings are already in out.warnings; tinygltf's own remarks follow.)
  std::size_t from = 0;
  while (from < warn.size()) {
    const std::size_t nl = warn.find('\n', from);
    const std::string line = warn.substr(from, nl == std::string::npos ? std::string::npos : nl - from);
    if (!line.empty()) warn_once(line.substr(0, 300));
    if (nl == std::string::npos) break;
    from = nl + 1;
  }
  return out;
}

GltfScene read_gltf(const std::string& path) {
  return parse_gltf(read_file_bytes(path, kMaxMeshFileBytes, "a glTF file"), path, parent_directory(path));
}

}  // namespace softgfx
