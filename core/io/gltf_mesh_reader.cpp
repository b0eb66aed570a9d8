#include "core/io/gltf_mesh_reader.h"

#include <algorithm>
#include <cctype>
#include <cstdint>
#include <string>

#include "core/base/error_location.h"
#include "core/io/gltf_accessor_reader.h"
#include "core/io/gltf_place.h"

namespace marionette::io {
namespace {

constexpr int kInfluenceSets = 2;  // JOINTS_0/WEIGHTS_0 and JOINTS_1/WEIGHTS_1: 8 slots

std::string ModeName(int mode) {
  static constexpr const char* kNames[] = {
      "POINTS", "LINES", "LINE_LOOP", "LINE_STRIP", "TRIANGLES", "TRIANGLE_STRIP", "TRIANGLE_FAN"};
  return mode >= 0 && mode < 7 ? kNames[mode] : "unknown";
}

// One primitive being read, and where it is for error messages.
struct PrimitiveSource {
  const tinygltf::Model& model;
  const tinygltf::Primitive& primitive;
  std::string place;  // `meshes[0] ("Body").primitives[1]`
  std::string_view file;
};

int AttributeAccessor(const PrimitiveSource& source, const std::string& name) {
  const auto it = source.primitive.attributes.find(name);
  return it == source.primitive.attributes.end() ? -1 : it->second;
}

// Attribute `name`, which must have `vertex_count` elements (any count for POSITION).
Result<GltfAccessorValues> ReadAttribute(const PrimitiveSource& source, const std::string& name,
                                         int type, GltfStorage storage, size_t vertex_count) {
  const int index = AttributeAccessor(source, name);
  const GltfAccessorUse use{source.place + ".attributes." + name, type, storage};
  Result<GltfAccessorValues> values = ReadGltfAccessor(source.model, index, use, source.file);
  if (values.ok() && name != "POSITION" && values->count != vertex_count) {
    return MakeError(source.file,
                     use.place + ": " + GltfPlace("accessors", static_cast<size_t>(index)),
                     "count " + std::to_string(values->count) + ", expected " +
                         std::to_string(vertex_count) + " (the POSITION count)");
  }
  return values;
}

// The set number n of a "JOINTS_n" or "WEIGHTS_n" attribute, -1 for other attributes.
int InfluenceSet(const std::string& name) {
  for (const std::string_view prefix : {"JOINTS_", "WEIGHTS_"}) {
    if (!name.starts_with(prefix) || name.size() == prefix.size()) continue;
    const std::string digits = name.substr(prefix.size());
    if (digits.size() > 3 || !std::all_of(digits.begin(), digits.end(),
                                          [](unsigned char c) { return std::isdigit(c) != 0; })) {
      return -1;
    }
    return std::stoi(digits);
  }
  return -1;
}

// JOINTS_n and WEIGHTS_n in pairs, n < kInfluenceSets.
Status CheckInfluenceSets(const PrimitiveSource& source) {
  for (const auto& [name, accessor] : source.primitive.attributes) {
    const int set = InfluenceSet(name);
    if (set < 0) continue;
    if (set >= kInfluenceSets) {
      return MakeError(source.file, source.place + ".attributes." + name,
                       "more than 2 sets of joints and weights (8 influences) are not supported");
    }
    const bool is_joints = name.starts_with("JOINTS_");
    const std::string partner = (is_joints ? "WEIGHTS_" : "JOINTS_") + std::to_string(set);
    if (AttributeAccessor(source, partner) == -1) {
      return MakeError(source.file, source.place, name + " without " + partner);
    }
  }
  return Status::Ok();
}

Status ReadTriangles(const PrimitiveSource& source, size_t vertex_count, GltfPrimitive* out) {
  if (source.primitive.indices == -1) {
    if (vertex_count % 3 != 0) {
      return MakeError(
          source.file, source.place,
          "no indices and " + std::to_string(vertex_count) + " vertices, not a multiple of 3");
    }
    out->triangles.resize(static_cast<Eigen::Index>(vertex_count / 3), 3);
    for (Eigen::Index k = 0; k < out->triangles.size(); ++k) {
      out->triangles.data()[k] = static_cast<int>(k);
    }
    return Status::Ok();
  }
  const GltfAccessorUse use{source.place + ".indices", TINYGLTF_TYPE_SCALAR,
                            GltfStorage::kUnsignedInteger};
  const Result<GltfAccessorValues> indices =
      ReadGltfAccessor(source.model, source.primitive.indices, use, source.file);
  if (!indices.ok()) return indices.error();
  const std::string place =
      use.place + ": " + GltfPlace("accessors", static_cast<size_t>(source.primitive.indices));
  if (indices->count % 3 != 0) {
    return MakeError(source.file, place,
                     "count " + std::to_string(indices->count) + " is not a multiple of 3");
  }
  out->triangles.resize(static_cast<Eigen::Index>(indices->count / 3), 3);
  for (size_t k = 0; k < indices->count; ++k) {
    const double index = indices->values[k];
    if (index >= static_cast<double>(vertex_count)) {
      return MakeError(source.file, place,
                       "element " + std::to_string(k) + ": vertex index " +
                           std::to_string(static_cast<uint64_t>(index)) + " out of range [0, " +
                           std::to_string(vertex_count) + ")");
    }
    out->triangles.data()[k] = static_cast<int>(index);
  }
  return Status::Ok();
}

// JOINTS_n and WEIGHTS_n into slots 4n .. 4n+3 of out->joints and out->weights.
Status ReadInfluences(const PrimitiveSource& source, size_t vertex_count, GltfPrimitive* out) {
  const auto rows = static_cast<Eigen::Index>(vertex_count);
  for (int set = 0; set < kInfluenceSets; ++set) {
    const std::string suffix = std::to_string(set);
    if (AttributeAccessor(source, "JOINTS_" + suffix) == -1) continue;
    const Result<GltfAccessorValues> joints =
        ReadAttribute(source, "JOINTS_" + suffix, TINYGLTF_TYPE_VEC4,
                      GltfStorage::kUnsignedByteOrShort, vertex_count);
    if (!joints.ok()) return joints.error();
    const Result<GltfAccessorValues> weights =
        ReadAttribute(source, "WEIGHTS_" + suffix, TINYGLTF_TYPE_VEC4,
                      GltfStorage::kFloatOrNormalizedUnsigned, vertex_count);
    if (!weights.ok()) return weights.error();
    if (out->joints.rows() == 0) {
      out->joints.setZero(rows, 8);
      out->weights.setZero(rows, 8);
    }
    for (Eigen::Index v = 0; v < rows; ++v) {
      for (int c = 0; c < 4; ++c) {
        out->joints(v, 4 * set + c) = static_cast<int>(joints->at(static_cast<size_t>(v), c));
        out->weights(v, 4 * set + c) = weights->at(static_cast<size_t>(v), c);
      }
    }
  }
  return Status::Ok();
}

template <int Columns>
Eigen::Matrix<double, Eigen::Dynamic, Columns, Eigen::RowMajor> Rows(
    const GltfAccessorValues& values) {
  return Eigen::Map<const Eigen::Matrix<double, Eigen::Dynamic, Columns, Eigen::RowMajor>>(
      values.values.data(), static_cast<Eigen::Index>(values.count), Columns);
}

Status ReadVertexData(const PrimitiveSource& source, GltfPrimitive* out) {
  if (AttributeAccessor(source, "POSITION") == -1) {
    return MakeError(source.file, source.place, "no POSITION attribute");
  }
  const Result<GltfAccessorValues> positions =
      ReadAttribute(source, "POSITION", TINYGLTF_TYPE_VEC3, GltfStorage::kFloat, 0);
  if (!positions.ok()) return positions.error();
  out->positions = Rows<3>(*positions);
  const size_t vertex_count = positions->count;
  if (AttributeAccessor(source, "NORMAL") != -1) {
    const Result<GltfAccessorValues> normals =
        ReadAttribute(source, "NORMAL", TINYGLTF_TYPE_VEC3, GltfStorage::kFloat, vertex_count);
    if (!normals.ok()) return normals.error();
    out->normals = Rows<3>(*normals);
  }
  if (AttributeAccessor(source, "TEXCOORD_0") != -1) {
    const Result<GltfAccessorValues> uvs =
        ReadAttribute(source, "TEXCOORD_0", TINYGLTF_TYPE_VEC2,
                      GltfStorage::kFloatOrNormalizedUnsigned, vertex_count);
    if (!uvs.ok()) return uvs.error();
    out->uvs = Rows<2>(*uvs);
  }
  const Status status = ReadInfluences(source, vertex_count, out);
  if (!status.ok()) return status;
  return ReadTriangles(source, vertex_count, out);
}

Result<GltfPrimitive> ReadPrimitive(const PrimitiveSource& source) {
  if (source.primitive.mode != TINYGLTF_MODE_TRIANGLES) {
    return MakeError(source.file, source.place,
                     "mode " + std::to_string(source.primitive.mode) + " (" +
                         ModeName(source.primitive.mode) +
                         ") is not supported, only 4 (TRIANGLES)");
  }
  const Status sets = CheckInfluenceSets(source);
  if (!sets.ok()) return sets.error();
  GltfPrimitive primitive;
  primitive.material = source.primitive.material;  // checked by CheckGltfPrimitiveMaterials
  const Status data = ReadVertexData(source, &primitive);
  if (!data.ok()) return data.error();
  return primitive;
}

}  // namespace

Result<std::vector<GltfMesh>> ReadGltfMeshes(const tinygltf::Model& model, std::string_view file) {
  std::vector<GltfMesh> meshes;
  meshes.reserve(model.meshes.size());
  for (size_t m = 0; m < model.meshes.size(); ++m) {
    const tinygltf::Mesh& source = model.meshes[m];
    GltfMesh mesh;
    mesh.name = source.name;
    for (size_t p = 0; p < source.primitives.size(); ++p) {
      const PrimitiveSource primitive{
          model, source.primitives[p],
          GltfPlace("meshes", m, source.name) + ".primitives[" + std::to_string(p) + "]", file};
      Result<GltfPrimitive> read = ReadPrimitive(primitive);
      if (!read.ok()) return read.error();
      mesh.primitives.push_back(std::move(read).value());
    }
    meshes.push_back(std::move(mesh));
  }
  return meshes;
}

}  // namespace marionette::io
