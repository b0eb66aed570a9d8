#include "core/edit/read_rig_file.h"

#include "core/gltf/gltf_rig.h"
#include "core/io/bvh_rig.h"
#include "core/io/file_kind.h"

namespace marionette::edit {

Result<io::SeedRig> ReadRigFile(const std::string& path) {
  if (io::IsBvhPath(path)) return io::ReadBvhRig(path);
  if (io::IsGltfPath(path)) return gltf::ReadGltfRig(path);
  return io::ReadSeedRig(path);
}

}  // namespace marionette::edit
