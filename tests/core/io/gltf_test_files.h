// Helpers for the glTF reader tests: base64, GLB packing, and a builder of small .gltf files
// whose buffer is one base64 data URI.
#pragma once

#include <cstdint>
#include <initializer_list>
#include <nlohmann/json.hpp>
#include <string>
#include <string_view>

#include "tests/core/io/reader_test_files.h"

namespace marionette::testing {

// Standard base64 (RFC 4648) with '=' padding.
inline std::string Base64(std::string_view bytes) {
  static constexpr char kDigits[] =
      "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
  std::string text;
  for (size_t i = 0; i < bytes.size(); i += 3) {
    uint32_t group = static_cast<uint32_t>(static_cast<unsigned char>(bytes[i])) << 16;
    if (i + 1 < bytes.size()) group |= uint32_t{static_cast<unsigned char>(bytes[i + 1])} << 8;
    if (i + 2 < bytes.size()) group |= uint32_t{static_cast<unsigned char>(bytes[i + 2])};
    text += kDigits[(group >> 18) & 63];
    text += kDigits[(group >> 12) & 63];
    text += i + 1 < bytes.size() ? kDigits[(group >> 6) & 63] : '=';
    text += i + 2 < bytes.size() ? kDigits[group & 63] : '=';
  }
  return text;
}

// A GLB file: `json` (space-padded) as chunk 0 and `bin` (zero-padded) as chunk 1 when not
// empty.
inline std::string MakeGlb(std::string json, std::string bin) {
  json.append((4 - json.size() % 4) % 4, ' ');
  bin.append((4 - bin.size() % 4) % 4, '\0');
  std::string body;
  AppendLittleEndian(&body, static_cast<uint32_t>(json.size()));
  AppendLittleEndian(&body, uint32_t{0x4E4F534A});
  body += json;
  if (!bin.empty()) {
    AppendLittleEndian(&body, static_cast<uint32_t>(bin.size()));
    AppendLittleEndian(&body, uint32_t{0x004E4942});
    body += bin;
  }
  std::string glb = "glTF";
  AppendLittleEndian(&glb, uint32_t{2});
  AppendLittleEndian(&glb, static_cast<uint32_t>(12 + body.size()));
  return glb + body;
}

// Builds a glTF document with one buffer: views and accessors are appended, the rest of the
// document is edited in `json` directly.
class GltfBuilder {
 public:
  GltfBuilder() { json["asset"] = {{"version", "2.0"}}; }

  // Appends `bytes` (at a 4-byte aligned offset) as a new bufferView; its index.
  int AddView(const std::string& bytes, int byte_stride = 0) {
    buffer_.append((4 - buffer_.size() % 4) % 4, '\0');
    nlohmann::json view = {
        {"buffer", 0}, {"byteOffset", buffer_.size()}, {"byteLength", bytes.size()}};
    if (byte_stride > 0) view["byteStride"] = byte_stride;
    buffer_ += bytes;
    json["bufferViews"].push_back(view);
    return static_cast<int>(json["bufferViews"].size()) - 1;
  }

  // Appends an accessor of `view` (-1 for none); its index.
  int AddAccessor(int view, int component_type, int count, const std::string& type,
                  int byte_offset = 0, bool normalized = false) {
    nlohmann::json accessor = {{"componentType", component_type}, {"count", count}, {"type", type}};
    if (view >= 0) accessor["bufferView"] = view;
    if (byte_offset > 0) accessor["byteOffset"] = byte_offset;
    if (normalized) accessor["normalized"] = true;
    json["accessors"].push_back(accessor);
    return static_cast<int>(json["accessors"].size()) - 1;
  }

  // The .gltf text, the buffer (when not empty) as a base64 data URI.
  std::string Text() const {
    nlohmann::json document = json;
    if (!buffer_.empty()) {
      document["buffers"] = nlohmann::json::array();
      document["buffers"].push_back(
          {{"byteLength", buffer_.size()},
           {"uri", "data:application/octet-stream;base64," + Base64(buffer_)}});
    }
    return document.dump(2);
  }

  nlohmann::json json;

 private:
  std::string buffer_;
};

// The little-endian bytes of `values` of type T, one after the other.
template <typename T>
std::string Bytes(std::initializer_list<T> values) {
  std::string bytes;
  for (T value : values) AppendLittleEndian(&bytes, value);
  return bytes;
}

}  // namespace marionette::testing
