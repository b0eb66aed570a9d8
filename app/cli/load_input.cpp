#include "app/cli/load_input.h"

#include <filesystem>
#include <utility>

#include "core/base/error_location.h"
#include "core/edit/read_rig_file.h"
#include "core/io/eval_json_writer.h"
#include "core/io/file_kind.h"
#include "core/io/keyframe_file.h"
#include "core/skinning/ensure_skin_weights.h"

namespace marionette::cli {
namespace {

// A rig file (not a keyframe file): a seed rig `.json`, BVH motion capture or glTF.
Result<LoadedInput> LoadRig(const std::string& path) {
  std::error_code ec;
  if (!std::filesystem::exists(path, ec)) return MakeError(BaseName(path), "", "file not found");
  const std::string extension = std::filesystem::path(path).extension().string();
  const bool bvh = io::IsBvhPath(path), gltf = io::IsGltfPath(path);
  if (extension != ".json" && !bvh && !gltf) {
    return MakeError(BaseName(path), "",
                     "unsupported file type \"" + extension +
                         "\" (expected a seed rig .json, a BVH .bvh, glTF .gltf/.glb or a "
                         "keyframe file .keys.json)");
  }
  Result<io::SeedRig> seed = edit::ReadRigFile(path);
  if (!seed.ok()) return seed.error();
  LoadedInput input;
  input.path = path;
  input.kind = bvh ? "BVH motion" : gltf ? "glTF rig" : "seed rig";
  input.range = seed->range;
  input.rig = std::move(seed->rig);
  input.clip = std::move(seed->clip);
  for (int bone : seed->ik_handle_bones) input.ik_handles.push_back({bone, false});
  input.warnings = std::move(seed->warnings);
  skinning::EnsureSkinWeights(&input.rig, &input.warnings);
  return input;
}

}  // namespace

Result<LoadedInput> LoadInput(const std::string& path) {
  std::error_code ec;
  if (!std::filesystem::exists(path, ec)) return MakeError(BaseName(path), "", "file not found");
  if (io::IsKeyframeFile(path)) return LoadKeyframeInput(path);
  return LoadRig(path);
}

Result<LoadedInput> LoadKeyframeInput(const std::string& path) {
  std::error_code ec;
  if (!std::filesystem::exists(path, ec)) return MakeError(BaseName(path), "", "file not found");
  const Result<std::string> rig_path = io::ReadKeyframeRigPath(path);
  if (!rig_path.ok()) return rig_path.error();
  if (io::IsKeyframeFile(*rig_path)) {
    return MakeError(BaseName(path), "rig.path",
                     io::JsonString(BaseName(*rig_path)) + " is a keyframe file, not a rig");
  }
  Result<LoadedInput> input = LoadRig(*rig_path);
  if (!input.ok()) return input.error();
  const Status keys = ApplyKeyframeFile(path, &*input);
  if (!keys.ok()) return keys.error();
  input->path = path;
  input->kind = "keyframe file";
  return input;
}

Status ApplyKeyframeFile(const std::string& path, LoadedInput* input) {
  Result<io::KeyframeLoad> load = io::ReadKeyframeFile(path, input->rig.skeleton);
  if (!load.ok()) return load.error();
  input->clip = std::move(load->document.clip);
  input->ik_handles = std::move(load->document.handles);
  for (std::string& warning : load->warnings) input->warnings.push_back(std::move(warning));
  return Status::Ok();
}

}  // namespace marionette::cli
