#include "core/edit/open_rig_file.h"

#include <filesystem>
#include <optional>
#include <utility>

#include "core/base/error_location.h"
#include "core/gltf/fbx_rig.h"
#include "core/gltf/gltf_rig.h"
#include "core/io/bvh_rig.h"
#include "core/io/fbx_scene.h"
#include "core/io/file_kind.h"
#include "core/io/json_writer.h"
#include "core/io/keyframe_file.h"
#include "core/io/seed_rig_reader.h"
#include "core/skinning/ensure_skin_weights.h"

namespace marionette::edit {
namespace {

namespace fs = std::filesystem;

// The error for a path that names no file Marionette opens; nothing when it does.
std::optional<Error> CheckFile(const std::string& path) {
  std::error_code ec;
  if (!fs::exists(path, ec)) return MakeError(BaseName(path), "", "file not found");
  const std::string extension = fs::path(path).extension().string();
  if (extension == ".json" || io::IsBvhPath(path) || io::IsGltfPath(path) || io::IsFbxPath(path)) {
    return std::nullopt;
  }
  return MakeError(BaseName(path), "",
                   "unsupported file type \"" + extension +
                       "\" (expected a seed rig .json, a BVH .bvh, glTF .gltf/.glb, FBX .fbx or a "
                       "keyframe file .keys.json)");
}

// A file of one skin and one clip: the choice must name them ("", "0" or the name); its clip
// becomes the one entry of file->clips.
Status ChooseTheOnlyOnes(const io::RigFileChoice& choice, io::RigFile* file) {
  const std::string name(BaseName(file->path));
  Result<int> clip = io::ChooseByIndexOrName("clip", choice.clip, {file->clip.name}, name);
  if (!clip.ok()) return clip.error();
  Result<int> skin = io::ChooseByIndexOrName("skin", choice.skin, {file->rig.name}, name);
  if (!skin.ok()) return skin.error();
  file->clips = {file->clip};
  file->clip_index = 0;
  file->skin_name = file->rig.name;
  return Status::Ok();
}

// A rig file (not a keyframe file); `seed_json` is a seed rig's JSON when it has been parsed.
// Automatic weights come right after the rig, so their note precedes the keys' warnings.
Result<io::RigFile> ReadRig(const std::string& path, const io::JsonDocument* seed_json,
                            const OpenRigFileOptions& options) {
  const io::RigFileKind kind = io::IsBvhPath(path)    ? io::RigFileKind::kBvhMotion
                               : io::IsGltfPath(path) ? io::RigFileKind::kGltf
                               : io::IsFbxPath(path)  ? io::RigFileKind::kFbx
                                                      : io::RigFileKind::kSeedRig;
  Result<io::RigFile> file =
      kind == io::RigFileKind::kBvhMotion ? io::ReadBvhRig(path)
      : kind == io::RigFileKind::kGltf    ? gltf::ReadGltfRig(path, options.choice)
      : kind == io::RigFileKind::kFbx     ? gltf::ReadFbxRig(path, options.choice)
      : seed_json                         ? io::ReadSeedRig(*seed_json, path)
                                          : io::ReadSeedRig(path);
  if (!file.ok()) return file.error();
  file->path = file->rig_path = path;
  file->kind = kind;
  if (kind != io::RigFileKind::kGltf && kind != io::RigFileKind::kFbx) {
    const Status chosen = ChooseTheOnlyOnes(options.choice, &*file);
    if (!chosen.ok()) return chosen.error();
  }
  if (options.automatic_weights) skinning::EnsureSkinWeights(&file->rig, &file->warnings);
  return file;
}

// The keys of `keys` on `file`'s rig: the clip, handles and range replaced, warnings appended.
// Nothing is touched until the keys have matched, so on error *file is as it was.
Status ApplyKeys(const io::KeyframeJson& keys, io::RigFile* file) {
  Result<io::KeyframeLoad> load = io::MatchKeyframeJson(keys, file->rig.skeleton);
  if (!load.ok()) return load.error();
  file->clip = std::move(load->document.clip);
  if (!file->clips.empty()) file->clips[static_cast<size_t>(file->clip_index)] = file->clip;
  for (auto& [index, clip] : load->document.other_clips) {
    if (index >= 0 && index < static_cast<int>(file->clips.size()) && index != file->clip_index) {
      file->clips[static_cast<size_t>(index)] = std::move(clip);
    }
  }
  file->ik_handles = std::move(load->document.handles);
  file->range = load->document.range;
  for (std::string& warning : load->warnings) file->warnings.push_back(std::move(warning));
  return Status::Ok();
}

Result<io::RigFile> OpenByKind(const std::string& path, const OpenRigFileOptions& options,
                               const std::string& keys_path);

// The keyframe file at `path` (its JSON parsed when `json` is set) on the rig it names.
Result<io::RigFile> OpenKeys(const std::string& path, std::optional<io::JsonDocument> json,
                             const OpenRigFileOptions& options) {
  Result<io::KeyframeJson> keys =
      json ? io::KeyframeJsonFrom(std::move(*json), path) : io::ReadKeyframeJson(path);
  if (!keys.ok()) return keys.error();
  // The rig opens with the skin and clip the keys were made on; a clip asked for is shown after.
  OpenRigFileOptions rig_options = options;
  for (const auto& [member, choice] :
       {std::pair{"clip", &rig_options.choice.clip}, std::pair{"skin", &rig_options.choice.skin}}) {
    Result<std::optional<io::KeyframeChoice>> recorded =
        io::ReadKeyframeChoice(keys->json.root(), member);
    if (!recorded.ok()) return recorded.error();
    if (*recorded) *choice = std::to_string((*recorded)->index);
  }
  Result<io::RigFile> file = OpenByKind(keys->rig_path, rig_options, path);
  if (!file.ok()) return file.error();
  file->rig_clips = file->clips;
  const Status applied = ApplyKeys(*keys, &*file);
  if (!applied.ok()) return applied.error();
  if (!options.choice.clip.empty()) {
    std::vector<std::string> names;
    for (const animation::Clip& clip : file->clips) names.push_back(clip.name);
    Result<int> shown = io::ChooseByIndexOrName("clip", options.choice.clip, names, BaseName(path));
    if (!shown.ok()) return shown.error();
    file->clip_index = *shown;
    file->clip = file->clips[static_cast<size_t>(*shown)];
  }
  file->path = path;
  file->kind = io::RigFileKind::kKeyframeFile;
  return file;
}

// `path` by its kind. `keys_path` is the keyframe file that names `path` as its rig ("" when
// `path` is opened by itself); such a rig must not be a keyframe file in turn. A ".json" is read
// and parsed once, whichever it turns out to be.
Result<io::RigFile> OpenByKind(const std::string& path, const OpenRigFileOptions& options,
                               const std::string& keys_path) {
  if (const std::optional<Error> error = CheckFile(path)) return *error;
  if (fs::path(path).extension() != ".json") return ReadRig(path, nullptr, options);
  std::optional<io::JsonDocument> json;
  if (!path.ends_with(".keys.json")) {
    Result<io::JsonDocument> read = io::JsonDocument::Read(path);
    if (!read.ok()) return read.error();
    if (!io::HasKeyframeFormat(*read)) return ReadRig(path, &*read, options);
    json = std::move(read).value();
  }
  if (!keys_path.empty()) {
    return MakeError(BaseName(keys_path), "rig.path",
                     io::JsonString(BaseName(path)) + " is a keyframe file, not a rig");
  }
  return OpenKeys(path, std::move(json), options);
}

}  // namespace

Result<io::RigFile> OpenRigFile(const std::string& path, const OpenRigFileOptions& options) {
  return OpenByKind(path, options, "");
}

Result<io::RigFile> OpenKeyframeFile(const std::string& path, const OpenRigFileOptions& options) {
  std::error_code ec;
  if (!fs::exists(path, ec)) return MakeError(BaseName(path), "", "file not found");
  return OpenKeys(path, std::nullopt, options);
}

Status ApplyKeyframeFile(const std::string& path, io::RigFile* file) {
  Result<io::KeyframeJson> keys = io::ReadKeyframeJson(path);
  if (!keys.ok()) return keys.error();
  return ApplyKeys(*keys, file);  // no copy of the rig: ApplyKeys changes nothing on error
}

}  // namespace marionette::edit
