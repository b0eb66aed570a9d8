// Decodes one glTF accessor (glTF 2.0 §3.6.2) of a model that tinygltf has parsed, checking it
// against the specification and against what its user allows. Part of the glTF reader
// (gltf_reader.h); tinygltf stays inside core/io.
#pragma once

#include <tiny_gltf.h>

#include <cstddef>
#include <string>
#include <string_view>
#include <vector>

#include "core/base/result.h"

namespace marionette::io {

// The component types (and normalized flag) a use of an accessor allows, from the tables of the
// glTF 2.0 specification (§3.7.2.1 mesh attributes, §3.7.3.1 skins, §3.11 animation samplers).
enum class GltfStorage {
  kFloat,                       // FLOAT, not normalized
  kUnsignedInteger,             // UNSIGNED_BYTE, UNSIGNED_SHORT or UNSIGNED_INT, not normalized
  kUnsignedByteOrShort,         // UNSIGNED_BYTE or UNSIGNED_SHORT, not normalized
  kFloatOrNormalizedUnsigned,   // FLOAT, or normalized UNSIGNED_BYTE or UNSIGNED_SHORT
  kFloatOrNormalizedAnyInteger  // FLOAT, or normalized BYTE, UNSIGNED_BYTE, SHORT, UNSIGNED_SHORT
};

// Who reads an accessor and what it needs.
struct GltfAccessorUse {
  std::string place;  // the referring property: "meshes[0].primitives[1].attributes.NORMAL"
  int type = TINYGLTF_TYPE_SCALAR;  // the accessor type needed (TINYGLTF_TYPE_*)
  GltfStorage storage = GltfStorage::kFloat;
};

// The decoded elements of an accessor.
struct GltfAccessorValues {
  size_t count = 0;    // elements
  int components = 0;  // numbers per element: 1 (SCALAR), 2, 3, 4 (VECn), 16 (MAT4)
  // count by components, row-major; matrices column-major within their row (as stored).
  // Integers exactly; normalized integers mapped to [0, 1] (unsigned) or [-1, 1] (signed) by
  // the specification's formulas (§3.11, e.g. max(c / 127, -1) for BYTE).
  std::vector<double> values;

  double at(size_t element, int component) const {
    return values[element * static_cast<size_t>(components) + static_cast<size_t>(component)];
  }
};

// Reads accessors[index] for `use`. Checks, with errors "<file>: <use.place>: accessors[k]: ..."
// for what the use requires: the index exists; the type; the componentType and normalized flag
// (GltfStorage); every value finite. And "<file>: accessors[k]: ..." (or "bufferViews[v]: ...")
// for the accessor's own layout: count ≥ 1; the bufferView and its buffer exist; the bufferView
// lies inside its buffer; byteStride ≥ the element size; byteOffset (within the view and within
// the buffer) a multiple of the component size; count elements at that stride inside the view.
// An accessor without a bufferView reads as zeros (at most 2^24 elements). Sparse accessors are
// supported: count within [1, accessor count], indices UNSIGNED_BYTE/SHORT/INT strictly increasing
// and below the count, indices and values inside their bufferViews (tightly packed). Matrices must
// be FLOAT (no column padding). Nothing is read out of bounds whatever the file says.
Result<GltfAccessorValues> ReadGltfAccessor(const tinygltf::Model& model, int index,
                                            const GltfAccessorUse& use, std::string_view file);

// "SCALAR", "VEC2", ..., "MAT4", or the number for an unknown type.
std::string GltfTypeName(int type);

}  // namespace marionette::io
