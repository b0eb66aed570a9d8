#include "core/io/keyframe_recovery.h"

namespace marionette::io {
namespace {

Result<std::vector<Vec3>> ReadPose(const JsonValue& pose, int bone_count) {
  Result<std::vector<JsonValue>> rows = pose.Elements(static_cast<size_t>(bone_count));
  if (!rows.ok()) return rows.error();
  std::vector<Vec3> angles;
  angles.reserve(rows->size());
  for (const JsonValue& row : *rows) {
    Result<Vec3> xzx = row.Vector3();
    if (!xzx.ok()) return xzx.error();
    angles.push_back(*xzx);
  }
  return angles;
}

}  // namespace

void WriteKeyframeRecovery(const KeyframeRecovery& recovery, JsonWriter* json) {
  json->NewLine(1).Key("recovery").BeginObject().Key("document").String(recovery.document);
  json->Key("clip").String(recovery.clip).Key("playhead").Number(recovery.playhead);
  if (!recovery.pose.empty()) {
    json->Key("pose").BeginArray();
    for (const Vec3& xzx : recovery.pose) json->Vec3(xzx);
    json->EndArray();
  }
  json->EndObject();
}

Result<std::optional<KeyframeRecovery>> ReadKeyframeRecovery(const JsonValue& root,
                                                             int bone_count) {
  const std::optional<JsonValue> member = root.Find("recovery");
  if (!member) return std::optional<KeyframeRecovery>();
  KeyframeRecovery recovery;
  Result<JsonValue> document = member->Get("document");
  if (!document.ok()) return document.error();
  Result<std::string> path = document->String();
  if (!path.ok()) return path.error();
  recovery.document = std::move(path).value();
  Result<JsonValue> clip = member->Get("clip");
  if (!clip.ok()) return clip.error();
  Result<std::string> name = clip->String();
  if (!name.ok()) return name.error();
  recovery.clip = std::move(name).value();
  Result<JsonValue> playhead = member->Get("playhead");
  if (!playhead.ok()) return playhead.error();
  Result<double> seconds = playhead->Number();
  if (!seconds.ok()) return seconds.error();
  recovery.playhead = *seconds;
  if (const std::optional<JsonValue> pose = member->Find("pose")) {
    Result<std::vector<Vec3>> angles = ReadPose(*pose, bone_count);
    if (!angles.ok()) return angles.error();
    recovery.pose = std::move(angles).value();
  }
  return std::optional<KeyframeRecovery>(std::move(recovery));
}

}  // namespace marionette::io
