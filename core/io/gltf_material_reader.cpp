#include "core/io/gltf_material_reader.h"

#include <cmath>
#include <filesystem>
#include <string>

#include "core/base/error_location.h"
#include "core/io/gltf_place.h"

namespace marionette::io {
namespace {

// The source image of texture `texture` (−1 when the texture has none, as with textures whose
// image only an extension names).
Result<int> TextureImage(const tinygltf::Model& model, int texture, const std::string& place,
                         std::string_view file) {
  if (!GltfIndexValid(texture, model.textures.size())) {
    return MakeError(file, place, GltfIndexProblem("texture", texture, model.textures.size()));
  }
  const int source = model.textures[static_cast<size_t>(texture)].source;
  if (source != -1 && !GltfIndexValid(source, model.images.size())) {
    return MakeError(file, GltfPlace("textures", static_cast<size_t>(texture)),
                     GltfIndexProblem("image", source, model.images.size()));
  }
  return source;
}

Result<GltfMaterial> ReadMaterial(const tinygltf::Model& model, size_t m, std::string_view file) {
  const tinygltf::Material& source = model.materials[m];
  const std::string place = GltfPlace("materials", m, source.name) + ".pbrMetallicRoughness";
  GltfMaterial material;
  material.name = source.name;
  const std::vector<double>& factor = source.pbrMetallicRoughness.baseColorFactor;
  if (factor.size() != 4) {
    return MakeError(file, place + ".baseColorFactor",
                     std::to_string(factor.size()) + " numbers, expected 4");
  }
  for (int c = 0; c < 4; ++c) {
    if (!std::isfinite(factor[static_cast<size_t>(c)])) {
      return MakeError(file, place + ".baseColorFactor", "not a finite number");
    }
    material.base_color[c] = factor[static_cast<size_t>(c)];
  }
  const tinygltf::TextureInfo& texture = source.pbrMetallicRoughness.baseColorTexture;
  if (texture.index == -1) return material;
  const Result<int> image = TextureImage(model, texture.index, place + ".baseColorTexture", file);
  if (!image.ok()) return image.error();
  material.base_color_image = *image;
  material.texcoord = texture.texCoord;
  return material;
}

}  // namespace

Result<std::vector<GltfMaterial>> ReadGltfMaterials(const tinygltf::Model& model,
                                                    std::string_view file) {
  std::vector<GltfMaterial> materials;
  for (size_t m = 0; m < model.materials.size(); ++m) {
    Result<GltfMaterial> material = ReadMaterial(model, m, file);
    if (!material.ok()) return material.error();
    materials.push_back(std::move(material).value());
  }
  return materials;
}

std::vector<GltfImage> ReadGltfImages(const tinygltf::Model& model) {
  std::vector<GltfImage> images;
  for (const tinygltf::Image& source : model.images) {
    GltfImage image;
    const bool data_uri = source.uri.starts_with("data:");
    image.uri = data_uri ? "" : source.uri;
    image.name =
        !source.name.empty() ? source.name : std::filesystem::path(image.uri).filename().string();
    image.mime_type = source.mimeType;
    if (image.mime_type.empty() && data_uri) {
      const size_t end = source.uri.find_first_of(";,");
      if (end != std::string::npos) image.mime_type = source.uri.substr(5, end - 5);
    }
    image.bytes = source.image;  // the encoded bytes (the loader does not decode)
    if (image.bytes.empty()) {
      image.problem = image.uri.empty() ? "no image data" : "cannot read " + image.uri;
    }
    images.push_back(std::move(image));
  }
  return images;
}

Status CheckGltfPrimitiveMaterials(const tinygltf::Model& model, std::string_view file) {
  for (size_t m = 0; m < model.meshes.size(); ++m) {
    const tinygltf::Mesh& mesh = model.meshes[m];
    for (size_t p = 0; p < mesh.primitives.size(); ++p) {
      const int material = mesh.primitives[p].material;
      if (material != -1 && !GltfIndexValid(material, model.materials.size())) {
        return MakeError(
            file, GltfPlace("meshes", m, mesh.name) + ".primitives[" + std::to_string(p) + "]",
            GltfIndexProblem("material", material, model.materials.size()));
      }
    }
  }
  return Status::Ok();
}

}  // namespace marionette::io
