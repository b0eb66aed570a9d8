#include "core/io/seed_rig_writer.h"

#include <cassert>
#include <filesystem>

#include "core/base/format_number.h"
#include "core/io/dmat_writer.h"
#include "core/io/eval_json_writer.h"
#include "core/io/ply_writer.h"
#include "core/io/write_file_atomic.h"

namespace marionette::io {
namespace {

namespace fs = std::filesystem;

// rest_T as 4 row-major rows; the last row of a rigid transform is always 0 0 0 1.
void AppendRestT(const Affine& rest_T, std::string* out) {
  out->push_back('[');
  for (int r = 0; r < 3; ++r) {
    out->push_back('[');
    for (int c = 0; c < 4; ++c) {
      if (c) out->append(", ");
      AppendNumber(rest_T.matrix()(r, c), out);
    }
    out->append("], ");
  }
  out->append("[0, 0, 0, 1]]");
}

void AppendBone(const rig::Bone& bone, std::string* out) {
  out->append("  {\"name\": " + JsonString(bone.name) +
              ", \"parent_id\": " + std::to_string(bone.parent) +
              ", \"weight_id\": " + std::to_string(bone.weight_column) + ", \"length\": ");
  AppendNumber(bone.length, out);
  out->append(",\n   \"rest_T\": ");
  AppendRestT(bone.rest_T, out);
  out->append(",\n   \"xzx_min\": ");
  AppendJsonVec3(bone.xzx_min, out);
  out->append(", \"xzx_max\": ");
  AppendJsonVec3(bone.xzx_max, out);
  if (bone.stiffness != Vec3::Zero()) {
    out->append(", \"stiffness\": ");
    AppendJsonVec3(bone.stiffness, out);
  }
  if (bone.preferred_xzx) {
    out->append(", \"preferred_xzx\": ");
    AppendJsonVec3(*bone.preferred_xzx, out);
  }
  out->push_back('}');
}

void AppendBones(const rig::Skeleton& skeleton, std::string* out) {
  out->append(" \"bones\": [\n");
  for (int i = 0; i < skeleton.size(); ++i) {
    if (i) out->append(",\n");
    AppendBone(skeleton.bone(i), out);
  }
  out->append("\n ]");
}

void AppendIkConstraints([[maybe_unused]] const rig::Skeleton& skeleton,
                         const std::vector<int>& ik_handle_bones, std::string* out) {
  out->append(" \"ik_constraints\": [");
  for (size_t i = 0; i < ik_handle_bones.size(); ++i) {
    assert(ik_handle_bones[i] >= 0 && ik_handle_bones[i] < skeleton.size());
    if (i) out->append(", ");
    out->append(std::to_string(ik_handle_bones[i]));
  }
  out->push_back(']');
}

// ` "<section>": {"file": <file>},\n`, or nothing for an empty file name.
void AppendFileSection(const std::string& section, const std::string& file, std::string* out) {
  if (file.empty()) return;
  out->append(" \"" + section + "\": {\"file\": " + JsonString(file) + "},\n");
}

}  // namespace

std::string SeedRigJsonText(const rig::Skeleton& skeleton, const std::string& model_file,
                            const std::string& weights_file,
                            const std::vector<int>& ik_handle_bones) {
  std::string out = "{\n";
  AppendFileSection("model", model_file, &out);
  AppendFileSection("weights", weights_file, &out);
  AppendBones(skeleton, &out);
  if (!ik_handle_bones.empty()) {
    out.append(",\n");
    AppendIkConstraints(skeleton, ik_handle_bones, &out);
  }
  out.append("\n}\n");
  return out;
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
