#include "core/io/gltf_skin_reader.h"

#include <set>
#include <string>

#include "core/base/error_location.h"
#include "core/io/gltf_accessor_reader.h"
#include "core/io/gltf_place.h"

namespace marionette::io {
namespace {

Status ReadJoints(const tinygltf::Model& model, const tinygltf::Skin& source,
                  const std::string& place, std::string_view file, GltfSkin* skin) {
  if (source.joints.empty()) return MakeError(file, place, "no joints");
  std::set<int> seen;
  for (size_t k = 0; k < source.joints.size(); ++k) {
    const int joint = source.joints[k];
    const std::string at = place + ".joints[" + std::to_string(k) + "]";
    if (!GltfIndexValid(joint, model.nodes.size())) {
      return MakeError(file, at, GltfIndexProblem("node", joint, model.nodes.size()));
    }
    if (!seen.insert(joint).second) {
      return MakeError(file, at,
                       GltfPlace("nodes", static_cast<size_t>(joint)) + " is listed twice");
    }
  }
  skin->joints = source.joints;
  return Status::Ok();
}

Status ReadInverseBindMatrices(const tinygltf::Model& model, const tinygltf::Skin& source,
                               const std::string& place, std::string_view file, GltfSkin* skin) {
  const size_t joints = source.joints.size();
  if (source.inverseBindMatrices == -1) {
    skin->inverse_bind_matrices.assign(joints, Eigen::Matrix4d::Identity());
    return Status::Ok();
  }
  const GltfAccessorUse use{place + ".inverseBindMatrices", TINYGLTF_TYPE_MAT4,
                            GltfStorage::kFloat};
  const Result<GltfAccessorValues> matrices =
      ReadGltfAccessor(model, source.inverseBindMatrices, use, file);
  if (!matrices.ok()) return matrices.error();
  const std::string at =
      use.place + ": " + GltfPlace("accessors", static_cast<size_t>(source.inverseBindMatrices));
  if (matrices->count != joints) {
    return MakeError(file, at,
                     "count " + std::to_string(matrices->count) + ", expected " +
                         std::to_string(joints) + " (one per joint)");
  }
  for (size_t k = 0; k < joints; ++k) {
    // Column-major, as glTF stores matrices (and as Eigen::Matrix4d is laid out).
    const Eigen::Matrix4d matrix =
        Eigen::Map<const Eigen::Matrix4d>(matrices->values.data() + 16 * k);
    if (matrix.row(3) != Eigen::RowVector4d(0, 0, 0, 1)) {
      return MakeError(
          file, at,
          "element " + std::to_string(k) + " is not affine (its last row is not 0 0 0 1)");
    }
    skin->inverse_bind_matrices.push_back(matrix);
  }
  return Status::Ok();
}

Result<GltfSkin> ReadSkin(const tinygltf::Model& model, size_t index, std::string_view file) {
  const tinygltf::Skin& source = model.skins[index];
  const std::string place = GltfPlace("skins", index, source.name);
  GltfSkin skin;
  skin.name = source.name;
  Status status = ReadJoints(model, source, place, file, &skin);
  if (!status.ok()) return status.error();
  if (source.skeleton != -1 && !GltfIndexValid(source.skeleton, model.nodes.size())) {
    return MakeError(file, place + ".skeleton",
                     GltfIndexProblem("node", source.skeleton, model.nodes.size()));
  }
  skin.skeleton = source.skeleton;
  status = ReadInverseBindMatrices(model, source, place, file, &skin);
  if (!status.ok()) return status.error();
  return skin;
}

// "" when every joint value of `primitive` is below `joint_count`, else the problem.
std::string CheckPrimitiveJoints(const GltfPrimitive& primitive, int joint_count,
                                 const std::string& primitive_place) {
  for (Eigen::Index v = 0; v < primitive.joints.rows(); ++v) {
    for (int slot = 0; slot < static_cast<int>(primitive.joints.cols()); ++slot) {
      const int joint = primitive.joints(v, slot);
      if (joint >= joint_count) {
        return "vertex " + std::to_string(v) + " of " + primitive_place + " uses joint " +
               std::to_string(joint) + " (JOINTS_" + std::to_string(slot / 4) + ")";
      }
    }
  }
  return {};
}

}  // namespace

Result<std::vector<GltfSkin>> ReadGltfSkins(const tinygltf::Model& model, std::string_view file) {
  std::vector<GltfSkin> skins;
  skins.reserve(model.skins.size());
  for (size_t i = 0; i < model.skins.size(); ++i) {
    Result<GltfSkin> skin = ReadSkin(model, i, file);
    if (!skin.ok()) return skin.error();
    skins.push_back(std::move(skin).value());
  }
  return skins;
}

Status CheckGltfSkinnedJoints(const GltfScene& scene, std::string_view file) {
  for (size_t n = 0; n < scene.nodes.size(); ++n) {
    const GltfNode& node = scene.nodes[n];
    if (node.mesh < 0 || node.skin < 0) continue;
    const GltfSkin& skin = scene.skins[static_cast<size_t>(node.skin)];
    const GltfMesh& mesh = scene.meshes[static_cast<size_t>(node.mesh)];
    const int joint_count = static_cast<int>(skin.joints.size());
    for (size_t p = 0; p < mesh.primitives.size(); ++p) {
      const std::string primitive_place = GltfPlace("meshes", static_cast<size_t>(node.mesh)) +
                                          ".primitives[" + std::to_string(p) + "]";
      const std::string problem =
          CheckPrimitiveJoints(mesh.primitives[p], joint_count, primitive_place);
      if (!problem.empty()) {
        return MakeError(file, GltfPlace("nodes", n, node.name),
                         GltfPlace("skins", static_cast<size_t>(node.skin)) + " has " +
                             std::to_string(joint_count) + " joints, but " + problem);
      }
    }
  }
  return Status::Ok();
}

}  // namespace marionette::io
