#include "core/edit/open_document.h"

#include <cmath>
#include <filesystem>

#include "core/edit/read_rig_file.h"
#include "core/gltf/rig_gltf_scene.h"
#include "core/io/gltf_writer.h"
#include "core/io/keyframe_file.h"
#include "core/skinning/ensure_skin_weights.h"

namespace marionette::edit {

std::unique_ptr<Document> DocumentFromSeedRig(io::SeedRig seed, const std::string& path) {
  DocumentState state;
  state.clip = std::move(seed.clip);
  const double end = state.clip.EndTime();
  state.range.fps = 24.0;
  state.range.start_frame = 0;
  state.range.end_frame =
      state.clip.KeyCount() > 0 ? static_cast<int>(std::ceil(end * state.range.fps - 1e-9)) : 48;
  if (seed.range) state.range = *seed.range;
  for (int bone : seed.ik_handle_bones) state.handles.push_back({bone, false});
  return std::make_unique<Document>(std::move(seed.rig), std::move(state), path);
}

namespace {

Result<OpenedDocument> OpenKeyframeFile(const std::string& path) {
  Result<std::string> rig_path = io::ReadKeyframeRigPath(path);
  if (!rig_path.ok()) return rig_path.error();
  Result<io::SeedRig> seed = ReadRigFile(*rig_path);
  if (!seed.ok()) return seed.error();
  Result<io::KeyframeLoad> keys = io::ReadKeyframeFile(path, seed->rig.skeleton);
  if (!keys.ok()) return keys.error();
  DocumentState state;
  state.clip = std::move(keys->document.clip);
  state.range = keys->document.range;
  state.handles = std::move(keys->document.handles);
  OpenedDocument opened;
  opened.warnings = seed->warnings;
  skinning::EnsureSkinWeights(&seed->rig, &opened.warnings);
  opened.warnings.insert(opened.warnings.end(), keys->warnings.begin(), keys->warnings.end());
  opened.document =
      std::make_unique<Document>(std::move(seed->rig), std::move(state), path, *rig_path);
  return opened;
}

}  // namespace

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
  if (io::IsKeyframeFile(path)) return OpenKeyframeFile(path);
  Result<io::SeedRig> seed = ReadRigFile(path);
  if (!seed.ok()) return seed.error();
  OpenedDocument opened;
  opened.warnings = seed->warnings;
  skinning::EnsureSkinWeights(&seed->rig, &opened.warnings);
  opened.document = DocumentFromSeedRig(std::move(seed).value(), path);
  return opened;
}

}  // namespace marionette::edit
