// Reads the materials' base colours and the images of a glTF model (glTF 2.0 §3.9, §3.8). Part
// of the glTF reader (gltf_reader.h); tinygltf stays inside core/io.
#pragma once

#include <tiny_gltf.h>

#include <string_view>
#include <vector>

#include "core/base/result.h"
#include "core/io/gltf_scene.h"

namespace marionette::io {

// Every material of `model`, in file order: pbrMetallicRoughness's baseColorFactor (4 finite
// numbers) and baseColorTexture (its texture's source image and texCoord). Errors name `file`
// and the place (`materials[0] ("fox_material").pbrMetallicRoughness.baseColorTexture`): a
// texture or image index out of range, a factor that is not 4 finite numbers.
Result<std::vector<GltfMaterial>> ReadGltfMaterials(const tinygltf::Model& model,
                                                    std::string_view file);

// Every image of `model`, in file order, with the bytes the loader kept (gltf_model_loader.h:
// encoded, not decoded). An external image that could not be read has no bytes and a problem;
// nothing here is an error: a missing texture is drawn plain.
std::vector<GltfImage> ReadGltfImages(const tinygltf::Model& model);

// For every primitive: its material index is below the material count. Errors name `file` and
// the primitive.
Status CheckGltfPrimitiveMaterials(const tinygltf::Model& model, std::string_view file);

}  // namespace marionette::io
