#include "core/io/gltf_reader.h"

#include <utility>

#include "core/base/error_location.h"
#include "core/io/gltf_animation_reader.h"
#include "core/io/gltf_material_reader.h"
#include "core/io/gltf_mesh_reader.h"
#include "core/io/gltf_model_loader.h"
#include "core/io/gltf_node_reader.h"
#include "core/io/gltf_skin_reader.h"

namespace marionette::io {
namespace {

// Moves the value of `result` into *out; false (with *error set) when it is an error.
template <typename T>
bool Take(Result<T> result, T* out, Error* error) {
  if (!result.ok()) {
    *error = result.error();
    return false;
  }
  *out = std::move(result).value();
  return true;
}

// The scene of the loaded `model`; errors name `file`.
Result<GltfScene> SceneFromModel(const tinygltf::Model& model, std::string_view file) {
  GltfScene scene;
  Error error;
  if (!Take(ReadGltfNodes(model, file), &scene.nodes, &error) ||
      !Take(ReadGltfMeshes(model, file), &scene.meshes, &error) ||
      !Take(ReadGltfSkins(model, file), &scene.skins, &error) ||
      !Take(ReadGltfMaterials(model, file), &scene.materials, &error)) {
    return error;
  }
  const Status materials = CheckGltfPrimitiveMaterials(model, file);
  if (!materials.ok()) return materials.error();
  scene.images = ReadGltfImages(model);
  const Status joints = CheckGltfSkinnedJoints(scene, file);
  if (!joints.ok()) return joints.error();
  if (!Take(ReadGltfAnimations(model, file), &scene.animations, &error) ||
      !Take(ReadGltfSceneRoots(model, scene.nodes, file), &scene.scene_roots, &error)) {
    return error;
  }
  return scene;
}

}  // namespace

Result<GltfScene> ReadGltf(const std::string& path) {
  const Result<tinygltf::Model> model = LoadGltfModel(path);
  if (!model.ok()) return model.error();
  return SceneFromModel(*model, BaseName(path));
}

Result<GltfScene> ParseGltf(std::string_view bytes, const std::string& path) {
  const Result<tinygltf::Model> model = LoadGltfModelFromBytes(bytes, path);
  if (!model.ok()) return model.error();
  return SceneFromModel(*model, BaseName(path));
}

}  // namespace marionette::io
