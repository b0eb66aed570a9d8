#include "core/io/pose_file_reader.h"

#include <optional>
#include <utility>

#include "core/io/json_access.h"

namespace marionette::io {
namespace {

// The array of rotations: the root itself, or its "pose" member.
Result<std::vector<JsonValue>> PoseEntries(const JsonValue& root) {
  if (root.IsObject()) {
    Result<JsonValue> pose = root.Get("pose");
    if (!pose.ok()) return pose.error();
    return pose->Elements();
  }
  if (!root.IsArray()) {
    return root.ErrorAt(
        "expected an array of [theta1, theta2, theta3] or an object with \"pose\" (got " +
        std::string(root.TypeName()) + ")");
  }
  return root.Elements();
}

// The rotations of the parsed pose file `document`.
Result<std::vector<Vec3>> PoseFromDocument(const JsonDocument& document, int bone_count) {
  const JsonValue root = document.root();
  const Result<std::vector<JsonValue>> entries = PoseEntries(root);
  if (!entries.ok()) return entries.error();
  if (entries->size() != static_cast<size_t>(bone_count)) {
    const JsonValue array = root.IsObject() ? *root.Find("pose") : root;
    return array.ErrorAt("expected " + std::to_string(bone_count) +
                         " rotations (one per bone), got " + std::to_string(entries->size()));
  }
  std::vector<Vec3> pose;
  pose.reserve(entries->size());
  for (const JsonValue& entry : *entries) {
    Result<Vec3> xzx = entry.Vector3();
    if (!xzx.ok()) return xzx.error();
    pose.push_back(*xzx);
  }
  return pose;
}

}  // namespace

Result<std::vector<Vec3>> ReadPoseFile(const std::string& path, int bone_count) {
  const Result<JsonDocument> document = JsonDocument::Read(path);
  if (!document.ok()) return document.error();
  return PoseFromDocument(*document, bone_count);
}

Result<std::vector<Vec3>> ParsePoseFile(std::string_view text, std::string_view file,
                                        int bone_count) {
  const Result<JsonDocument> document = JsonDocument::Parse(text, file);
  if (!document.ok()) return document.error();
  return PoseFromDocument(*document, bone_count);
}

}  // namespace marionette::io
