#include "core/io/gltf_accessor_reader.h"

#include <algorithm>
#include <bit>
#include <cmath>
#include <cstdint>

#include "core/base/error_location.h"
#include "core/io/gltf_place.h"

namespace marionette::io {
namespace {

constexpr int kByte = TINYGLTF_COMPONENT_TYPE_BYTE;
constexpr int kUnsignedByte = TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE;
constexpr int kShort = TINYGLTF_COMPONENT_TYPE_SHORT;
constexpr int kUnsignedShort = TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT;
constexpr int kUnsignedInt = TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT;
constexpr int kFloat = TINYGLTF_COMPONENT_TYPE_FLOAT;

// Elements stored in a bufferView are bounded by the buffer's size; an accessor without one
// (all zeros, maybe made sparse) is bounded by this, so that no count makes a huge allocation.
constexpr size_t kMaxZeroElements = size_t{1} << 24;

// A validated range of bytes inside a buffer.
struct Bytes {
  const unsigned char* data = nullptr;
  size_t size = 0;
};

std::string ComponentTypeName(int component_type) {
  switch (component_type) {
    case kByte:
      return "BYTE";
    case kUnsignedByte:
      return "UNSIGNED_BYTE";
    case kShort:
      return "SHORT";
    case kUnsignedShort:
      return "UNSIGNED_SHORT";
    case TINYGLTF_COMPONENT_TYPE_INT:
      return "INT";
    case kUnsignedInt:
      return "UNSIGNED_INT";
    case kFloat:
      return "FLOAT";
    default:
      return "unknown";
  }
}

size_t ComponentSize(int component_type) {
  switch (component_type) {
    case kByte:
    case kUnsignedByte:
      return 1;
    case kShort:
    case kUnsignedShort:
      return 2;
    case kUnsignedInt:
    case kFloat:
      return 4;
    default:
      return 0;  // not supported by any use
  }
}

int ComponentCount(int type) {
  switch (type) {
    case TINYGLTF_TYPE_SCALAR:
      return 1;
    case TINYGLTF_TYPE_VEC2:
      return 2;
    case TINYGLTF_TYPE_VEC3:
      return 3;
    case TINYGLTF_TYPE_VEC4:
      return 4;
    case TINYGLTF_TYPE_MAT4:
      return 16;
    default:
      return 0;
  }
}

bool StorageAllows(GltfStorage storage, int component_type, bool normalized) {
  const bool is_float = component_type == kFloat && !normalized;
  const bool small_unsigned = component_type == kUnsignedByte || component_type == kUnsignedShort;
  const bool small_signed = component_type == kByte || component_type == kShort;
  switch (storage) {
    case GltfStorage::kFloat:
      return is_float;
    case GltfStorage::kUnsignedInteger:
      return !normalized && (small_unsigned || component_type == kUnsignedInt);
    case GltfStorage::kUnsignedByteOrShort:
      return !normalized && small_unsigned;
    case GltfStorage::kFloatOrNormalizedUnsigned:
      return is_float || (normalized && small_unsigned);
    case GltfStorage::kFloatOrNormalizedAnyInteger:
      return is_float || (normalized && (small_unsigned || small_signed));
  }
  return false;
}

std::string StorageDescription(GltfStorage storage) {
  switch (storage) {
    case GltfStorage::kFloat:
      return "FLOAT";
    case GltfStorage::kUnsignedInteger:
      return "UNSIGNED_BYTE, UNSIGNED_SHORT or UNSIGNED_INT, not normalized";
    case GltfStorage::kUnsignedByteOrShort:
      return "UNSIGNED_BYTE or UNSIGNED_SHORT, not normalized";
    case GltfStorage::kFloatOrNormalizedUnsigned:
      return "FLOAT, or normalized UNSIGNED_BYTE or UNSIGNED_SHORT";
    case GltfStorage::kFloatOrNormalizedAnyInteger:
      return "FLOAT, or normalized BYTE, UNSIGNED_BYTE, SHORT or UNSIGNED_SHORT";
  }
  return {};
}

// "" when `accessor` has the type and storage `use` needs, else the problem.
std::string CheckUse(const tinygltf::Accessor& accessor, const GltfAccessorUse& use) {
  if (accessor.type != use.type) {
    return "type " + GltfTypeName(accessor.type) + " is not allowed here, expected " +
           GltfTypeName(use.type);
  }
  if (!StorageAllows(use.storage, accessor.componentType, accessor.normalized)) {
    return std::string("componentType ") + (accessor.normalized ? "normalized " : "") +
           ComponentTypeName(accessor.componentType) + " (" +
           std::to_string(accessor.componentType) + ") is not allowed here, expected " +
           StorageDescription(use.storage);
  }
  return {};
}

uint32_t LittleEndian(const unsigned char* p, size_t size) {
  uint32_t value = 0;
  for (size_t k = 0; k < size; ++k) value |= static_cast<uint32_t>(p[k]) << (8 * k);
  return value;
}

// One component at `p` as a double (glTF 2.0 §3.11 for normalized integers).
double ReadComponent(const unsigned char* p, int component_type, bool normalized) {
  switch (component_type) {
    case kByte: {
      const double c = static_cast<int8_t>(p[0]);
      return normalized ? std::max(c / 127.0, -1.0) : c;
    }
    case kUnsignedByte:
      return normalized ? p[0] / 255.0 : p[0];
    case kShort: {
      const double c = static_cast<int16_t>(static_cast<uint16_t>(LittleEndian(p, 2)));
      return normalized ? std::max(c / 32767.0, -1.0) : c;
    }
    case kUnsignedShort: {
      const double c = LittleEndian(p, 2);
      return normalized ? c / 65535.0 : c;
    }
    case kUnsignedInt:
      return LittleEndian(p, 4);
    default:  // kFloat; other types are refused before reading
      return std::bit_cast<float>(LittleEndian(p, 4));
  }
}

// Decodes the element at `p` (checked to lie inside its bufferView) into element `element` of
// *values.
void DecodeElement(const unsigned char* p, const tinygltf::Accessor& accessor, size_t element,
                   GltfAccessorValues* values) {
  const size_t component_size = ComponentSize(accessor.componentType);
  const auto components = static_cast<size_t>(values->components);
  for (size_t c = 0; c < components; ++c) {
    values->values[element * components + c] =
        ReadComponent(p + c * component_size, accessor.componentType, accessor.normalized);
  }
}

// The bytes of bufferViews[view], checked to lie inside their buffer.
Result<Bytes> ViewBytes(const tinygltf::Model& model, int view, std::string_view place,
                        std::string_view file) {
  if (!GltfIndexValid(view, model.bufferViews.size())) {
    return MakeError(file, place, GltfIndexProblem("bufferView", view, model.bufferViews.size()));
  }
  const tinygltf::BufferView& buffer_view = model.bufferViews[static_cast<size_t>(view)];
  const std::string view_place = GltfPlace("bufferViews", static_cast<size_t>(view));
  if (!GltfIndexValid(buffer_view.buffer, model.buffers.size())) {
    return MakeError(file, view_place,
                     GltfIndexProblem("buffer", buffer_view.buffer, model.buffers.size()));
  }
  const std::vector<unsigned char>& data =
      model.buffers[static_cast<size_t>(buffer_view.buffer)].data;
  if (buffer_view.byteOffset > data.size() ||
      buffer_view.byteLength > data.size() - buffer_view.byteOffset) {
    return MakeError(file, view_place,
                     "byteOffset " + std::to_string(buffer_view.byteOffset) + " + byteLength " +
                         std::to_string(buffer_view.byteLength) + " runs past the end of " +
                         GltfPlace("buffers", static_cast<size_t>(buffer_view.buffer)) + " (" +
                         std::to_string(data.size()) + " bytes)");
  }
  return Bytes{data.data() + buffer_view.byteOffset, buffer_view.byteLength};
}

// True when `count` items of `stride` bytes, the last one `last` bytes, starting at `offset`,
// fit in `size` bytes (without overflow).
bool Fits(size_t offset, size_t count, size_t stride, size_t last, size_t size) {
  if (offset > size || count == 0) return count == 0 && offset <= size;
  const size_t room = size - offset;
  if (last > room) return false;
  return count - 1 <= (room - last) / stride;
}

std::string RunsPast(size_t offset, size_t count, size_t stride, size_t element, int view,
                     size_t view_size) {
  std::string what = offset > 0 ? "byteOffset " + std::to_string(offset) + " + " : "";
  what += "count " + std::to_string(count);
  what += stride == element ? " × " + std::to_string(element) + " bytes"
                            : " at byteStride " + std::to_string(stride) + " (" +
                                  std::to_string(element) + "-byte elements)";
  return what + " runs past the end of " + GltfPlace("bufferViews", static_cast<size_t>(view)) +
         " (" + std::to_string(view_size) + " bytes)";
}

// Reads the elements stored in the accessor's bufferView into values->values.
Status ReadDense(const tinygltf::Model& model, const tinygltf::Accessor& accessor,
                 std::string_view place, std::string_view file, GltfAccessorValues* values) {
  const Result<Bytes> bytes = ViewBytes(model, accessor.bufferView, place, file);
  if (!bytes.ok()) return bytes.error();
  const tinygltf::BufferView& view = model.bufferViews[static_cast<size_t>(accessor.bufferView)];
  const size_t component_size = ComponentSize(accessor.componentType);
  const size_t element = component_size * static_cast<size_t>(values->components);
  const size_t stride = view.byteStride > 0 ? view.byteStride : element;
  if (stride < element) {
    return MakeError(file, place,
                     "byteStride " + std::to_string(stride) + " of " +
                         GltfPlace("bufferViews", static_cast<size_t>(accessor.bufferView)) +
                         " is smaller than one element (" + std::to_string(element) + " bytes)");
  }
  if (accessor.byteOffset % component_size != 0 ||
      (view.byteOffset + accessor.byteOffset) % component_size != 0) {
    return MakeError(file, place,
                     "byteOffset " + std::to_string(accessor.byteOffset) + " (buffer byte " +
                         std::to_string(view.byteOffset + accessor.byteOffset) +
                         ") is not a multiple of the component size (" +
                         std::to_string(component_size) + " bytes)");
  }
  if (!Fits(accessor.byteOffset, accessor.count, stride, element, bytes->size)) {
    return MakeError(file, place,
                     RunsPast(accessor.byteOffset, accessor.count, stride, element,
                              accessor.bufferView, bytes->size));
  }
  values->values.assign(accessor.count * static_cast<size_t>(values->components), 0.0);
  for (size_t i = 0; i < accessor.count; ++i) {
    DecodeElement(bytes->data + accessor.byteOffset + i * stride, accessor, i, values);
  }
  return Status::Ok();
}

// The sparse indices, checked: strictly increasing, below the accessor's count.
Result<std::vector<size_t>> ReadSparseIndices(const tinygltf::Model& model,
                                              const tinygltf::Accessor& accessor,
                                              const std::string& place, std::string_view file) {
  const auto& indices = accessor.sparse.indices;
  const size_t count = static_cast<size_t>(accessor.sparse.count);
  const size_t size = ComponentSize(indices.componentType);
  const bool is_unsigned = indices.componentType == kUnsignedByte ||
                           indices.componentType == kUnsignedShort ||
                           indices.componentType == kUnsignedInt;
  if (!is_unsigned) {
    return MakeError(file, place,
                     "componentType " + ComponentTypeName(indices.componentType) + " (" +
                         std::to_string(indices.componentType) +
                         ") is not allowed, expected UNSIGNED_BYTE, UNSIGNED_SHORT or "
                         "UNSIGNED_INT");
  }
  const Result<Bytes> bytes = ViewBytes(model, indices.bufferView, place, file);
  if (!bytes.ok()) return bytes.error();
  const size_t offset = static_cast<size_t>(std::max(indices.byteOffset, 0));
  if (indices.byteOffset < 0 || !Fits(offset, count, size, size, bytes->size)) {
    return MakeError(file, place,
                     RunsPast(offset, count, size, size, indices.bufferView, bytes->size));
  }
  std::vector<size_t> result(count);
  for (size_t k = 0; k < count; ++k) {
    result[k] = LittleEndian(bytes->data + offset + k * size, size);
    if (result[k] >= accessor.count) {
      return MakeError(file, place,
                       "element " + std::to_string(k) + ": index " + std::to_string(result[k]) +
                           " out of range [0, " + std::to_string(accessor.count) + ")");
    }
    if (k > 0 && result[k] <= result[k - 1]) {
      return MakeError(file, place,
                       "element " + std::to_string(k) + ": index " + std::to_string(result[k]) +
                           " does not increase (the previous is " + std::to_string(result[k - 1]) +
                           ")");
    }
  }
  return result;
}

// Replaces the elements named by the accessor's sparse indices with its sparse values.
Status ApplySparse(const tinygltf::Model& model, const tinygltf::Accessor& accessor,
                   const std::string& place, std::string_view file, GltfAccessorValues* values) {
  const int count = accessor.sparse.count;
  if (count < 1 || static_cast<size_t>(count) > accessor.count) {
    return MakeError(file, place + ".sparse",
                     "count " + std::to_string(count) + " out of range [1, " +
                         std::to_string(accessor.count) + "]");
  }
  const Result<std::vector<size_t>> indices =
      ReadSparseIndices(model, accessor, place + ".sparse.indices", file);
  if (!indices.ok()) return indices.error();
  const std::string values_place = place + ".sparse.values";
  const auto& sparse_values = accessor.sparse.values;
  const Result<Bytes> bytes = ViewBytes(model, sparse_values.bufferView, values_place, file);
  if (!bytes.ok()) return bytes.error();
  const size_t component_size = ComponentSize(accessor.componentType);
  const size_t element = component_size * static_cast<size_t>(values->components);
  const size_t offset = static_cast<size_t>(std::max(sparse_values.byteOffset, 0));
  if (sparse_values.byteOffset < 0 ||
      !Fits(offset, static_cast<size_t>(count), element, element, bytes->size)) {
    return MakeError(file, values_place,
                     RunsPast(offset, static_cast<size_t>(count), element, element,
                              sparse_values.bufferView, bytes->size));
  }
  for (size_t k = 0; k < indices->size(); ++k) {
    DecodeElement(bytes->data + offset + k * element, accessor, (*indices)[k], values);
  }
  return Status::Ok();
}

// "" when every value is finite, else the first element that is not.
std::string CheckFinite(const GltfAccessorValues& values) {
  for (size_t k = 0; k < values.values.size(); ++k) {
    if (!std::isfinite(values.values[k])) {
      return "element " + std::to_string(k / static_cast<size_t>(values.components)) +
             " is not finite (" + GltfNumber(values.values[k]) + ")";
    }
  }
  return {};
}

}  // namespace

std::string GltfTypeName(int type) {
  switch (type) {
    case TINYGLTF_TYPE_SCALAR:
      return "SCALAR";
    case TINYGLTF_TYPE_VEC2:
      return "VEC2";
    case TINYGLTF_TYPE_VEC3:
      return "VEC3";
    case TINYGLTF_TYPE_VEC4:
      return "VEC4";
    case TINYGLTF_TYPE_MAT2:
      return "MAT2";
    case TINYGLTF_TYPE_MAT3:
      return "MAT3";
    case TINYGLTF_TYPE_MAT4:
      return "MAT4";
    default:
      return std::to_string(type);
  }
}

Result<GltfAccessorValues> ReadGltfAccessor(const tinygltf::Model& model, int index,
                                            const GltfAccessorUse& use, std::string_view file) {
  if (!GltfIndexValid(index, model.accessors.size())) {
    return MakeError(file, use.place, GltfIndexProblem("accessor", index, model.accessors.size()));
  }
  const tinygltf::Accessor& accessor = model.accessors[static_cast<size_t>(index)];
  const std::string place = GltfPlace("accessors", static_cast<size_t>(index));
  const std::string use_place = use.place + ": " + place;
  std::string problem = CheckUse(accessor, use);
  if (!problem.empty()) return MakeError(file, use_place, problem);
  if (accessor.count < 1) return MakeError(file, place, "count 0 (at least 1 is needed)");
  GltfAccessorValues values;
  values.count = accessor.count;
  values.components = ComponentCount(accessor.type);
  if (accessor.bufferView != -1) {  // -1: no bufferView
    const Status dense = ReadDense(model, accessor, place, file, &values);
    if (!dense.ok()) return dense.error();
  } else if (accessor.count > kMaxZeroElements) {
    return MakeError(file, place,
                     "count " + std::to_string(accessor.count) +
                         " is too large for an accessor without a bufferView (at most " +
                         std::to_string(kMaxZeroElements) + ")");
  } else {
    values.values.assign(accessor.count * static_cast<size_t>(values.components), 0.0);
  }
  if (accessor.sparse.isSparse) {
    const Status sparse = ApplySparse(model, accessor, place, file, &values);
    if (!sparse.ok()) return sparse.error();
  }
  problem = CheckFinite(values);
  if (!problem.empty()) return MakeError(file, use_place, problem);
  return values;
}

}  // namespace marionette::io
