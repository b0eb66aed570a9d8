#include "core/io/seed_rig_writer.h"

#include <cassert>
#include <filesystem>

#include "core/io/dmat_writer.h"
#include "core/io/json_writer.h"
#include "core/io/ply_writer.h"
#include "core/io/write_file_atomic.h"

namespace marionette::io {
namespace {

namespace fs = std::filesystem;

// rest_T as 4 row-major rows; the last row of a rigid transform is always 0 0 0 1.
void WriteRestT(const Affine& rest_T, JsonWriter* json) {
  json->BeginArray();
  for (int r = 0; r < 3; ++r) {
    json->BeginArray();
    for (int c = 0; c < 4; ++c) json->Number(rest_T.matrix()(r, c));
    json->EndArray();
  }
  json->BeginArray().Int(0).Int(0).Int(0).Int(1).EndArray().EndArray();
}

void WriteBone(const rig::Bone& bone, JsonWriter* json) {
  json->NewLine(2).BeginObject().Key("name").String(bone.name).Key("parent_id").Int(bone.parent);
  json->Key("weight_id").Int(bone.weight_column).Key("length").Number(bone.length);
  json->NewLine(3).Key("rest_T");
  WriteRestT(bone.rest_T, json);
  json->NewLine(3).Key("xzx_min").Vec3(bone.xzx_min).Key("xzx_max").Vec3(bone.xzx_max);
  if (bone.stiffness != Vec3::Zero()) json->Key("stiffness").Vec3(bone.stiffness);
  if (bone.preferred_xzx) json->Key("preferred_xzx").Vec3(*bone.preferred_xzx);
  json->EndObject();
}

void WriteBones(const rig::Skeleton& skeleton, JsonWriter* json) {
  json->NewLine(1).Key("bones").BeginArray();
  for (const rig::Bone& bone : skeleton.bones()) WriteBone(bone, json);
  json->NewLine(1).EndArray();
}

void WriteIkConstraints([[maybe_unused]] const rig::Skeleton& skeleton,
                        const std::vector<int>& ik_handle_bones, JsonWriter* json) {
  json->NewLine(1).Key("ik_constraints").BeginArray();
  for (const int bone : ik_handle_bones) {
    assert(bone >= 0 && bone < skeleton.size());
    json->Int(bone);
  }
  json->EndArray();
}

// "<section>": {"file": <file>}, or nothing for an empty file name.
void WriteFileSection(const std::string& section, const std::string& file, JsonWriter* json) {
  if (file.empty()) return;
  json->NewLine(1).Key(section).BeginObject().Key("file").String(file).EndObject();
}

}  // namespace

std::string SeedRigJsonText(const rig::Skeleton& skeleton, const std::string& model_file,
                            const std::string& weights_file,
                            const std::vector<int>& ik_handle_bones) {
  JsonWriter json;
  json.BeginObject();
  WriteFileSection("model", model_file, &json);
  WriteFileSection("weights", weights_file, &json);
  WriteBones(skeleton, &json);
  if (!ik_handle_bones.empty()) WriteIkConstraints(skeleton, ik_handle_bones, &json);
  json.NewLine(0).EndObject();
  return json.Finish();
}

Status WriteSeedRig(const rig::Rig& rig, const std::vector<int>& ik_handle_bones,
                    const std::string& json_path) {
  const fs::path folder = fs::path(json_path).parent_path();
  const std::string stem = fs::path(json_path).stem().string();
  const std::string model_file = rig.has_mesh() ? stem + ".ply" : "";
  const std::string weights_file = rig.has_weights() ? stem + ".dmat" : "";
  if (!model_file.empty()) {
    const Status status = WritePly(rig.mesh, (folder / model_file).string());
    if (!status.ok()) return status;
  }
  if (!weights_file.empty()) {
    const Status status =
        WriteDmat(rig.weights.ToDense(rig.skeleton), (folder / weights_file).string());
    if (!status.ok()) return status;
  }
  return WriteFileAtomic(json_path,
                         SeedRigJsonText(rig.skeleton, model_file, weights_file, ik_handle_bones));
}

}  // namespace marionette::io
