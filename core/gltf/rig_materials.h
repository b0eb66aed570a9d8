// The materials of a glTF-shaped scene (a glTF file, or an FBX file's scene) as a rig's: base
// colours, and the images they sample decoded (image::DecodeImage).
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "core/io/gltf_scene.h"
#include "core/rig/material.h"

namespace marionette::gltf {

struct RigMaterials {
  std::vector<rig::Material> materials;  // one per GltfScene::materials, in order
  std::vector<std::shared_ptr<const rig::Texture>> textures;  // the images they use
};

// `scene`'s materials and the images their base colours sample, each image decoded once. An
// image that cannot be read or decoded, or a texture on texture coordinates other than
// TEXCOORD_0, adds a warning to *warnings (naming the image or material, without the file) and
// its material is drawn without it (an undecodable image keeps its bytes, for export).
RigMaterials ReadRigMaterials(const io::GltfScene& scene, std::vector<std::string>* warnings);

}  // namespace marionette::gltf
