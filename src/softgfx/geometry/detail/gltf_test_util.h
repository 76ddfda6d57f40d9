// Test helper: glTF files assembled by hand — buffer bytes, buffer views and accessors appended
// one by one, the document written either as .gltf JSON with the buffer as a base64 data: URI or
// as a .glb container (12-byte header, JSON chunk padded with spaces, BIN chunk padded with
// zeros, as the specification's "Binary glTF Layout" prescribes).
#pragma once

#include <cstdint>
#include <cstring>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

namespace softgfx::test {

inline std::string base64(const std::string& in) {
  static const char* k = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
  std::string out;
  for (std::size_t i = 0; i < in.size(); i += 3) {
    const std::uint32_t b0 = static_cast<unsigned char>(in[i]);
    const std::uint32_t b1 = i + 1 < in.size() ? static_cast<unsigned char>(in[i + 1]) : 0;
    const std::uint32_t b2 = i + 2 < in.size() ? static_cast<unsigned char>(in[i + 2]) : 0;
    const std::uint32_t v = b0 << 16 | b1 << 8 | b2;
    out += k[v >> 18 & 63];
    out += k[v >> 12 & 63];
    out += i + 1 < in.size() ? k[v >> 6 & 63] : '=';
    out += i + 2 < in.size() ? k[v & 63] : '=';
  }
  return out;
}

template <class T>
std::string bytes_of(const std::vector<T>& v) {
  std::string s(v.size() * sizeof(T), '\0');
  if (!v.empty()) std::memcpy(s.data(), v.data(), s.size());
  return s;
}

struct GltfBuilder {
  nlohmann::json doc = {{"asset", {{"version", "2.0"}}}};
  std::string bin;

  // A buffer view of `bytes` (started on a 4-byte boundary); returns its index.
  int view(const std::string& bytes, int stride = 0) {
    while (bin.size() % 4) bin += '\0';
    nlohmann::json v = {{"buffer", 0}, {"byteOffset", bin.size()}, {"byteLength", bytes.size()}};
    if (stride) v["byteStride"] = stride;
    bin += bytes;
    doc["bufferViews"].push_back(v);
    return static_cast<int>(doc["bufferViews"].size() - 1);
  }
  int accessor(int view_index, int component_type, std::size_t count, const char* type, bool normalized = false,
               std::size_t offset = 0) {
    nlohmann::json a = {{"bufferView", view_index}, {"componentType", component_type}, {"count", count}, {"type", type}};
    if (normalized) a["normalized"] = true;
    if (offset) a["byteOffset"] = offset;
    doc["accessors"].push_back(a);
    return static_cast<int>(doc["accessors"].size() - 1);
  }
  int floats(const std::vector<float>& v, const char* type, int components) {
    return accessor(view(bytes_of(v)), 5126, v.size() / static_cast<std::size_t>(components), type);
  }

  nlohmann::json with_buffer(bool uri) const {
    nlohmann::json d = doc;
    nlohmann::json b = {{"byteLength", bin.size()}};
    if (uri) b["uri"] = "data:application/octet-stream;base64," + base64(bin);
    d["buffers"] = nlohmann::json::array({b});
    return d;
  }
  std::string gltf() const { return with_buffer(true).dump(); }
  std::string glb() const {
    std::string json = with_buffer(false).dump();
    while (json.size() % 4) json += ' ';
    std::string data = bin;
    while (data.size() % 4) data += '\0';
    std::string out;
    auto u32 = [&out](std::uint32_t v) {
      for (int i = 0; i < 4; ++i) out += static_cast<char>(v >> (8 * i) & 0xff);
    };
    out += "glTF";
    u32(2);
    u32(static_cast<std::uint32_t>(12 + 8 + json.size() + 8 + data.size()));
    u32(static_cast<std::uint32_t>(json.size()));
    out += "JSON";
    out += json;
    u32(static_cast<std::uint32_t>(data.size()));
    out += std::string("BIN\0", 4);
    out += data;
    return out;
  }
};

}  // namespace softgfx::test
