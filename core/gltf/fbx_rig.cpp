#include "core/gltf/fbx_rig.h"

#include <utility>
#include <vector>

#include "core/base/error_location.h"
#include "core/gltf/gltf_rig.h"
#include "core/io/fbx_scene.h"

namespace marionette::gltf {

Result<io::RigFile> ReadFbxRig(const std::string& path, const io::RigFileChoice& choice) {
  std::vector<std::string> warnings;
  Result<io::GltfScene> scene = io::ReadFbxScene(path, &warnings);
  if (!scene.ok()) return scene.error();
  Result<io::RigFile> rig = ChosenGltfRig(*scene, choice, BaseName(path));
  if (!rig.ok()) return rig.error();
  warnings.insert(warnings.end(), rig->warnings.begin(), rig->warnings.end());
  rig->warnings = std::move(warnings);
  return rig;
}

}  // namespace marionette::gltf
