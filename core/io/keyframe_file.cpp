// The keyframe file: fingerprint, writer, atomic save, rig path. The reader's validation is in
// keyframe_reader.cpp.
#include "core/io/keyframe_file.h"

#include <algorithm>
#include <cassert>
#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "core/base/error_location.h"
#include "core/base/fnv1a.h"
#include "core/base/format_number.h"
#include "core/io/json_access.h"
#include "core/io/json_writer.h"
#include "core/io/key_handles_json.h"
#include "core/io/keyframe_header.h"
#include "core/io/read_file_bytes.h"
#include "core/io/vector_tracks_json.h"
#include "core/io/write_file_atomic.h"

namespace marionette::io {
namespace {

namespace fs = std::filesystem;

// The bytes one bone contributes to the fingerprint (see the header), '\0' separated.
std::string FingerprintBytes(const rig::Bone& bone) {
  std::string bytes = bone.name;
  bytes += '\0';
  bytes += std::to_string(bone.parent);
  bytes += '\0';
  for (int r = 0; r < 3; ++r) {
    for (int c = 0; c < 4; ++c) {
      if (r + c > 0) bytes += ',';
      AppendNumber(bone.rest_T.matrix()(r, c), &bytes);
    }
  }
  bytes += '\0';
  return bytes;
}

// {"t": ..., "xzx": [...] (angle tracks) or "q": [x, y, z, w] (quaternion tracks, with "in" and
// "out" tangents for cubic-spline keys), "interpolation": ..., and "handles" where an angle key's
// handles are not the default}
void WriteKey(const animation::Key& key, bool quaternion, JsonWriter* json) {
  json->BeginObject().Key("t").Number(key.time);
  if (quaternion) {
    json->Key("q").Vec4(key.rotation);
    if (key.interpolation == animation::Interpolation::kCubicSpline) {
      json->Key("in").Vec4(key.in_tangent).Key("out").Vec4(key.out_tangent);
    }
  } else {
    json->Key("xzx").Vec3(key.xzx);
  }
  json->Key("interpolation").String(animation::InterpolationName(key.interpolation));
  if (!quaternion && HasKeyHandles(key)) WriteKeyHandles(key, json);
  json->EndObject();
}

// `track`'s keys in time order (they are already, by the Track invariant).
std::vector<animation::Key> SortedKeys(const animation::Track& track) {
  std::vector<animation::Key> keys = track.keys;
  std::stable_sort(keys.begin(), keys.end(), [](const animation::Key& a, const animation::Key& b) {
    return a.time < b.time;
  });
  for (size_t k = 1; k < keys.size(); ++k) {
    assert(keys[k - 1].time < keys[k].time && "a track has two keys at the same time");
  }
  return keys;
}

void WriteTrack(const animation::Track& track, const rig::Skeleton& skeleton, JsonWriter* json) {
  json->NewLine(2).BeginObject().Key("bone").String(skeleton.bone(track.bone).name);
  if (track.quaternion) json->Key("rotation").String("quaternion");
  json->Key("keys").BeginArray();
  for (const animation::Key& key : SortedKeys(track)) {
    json->NewLine(4);
    WriteKey(key, track.quaternion, json);
  }
  json->EndArray().EndObject();
}

// The tracks with keys, in skeleton order.
std::vector<const animation::Track*> TracksToWrite(const animation::Clip& clip,
                                                   const rig::Skeleton& skeleton) {
  std::vector<const animation::Track*> tracks;
  for (const animation::Track& track : clip.tracks) {
    assert(track.bone >= 0 && track.bone < skeleton.size() && "track bone outside the skeleton");
    if (!track.keys.empty()) tracks.push_back(&track);
  }
  std::stable_sort(
      tracks.begin(), tracks.end(),
      [](const animation::Track* a, const animation::Track* b) { return a->bone < b->bone; });
  for (size_t i = 1; i < tracks.size(); ++i) {
    assert(tracks[i - 1]->bone != tracks[i]->bone && "two tracks for one bone");
  }
  (void)skeleton;
  return tracks;
}

void WriteTracks(const KeyframeDocument& document, const rig::Skeleton& skeleton,
                 JsonWriter* json) {
  json->NewLine(1).Key("tracks").BeginArray();
  for (const animation::Track* track : TracksToWrite(document.clip, skeleton)) {
    WriteTrack(*track, skeleton, json);
  }
  json->EndArray();
}

// "root_translation": [{"t": t, "offset": [x, y, z]}, ...], only when the clip has root
// translation keys (imported motion).
void WriteRootTranslation(const animation::Clip& clip, JsonWriter* json) {
  if (clip.root_translation.empty()) return;
  json->NewLine(1).Key("root_translation").BeginArray();
  for (size_t k = 0; k < clip.root_translation.size(); ++k) {
    const animation::TranslationKey& key = clip.root_translation[k];
    assert((k == 0 || clip.root_translation[k - 1].time < key.time) && "times must increase");
    json->NewLine(2).BeginObject().Key("t").Number(key.time).Key("offset").Vec3(key.offset);
    json->EndObject();
  }
  json->EndArray();
}

void WriteHandles(const KeyframeDocument& document, const rig::Skeleton& skeleton,
                  JsonWriter* json) {
  json->NewLine(1).Key("ik_handles").BeginArray();
  for (const rig::IkHandleSetup& handle : document.handles) {
    assert(handle.bone >= 0 && handle.bone < skeleton.size() && "handle outside the skeleton");
    assert(handle.chain >= 0 && "negative chain length");
    json->NewLine(2).BeginObject().Key("bone").String(skeleton.bone(handle.bone).name);
    json->Key("pinned").Bool(handle.pinned).Key("chain").Int(handle.chain);
    json->Key("position_only").Bool(handle.position_only).EndObject();
  }
  json->EndArray();
}

// `"member": {"index": i, "name": "..."}`.
void WriteChoice(std::string_view member, const KeyframeChoice& choice, JsonWriter* json) {
  json->Key(member).BeginObject().Key("index").Int(choice.index);
  json->Key("name").String(choice.name).EndObject();
}

// "clip" and "skin" when the document names them, on one line.
void WriteChoices(const KeyframeDocument& document, JsonWriter* json) {
  if (!document.clip_choice && !document.skin_choice) return;
  json->NewLine(1);
  if (document.clip_choice) WriteChoice("clip", *document.clip_choice, json);
  if (document.skin_choice) WriteChoice("skin", *document.skin_choice, json);
}

// "other_clips": [{"clip": {...}, "tracks": [...], ...}, ...] when there are any.
void WriteOtherClips(const KeyframeDocument& document, const rig::Skeleton& skeleton,
                     JsonWriter* json) {
  if (document.other_clips.empty()) return;
  json->NewLine(1).Key("other_clips").BeginArray();
  for (const auto& [index, clip] : document.other_clips) {
    json->NewLine(1).BeginObject();
    WriteChoice("clip", {index, clip.name}, json);
    KeyframeDocument other;
    other.clip = clip;
    WriteTracks(other, skeleton, json);
    WriteRootTranslation(clip, json);
    WriteVectorTracks("translations", clip.translations, skeleton, json);
    WriteVectorTracks("scales", clip.scales, skeleton, json);
    json->EndObject();
  }
  json->EndArray();
}

void WriteHeader(const KeyframeDocument& document, const rig::Skeleton& skeleton,
                 JsonWriter* json) {
  json->Key("format").String(kKeyframeFormat).Key("version").Int(kKeyframeVersion);
  json->NewLine(1).Key("rig").BeginObject().Key("path").String(document.rig_path);
  json->Key("fingerprint").String(SkeletonFingerprint(skeleton)).EndObject();
  json->NewLine(1).Key("fps").Number(document.range.fps).Key("range").BeginObject();
  json->Key("start_frame").Int(document.range.start_frame);
  json->Key("end_frame").Int(document.range.end_frame).EndObject();
}

}  // namespace

std::string SkeletonFingerprint(const rig::Skeleton& skeleton) {
  uint64_t hash = kFnv1aOffset;
  for (const rig::Bone& bone : skeleton.bones()) hash = Fnv1a(FingerprintBytes(bone), hash);
  char hex[17];
  std::snprintf(hex, sizeof(hex), "%016llx", static_cast<unsigned long long>(hash));
  return hex;
}

std::string WriteKeyframeText(const KeyframeDocument& document, const rig::Skeleton& skeleton) {
  JsonWriter json;
  json.BeginObject();
  WriteHeader(document, skeleton, &json);
  WriteTracks(document, skeleton, &json);
  WriteRootTranslation(document.clip, &json);
  WriteVectorTracks("translations", document.clip.translations, skeleton, &json);
  WriteVectorTracks("scales", document.clip.scales, skeleton, &json);
  WriteChoices(document, &json);
  WriteOtherClips(document, skeleton, &json);
  WriteHandles(document, skeleton, &json);
  if (document.recovery) WriteKeyframeRecovery(*document.recovery, &json);
  json.EndObject();
  return json.Finish();
}

bool IsKeyframeFile(const std::string& path) {
  if (path.ends_with(".keys.json")) return true;
  if (fs::path(path).extension() != ".json") return false;
  const Result<JsonDocument> json = JsonDocument::Read(path);
  return json.ok() && HasKeyframeFormat(*json);
}

bool HasKeyframeFormat(const JsonDocument& json) {
  const std::optional<JsonValue> format = json.root().Find("format");
  return format && format->IsString() && *format->String() == kKeyframeFormat;
}

Result<KeyframeJson> KeyframeJsonFrom(JsonDocument json, const std::string& path) {
  const JsonValue root = json.root();
  const Result<int> version = CheckKeyframeHeader(root);
  if (!version.ok()) return version.error();
  const Result<KeyframeRigReference> reference = ReadKeyframeRigReference(root);
  if (!reference.ok()) return reference.error();
  const fs::path resolved = (fs::path(path).parent_path() / reference->path).lexically_normal();
  std::error_code ec;
  if (!fs::is_regular_file(resolved, ec)) {
    return root.Get("rig")->Get("path")->ErrorAt("rig file " + JsonString(reference->path) +
                                                 " not found (looked for " + resolved.string() +
                                                 ")");
  }
  return KeyframeJson{std::move(json), *version, resolved.string()};
}

Result<KeyframeJson> ReadKeyframeJson(const std::string& path) {
  Result<JsonDocument> json = JsonDocument::Read(path);
  if (!json.ok()) return json.error();
  return KeyframeJsonFrom(std::move(json).value(), path);
}

Result<std::string> ReadKeyframeRigPath(const std::string& path) {
  Result<KeyframeJson> keys = ReadKeyframeJson(path);
  if (!keys.ok()) return keys.error();
  return std::move(keys->rig_path);
}

Result<KeyframeLoad> ReadKeyframeFile(const std::string& path, const rig::Skeleton& skeleton) {
  const Result<std::string> text = ReadFileBytes(path);
  if (!text.ok()) return text.error();
  return ReadKeyframeText(*text, BaseName(path), skeleton);
}

Status SaveKeyframeFile(const std::string& path, const KeyframeDocument& document,
                        const rig::Skeleton& skeleton) {
  return WriteFileAtomic(path, WriteKeyframeText(document, skeleton));
}

}  // namespace marionette::io
