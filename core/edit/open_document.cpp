#include "core/edit/open_document.h"

#include <cmath>
#include <filesystem>

#include "core/edit/open_rig_file.h"
#include "core/gltf/rig_gltf_scene.h"
#include "core/io/gltf_writer.h"
#include "core/io/keyframe_file.h"

namespace marionette::edit {

std::unique_ptr<Document> DocumentFromRigFile(io::RigFile file, std::vector<Vec3> pose_override) {
  DocumentState state;
  state.pose_override = std::move(pose_override);
  state.clip = std::move(file.clip);
  const double end = state.clip.EndTime();
  state.range.fps = 24.0;
  state.range.start_frame = 0;
  state.range.end_frame =
      state.clip.KeyCount() > 0 ? static_cast<int>(std::ceil(end * state.range.fps - 1e-9)) : 48;
  if (file.range) state.range = *file.range;
  state.handles = std::move(file.ik_handles);
  return std::make_unique<Document>(std::move(file.rig), std::move(state), file.path,
                                    file.rig_path);
}

Status SaveDocument(const Document& document, const std::string& path) {
  io::KeyframeDocument keys;
  const std::filesystem::path folder = std::filesystem::absolute(path).parent_path();
  keys.rig_path =
      std::filesystem::absolute(document.rig_path()).lexically_relative(folder).generic_string();
  keys.range = document.state().range;
  keys.clip = document.state().clip;
  keys.handles = document.state().handles;
  return io::SaveKeyframeFile(path, keys, document.rig().skeleton);
}

Status ExportDocument(const Document& document, const std::string& path) {
  const DocumentState& state = document.state();
  return io::WriteGltf(gltf::RigGltfScene(document.rig(), state.clip, state.range), path);
}

Result<OpenedDocument> OpenDocument(const std::string& path) {
  Result<io::RigFile> file = OpenRigFile(path, {.automatic_weights = true});
  if (!file.ok()) return file.error();
  OpenedDocument opened;
  opened.warnings = std::move(file->warnings);
  opened.document = DocumentFromRigFile(std::move(file).value());
  return opened;
}

}  // namespace marionette::edit
