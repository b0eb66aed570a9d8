#include "core/io/glb_container.h"

#include <cstdio>
#include <string>

#include "core/base/error_location.h"

namespace marionette::io {
namespace {

constexpr uint32_t kJsonChunk = 0x4E4F534A;
constexpr uint32_t kBinChunk = 0x004E4942;
constexpr size_t kHeaderSize = 12;
constexpr size_t kChunkHeaderSize = 8;

uint32_t ReadUint32(std::string_view bytes, size_t offset) {
  uint32_t value = 0;
  for (size_t k = 0; k < 4; ++k) {
    value |= static_cast<uint32_t>(static_cast<unsigned char>(bytes[offset + k])) << (8 * k);
  }
  return value;
}

std::string Hex(uint32_t value) {
  char text[16];
  std::snprintf(text, sizeof(text), "0x%08X", value);
  return text;
}

// Checks chunk `index` at `offset` (of type `type`, named `name`) and moves offset past it.
Status CheckChunk(std::string_view bytes, uint32_t length, int index, uint32_t type,
                  std::string_view name, size_t* offset, std::string_view file) {
  const std::string place = "GLB chunk " + std::to_string(index);
  if (*offset + kChunkHeaderSize > length) {
    return MakeError(file, place,
                     "header at byte " + std::to_string(*offset) + " runs past the GLB length " +
                         std::to_string(length));
  }
  const uint32_t chunk_length = ReadUint32(bytes, *offset);
  const uint32_t chunk_type = ReadUint32(bytes, *offset + 4);
  if (chunk_type != type) {
    return MakeError(
        file, place,
        "type " + Hex(chunk_type) + " is not " + std::string(name) + " (" + Hex(type) + ")");
  }
  const std::string named = place + " (" + std::string(name) + ")";
  if (chunk_length == 0) return MakeError(file, named, "empty");
  if (chunk_length % 4 != 0) {
    return MakeError(file, named,
                     "length " + std::to_string(chunk_length) + " is not a multiple of 4");
  }
  const size_t data = *offset + kChunkHeaderSize;
  if (chunk_length > length - data) {
    return MakeError(file, named,
                     std::to_string(chunk_length) + " bytes at byte " + std::to_string(data) +
                         " run past the GLB length " + std::to_string(length));
  }
  *offset = data + chunk_length;
  return Status::Ok();
}

}  // namespace

bool HasGlbMagic(std::string_view bytes) { return bytes.substr(0, 4) == "glTF"; }

Result<GlbLayout> CheckGlbContainer(std::string_view bytes, std::string_view file) {
  if (bytes.size() < kHeaderSize) {
    return MakeError(
        file, "",
        "truncated GLB: " + std::to_string(bytes.size()) + " bytes, the header alone needs 12");
  }
  if (!HasGlbMagic(bytes)) return MakeError(file, "", "not a GLB file (no 'glTF' magic)");
  const uint32_t version = ReadUint32(bytes, 4);
  if (version != 2) {
    return MakeError(file, "",
                     "GLB version " + std::to_string(version) + " is not supported (only 2)");
  }
  const uint32_t length = ReadUint32(bytes, 8);
  if (length > bytes.size()) {
    return MakeError(file, "",
                     "truncated GLB: the header says " + std::to_string(length) +
                         " bytes, the file has " + std::to_string(bytes.size()));
  }
  size_t offset = kHeaderSize;
  Status status = CheckChunk(bytes, length, 0, kJsonChunk, "JSON", &offset, file);
  if (!status.ok()) return status.error();
  const std::string_view json =
      bytes.substr(kHeaderSize + kChunkHeaderSize, offset - kHeaderSize - kChunkHeaderSize);
  if (offset < length) {
    status = CheckChunk(bytes, length, 1, kBinChunk, "BIN", &offset, file);
    if (!status.ok()) return status.error();
  }
  return GlbLayout{length, json};
}

}  // namespace marionette::io
