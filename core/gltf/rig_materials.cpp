#include "core/gltf/rig_materials.h"

#include "core/image/decode_image.h"
#include "core/io/gltf_place.h"

namespace marionette::gltf {
namespace {

// Image `i` of the scene as a texture; a warning when it has no usable pixels.
std::shared_ptr<const rig::Texture> TextureOf(const io::GltfScene& scene, int i,
                                              std::vector<std::string>* warnings) {
  const io::GltfImage& source = scene.images[static_cast<size_t>(i)];
  auto texture = std::make_shared<rig::Texture>();
  texture->name = source.name;
  texture->mime_type = image::GltfImageType(source.bytes);  // FBX files name none
  texture->encoded = source.bytes;
  const std::string place = io::GltfPlace("images", static_cast<size_t>(i), source.name);
  if (!source.problem.empty()) {
    warnings->push_back(place + ": " + source.problem + "; the mesh is drawn without it");
    return texture;
  }
  Result<image::RgbaImage> decoded = image::DecodeImage(source.bytes, place);
  if (decoded.ok()) {
    texture->image = std::move(decoded).value();
  } else {
    warnings->push_back(decoded.error().message + "; the mesh is drawn without it");
  }
  return texture;
}

}  // namespace

RigMaterials ReadRigMaterials(const io::GltfScene& scene, std::vector<std::string>* warnings) {
  RigMaterials out;
  std::vector<int> texture_of_image(scene.images.size(), -1);
  for (size_t m = 0; m < scene.materials.size(); ++m) {
    const io::GltfMaterial& source = scene.materials[m];
    rig::Material material;
    material.name = source.name;
    material.base_color = source.base_color;
    const int image = source.base_color_image;
    if (image >= 0 && source.texcoord != 0) {
      warnings->push_back(
          io::GltfPlace("materials", m, source.name) + ": the base colour texture uses TEXCOORD_" +
          std::to_string(source.texcoord) + ", which is not read; the mesh is drawn without it");
    } else if (image >= 0 && static_cast<size_t>(image) < scene.images.size()) {
      int& texture = texture_of_image[static_cast<size_t>(image)];
      if (texture < 0) {
        texture = static_cast<int>(out.textures.size());
        out.textures.push_back(TextureOf(scene, image, warnings));
      }
      material.texture = texture;
    }
    out.materials.push_back(std::move(material));
  }
  return out;
}

}  // namespace marionette::gltf
