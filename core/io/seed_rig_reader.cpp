#include "core/io/seed_rig_reader.h"

#include <algorithm>
#include <filesystem>
#include <optional>
#include <utility>

#include "core/base/error_location.h"
#include "core/base/format_number.h"
#include "core/io/dmat_reader.h"
#include "core/io/json_access.h"
#include "core/io/ply_reader.h"

namespace marionette::io {
namespace {

namespace fs = std::filesystem;

// Reads field `key` of `object` with `read` (a JsonValue member function) into *out.
template <typename T>
Status ReadField(const JsonValue& object, std::string_view key,
                 Result<T> (JsonValue::*read)() const, T* out) {
  Result<JsonValue> field = object.Get(key);
  if (!field.ok()) return field.error();
  Result<T> value = ((*field).*read)();
  if (!value.ok()) return value.error();
  *out = std::move(value).value();
  return Status::Ok();
}

Status ReadRestT(const JsonValue& bone_value, rig::Bone* bone) {
  Result<JsonValue> field = bone_value.Get("rest_T");
  if (!field.ok()) return field.error();
  Result<Eigen::MatrixXd> matrix = field->Matrix(4, 4);
  if (!matrix.ok()) return matrix.error();
  bone->rest_T.matrix() = *matrix;
  return Status::Ok();
}

// The optional "stiffness" (three numbers in [0, 1]) and "preferred_xzx" (degrees).
Status ReadIkTuning(const JsonValue& value, rig::Bone* bone) {
  if (value.Find("stiffness")) {
    const Status status = ReadField(value, "stiffness", &JsonValue::Vector3, &bone->stiffness);
    if (!status.ok()) return status;
    if ((bone->stiffness.array() < 0).any() || (bone->stiffness.array() > 1).any()) {
      return value.Get("stiffness")->ErrorAt("each stiffness must be in [0, 1]");
    }
  }
  if (value.Find("preferred_xzx")) {
    Vec3 preferred;
    const Status status = ReadField(value, "preferred_xzx", &JsonValue::Vector3, &preferred);
    if (!status.ok()) return status;
    bone->preferred_xzx = preferred;
  }
  return Status::Ok();
}

Result<rig::Bone> ReadBone(const JsonValue& value) {
  rig::Bone bone;
  Status status = ReadField(value, "parent_id", &JsonValue::Int, &bone.parent);
  if (status.ok()) status = ReadField(value, "weight_id", &JsonValue::Int, &bone.weight_column);
  if (status.ok()) status = ReadField(value, "length", &JsonValue::Number, &bone.length);
  if (status.ok()) status = ReadRestT(value, &bone);
  if (status.ok()) status = ReadField(value, "xzx_min", &JsonValue::Vector3, &bone.xzx_min);
  if (status.ok()) status = ReadField(value, "xzx_max", &JsonValue::Vector3, &bone.xzx_max);
  if (status.ok() && value.Find("name")) {
    status = ReadField(value, "name", &JsonValue::String, &bone.name);
  }
  if (status.ok()) status = ReadIkTuning(value, &bone);
  if (!status.ok()) return status.error();
  if (bone.weight_column < -1) {
    return value.Get("weight_id")->ErrorAt("must be -1 (no weights) or a column index");
  }
  return bone;
}

Result<rig::Skeleton> ReadSkeleton(const JsonValue& root, std::string_view file) {
  Result<JsonValue> bones_value = root.Get("bones");
  if (!bones_value.ok()) return bones_value.error();
  Result<std::vector<JsonValue>> elements = bones_value->Elements();
  if (!elements.ok()) return elements.error();
  std::vector<rig::Bone> bones;
  for (const JsonValue& element : *elements) {
    Result<rig::Bone> bone = ReadBone(element);
    if (!bone.ok()) return bone.error();
    bones.push_back(std::move(bone).value());
  }
  return rig::Skeleton::Create(std::move(bones), file);
}

// The path named by `section`.file (e.g. model.file), relative to `folder`; nullopt when the
// section is absent.
Result<std::optional<fs::path>> SectionFile(const JsonValue& root, std::string_view section,
                                            const fs::path& folder) {
  const std::optional<JsonValue> value = root.Find(section);
  if (!value) return std::optional<fs::path>();
  std::string name;
  const Status status = ReadField(*value, "file", &JsonValue::String, &name);
  if (!status.ok()) return status.error();
  if (name.empty()) return value->Get("file")->ErrorAt("empty file name");
  return std::optional<fs::path>(folder / name);
}

Status ReadModel(const JsonValue& root, const fs::path& folder, rig::Rig* rig) {
  const Result<std::optional<fs::path>> path = SectionFile(root, "model", folder);
  if (!path.ok()) return path.error();
  if (!path->has_value()) return Status::Ok();
  std::error_code ec;
  if (!fs::is_regular_file(**path, ec)) {
    return root.Get("model")->Get("file")->ErrorAt("mesh file '" + (*path)->filename().string() +
                                                   "' not found");
  }
  Result<rig::Mesh> mesh = ReadPly((*path)->string());
  if (!mesh.ok()) return mesh.error();
  rig->mesh = std::move(mesh).value();
  return Status::Ok();
}

Status ReadWeights(const JsonValue& root, const fs::path& folder, RigFile* seed) {
  const Result<std::optional<fs::path>> path = SectionFile(root, "weights", folder);
  if (!path.ok()) return path.error();
  if (!path->has_value()) return Status::Ok();
  const std::string dmat_file = (*path)->filename().string();
  std::error_code ec;
  if (!fs::exists(**path, ec)) {
    seed->warnings.push_back(
        root.Get("weights")
            ->Get("file")
            ->ErrorAt("weight file '" + dmat_file + "' not found; the rig has no skin weights")
            .message);
    return Status::Ok();
  }
  if (!fs::is_regular_file(**path, ec)) {  // a device such as /dev/zero would never end
    return root.Get("weights")->Get("file")->ErrorAt("weight file '" + dmat_file +
                                                     "' is not a regular file");
  }
  Result<Eigen::MatrixXd> dense = ReadDmat((*path)->string());
  if (!dense.ok()) return dense.error();
  if (dense->rows() != seed->rig.mesh.vertex_count()) {
    return MakeError(dmat_file, "",
                     std::to_string(dense->rows()) + " rows but the mesh has " +
                         std::to_string(seed->rig.mesh.vertex_count()) +
                         " vertices (one row per vertex needed)");
  }
  Result<rig::SkinWeights> weights =
      rig::SkinWeights::FromDense(*dense, seed->rig.skeleton, dmat_file, &seed->warnings);
  if (!weights.ok()) return weights.error();
  seed->rig.weights = std::move(weights).value();
  return Status::Ok();
}

Result<animation::Key> ReadKey(const JsonValue& value, const animation::Key* previous) {
  animation::Key key;
  Status status = ReadField(value, "t", &JsonValue::Number, &key.time);
  if (status.ok()) status = ReadField(value, "xzx", &JsonValue::Vector3, &key.xzx);
  if (!status.ok()) return status.error();
  if (previous && !(key.time > previous->time)) {
    return value.Get("t")->ErrorAt("key times must be strictly increasing (" +
                                   FormatNumber(key.time) + " after " +
                                   FormatNumber(previous->time) + ")");
  }
  return key;
}

// A skeleton index from a file bone index `value`; errors name its path.
Result<int> ReadBoneIndex(const JsonValue& value, const rig::Skeleton& skeleton) {
  Result<int> index = value.Int();
  if (!index.ok()) return index.error();
  if (*index < 0 || *index >= skeleton.size()) {
    return value.ErrorAt("bone " + std::to_string(*index) + " out of range [0, " +
                         std::to_string(skeleton.size()) + ")");
  }
  return skeleton.FromSourceIndex(*index);
}

Result<animation::Track> ReadTrack(const JsonValue& value, const rig::Skeleton& skeleton) {
  animation::Track track;
  Result<JsonValue> bone_id = value.Get("bone_id");
  if (!bone_id.ok()) return bone_id.error();
  Result<int> bone = ReadBoneIndex(*bone_id, skeleton);
  if (!bone.ok()) return bone.error();
  track.bone = *bone;
  Result<JsonValue> keys_value = value.Get("keys");
  if (!keys_value.ok()) return keys_value.error();
  Result<std::vector<JsonValue>> keys = keys_value->Elements();
  if (!keys.ok()) return keys.error();
  for (const JsonValue& key_value : *keys) {
    Result<animation::Key> key =
        ReadKey(key_value, track.keys.empty() ? nullptr : &track.keys.back());
    if (!key.ok()) return key.error();
    track.keys.push_back(*key);
  }
  return track;
}

Result<animation::Clip> ReadClip(const JsonValue& root, const rig::Skeleton& skeleton) {
  animation::Clip clip;
  const std::optional<JsonValue> fk_animation = root.Find("fk_animation");
  if (!fk_animation) return clip;
  Result<std::vector<JsonValue>> entries = fk_animation->Elements();
  if (!entries.ok()) return entries.error();
  for (const JsonValue& entry : *entries) {
    Result<animation::Track> track = ReadTrack(entry, skeleton);
    if (!track.ok()) return track.error();
    if (clip.FindTrack(track->bone)) {
      return entry.Get("bone_id")->ErrorAt("bone listed twice in fk_animation");
    }
    clip.tracks.push_back(std::move(track).value());
  }
  return clip;
}

Result<std::vector<int>> ReadIkHandles(const JsonValue& root, const rig::Skeleton& skeleton) {
  std::vector<int> handles;
  const std::optional<JsonValue> constraints = root.Find("ik_constraints");
  if (!constraints) return handles;
  std::vector<JsonValue> values = {*constraints};
  if (constraints->IsArray()) values = *constraints->Elements();
  for (const JsonValue& value : values) {
    Result<int> bone = ReadBoneIndex(value, skeleton);
    if (!bone.ok()) return bone.error();
    if (std::find(handles.begin(), handles.end(), *bone) != handles.end()) {
      return value.ErrorAt("bone listed twice in ik_constraints");
    }
    handles.push_back(*bone);
  }
  return handles;
}

Status ReadRigParts(const JsonValue& root, std::string_view file, const fs::path& folder,
                    RigFile* seed) {
  Result<rig::Skeleton> skeleton = ReadSkeleton(root, file);
  if (!skeleton.ok()) return skeleton.error();
  seed->rig.skeleton = std::move(skeleton).value();
  Status status = ReadModel(root, folder, &seed->rig);
  if (status.ok()) status = ReadWeights(root, folder, seed);
  if (!status.ok()) return status;
  Result<animation::Clip> clip = ReadClip(root, seed->rig.skeleton);
  if (!clip.ok()) return clip.error();
  seed->clip = std::move(clip).value();
  Result<std::vector<int>> handles = ReadIkHandles(root, seed->rig.skeleton);
  if (!handles.ok()) return handles.error();
  for (const int bone : *handles) seed->ik_handles.push_back({bone, false});
  return Status::Ok();
}

}  // namespace

Result<RigFile> ReadSeedRig(const std::string& json_path) {
  const Result<JsonDocument> document = JsonDocument::Read(json_path);
  if (!document.ok()) return document.error();
  return ReadSeedRig(*document, json_path);
}

Result<RigFile> ReadSeedRig(const JsonDocument& document, const std::string& json_path) {
  const JsonValue root = document.root();
  if (!root.IsObject()) {
    return root.ErrorAt("expected an object with \"bones\" (got " + std::string(root.TypeName()) +
                        ")");
  }
  RigFile seed;
  const Status status =
      ReadRigParts(root, document.file(), fs::path(json_path).parent_path(), &seed);
  if (!status.ok()) return status.error();
  seed.rig.name = fs::path(json_path).stem().string();
  seed.clip.name = seed.rig.name;
  return seed;
}

}  // namespace marionette::io
