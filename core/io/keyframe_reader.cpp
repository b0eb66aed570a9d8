// ReadKeyframeText and MatchKeyframeJson (declared in keyframe_file.h): validation and matching by
// bone name.
#include <algorithm>
#include <map>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "core/base/error_location.h"
#include "core/base/format_number.h"
#include "core/io/json_access.h"
#include "core/io/json_writer.h"
#include "core/io/key_handles_json.h"
#include "core/io/keyframe_file.h"
#include "core/io/keyframe_header.h"
#include "core/io/vector_tracks_json.h"

namespace marionette::io {
namespace {

// How many rig bones the "bones without a track" warning names before "and N more".
constexpr size_t kMaxListedBones = 8;

// Member `key` of `object` read with `read` (a JsonValue accessor), or the error naming it.
template <typename T>
Result<T> ReadMember(const JsonValue& object, std::string_view key,
                     Result<T> (JsonValue::*read)() const) {
  Result<JsonValue> member = object.Get(key);
  if (!member.ok()) return member.error();
  return ((*member).*read)();
}

std::string Quoted(const std::string& name) { return JsonString(name); }

std::string KeysLeftOut(size_t count) {
  return count == 1 ? "its 1 key is left out"
                    : "its " + std::to_string(count) + " keys are left out";
}

// The clip name for file name `file`: without ".keys.json", or else without its extension.
std::string ClipName(std::string_view file) {
  constexpr std::string_view kSuffix = ".keys.json";
  if (file.size() > kSuffix.size() && file.ends_with(kSuffix)) {
    return std::string(file.substr(0, file.size() - kSuffix.size()));
  }
  const size_t dot = file.find_last_of('.');
  return std::string(dot == std::string_view::npos || dot == 0 ? file : file.substr(0, dot));
}

// Resolves bone names against the rig and collects the warnings of a differing fingerprint.
class BoneMatcher {
 public:
  BoneMatcher(const rig::Skeleton& skeleton, bool fingerprint_matches,
              std::vector<std::string>* warnings)
      : skeleton_(skeleton), fingerprint_matches_(fingerprint_matches), warnings_(warnings) {}

  // The string at `value` (a "bone" member), checked to appear once in its list; `seen` maps
  // names to the path where they were first listed.
  static Result<std::string> ReadName(const JsonValue& value,
                                      std::map<std::string, std::string>* seen) {
    Result<std::string> name = value.String();
    if (!name.ok()) return name.error();
    const auto [it, inserted] = seen->emplace(*name, value.path());
    if (!inserted) {
      return value.ErrorAt(Quoted(*name) + " is listed twice (also at " + it->second + ")");
    }
    return name;
  }

  // The skeleton index of `name` (read at `value`); -1 when the rig has no such bone and the
  // fingerprint differs (Drop() then says what is left out); an error when it matches.
  Result<int> Find(const JsonValue& value, const std::string& name) const {
    const int index = skeleton_.FindBone(name);
    if (index < 0 && fingerprint_matches_) {
      return value.ErrorAt(Quoted(name) +
                           " is not in the rig, yet the rig's fingerprint matches the file's");
    }
    return index;
  }

  // Warns that the rig has no bone `name` (read at `value`): `what_is_left_out` says what that
  // costs ("its 12 keys are left out").
  void Drop(const JsonValue& value, const std::string& name, const std::string& what_is_left_out) {
    warnings_->push_back(
        value.ErrorAt(Quoted(name) + " is not in the rig; " + what_is_left_out).message);
    ++dropped_;
  }

  int dropped() const { return dropped_; }

 private:
  const rig::Skeleton& skeleton_;
  bool fingerprint_matches_;
  std::vector<std::string>* warnings_;
  int dropped_ = 0;
};

Result<animation::TimeRange> ReadTimeRange(const JsonValue& root) {
  animation::TimeRange range;
  Result<double> fps = ReadMember(root, "fps", &JsonValue::Number);
  if (!fps.ok()) return fps.error();
  if (!(*fps > 0)) return root.Get("fps")->ErrorAt("must be > 0 (got " + FormatNumber(*fps) + ")");
  range.fps = *fps;
  Result<JsonValue> frames = root.Get("range");
  if (!frames.ok()) return frames.error();
  Result<int> start = ReadMember(*frames, "start_frame", &JsonValue::Int);
  if (!start.ok()) return start.error();
  Result<int> end = ReadMember(*frames, "end_frame", &JsonValue::Int);
  if (!end.ok()) return end.error();
  if (*start > *end) {
    return frames->ErrorAt("start_frame " + std::to_string(*start) + " is after end_frame " +
                           std::to_string(*end));
  }
  range.start_frame = *start;
  range.end_frame = *end;
  return range;
}

// Member `name` of `value`: an array of 4 numbers.
Result<Vec4> ReadVector4(const JsonValue& value, std::string_view name) {
  Result<JsonValue> member = value.Get(name);
  if (!member.ok()) return member.error();
  Result<std::vector<JsonValue>> elements = member->Elements(4);
  if (!elements.ok()) return elements.error();
  Vec4 v;
  for (int k = 0; k < 4; ++k) {
    Result<double> x = (*elements)[static_cast<size_t>(k)].Number();
    if (!x.ok()) return x.error();
    v[k] = *x;
  }
  return v;
}

// A quaternion key's "q" (not zero) and, for cubic-spline keys, its "in" and "out" tangents.
Status ReadRotation(const JsonValue& value, animation::Key* key) {
  Result<Vec4> q = ReadVector4(value, "q");
  if (!q.ok()) return q.error();
  if (q->norm() == 0) return value.Get("q")->ErrorAt("a zero quaternion is not a rotation");
  key->rotation = *q;
  if (key->interpolation != animation::Interpolation::kCubicSpline) return Status::Ok();
  Result<Vec4> in = ReadVector4(value, "in");
  if (!in.ok()) return in.error();
  Result<Vec4> out = ReadVector4(value, "out");
  if (!out.ok()) return out.error();
  key->in_tangent = *in;
  key->out_tangent = *out;
  return Status::Ok();
}

// The interpolation names a track's keys may use in a file of `version`.
std::string ExpectedInterpolations(bool quaternion, int version) {
  if (quaternion) return " (expected \"catmull-rom\", \"linear\", \"step\" or \"cubic-spline\")";
  if (version >= 3) return " (expected \"catmull-rom\", \"linear\", \"step\" or \"bezier\")";
  return " (expected \"catmull-rom\", \"linear\" or \"step\")";
}

// The key's "interpolation": cubic-spline only on quaternion tracks, bezier only on angle tracks
// of version 3 files.
Status ReadInterpolation(const JsonValue& value, bool quaternion, int version,
                         animation::Key* key) {
  Result<std::string> name = ReadMember(value, "interpolation", &JsonValue::String);
  if (!name.ok()) return name.error();
  const bool known = animation::ParseInterpolation(*name, &key->interpolation);
  const animation::Interpolation interpolation = key->interpolation;
  const bool allowed =
      known && (quaternion || interpolation != animation::Interpolation::kCubicSpline) &&
      (interpolation != animation::Interpolation::kBezier || (!quaternion && version >= 3));
  if (allowed) return Status::Ok();
  return value.Get("interpolation")
      ->ErrorAt("unknown interpolation " + Quoted(*name) +
                ExpectedInterpolations(quaternion, version));
}

Result<animation::Key> ReadKey(const JsonValue& value, bool quaternion, int version) {
  animation::Key key;
  Result<double> t = ReadMember(value, "t", &JsonValue::Number);
  if (!t.ok()) return t.error();
  if (*t < 0) {
    return value.Get("t")->ErrorAt("negative time " + FormatNumber(*t) +
                                   " (key times are seconds ≥ 0)");
  }
  key.time = *t;
  const Status interpolation = ReadInterpolation(value, quaternion, version, &key);
  if (!interpolation.ok()) return interpolation.error();
  if (quaternion) {
    const Status rotation = ReadRotation(value, &key);
    if (!rotation.ok()) return rotation.error();
    if (version >= 3 && value.Find("handles")) {
      return value.Get("handles")->ErrorAt("a quaternion track's keys have no Bézier handles");
    }
    return key;
  }
  Result<Vec3> xzx = ReadMember(value, "xzx", &JsonValue::Vector3);
  if (!xzx.ok()) return xzx.error();
  key.xzx = *xzx;
  if (version >= 3) {
    const Status handles = ReadKeyHandles(value, &key);
    if (!handles.ok()) return handles.error();
  }
  return key;
}

// Element k of `array` (at `value`) must come strictly after element k − 1.
Status CheckKeyOrder(const JsonValue& value, std::string_view array, size_t k, double previous,
                     double time) {
  if (time > previous) return Status::Ok();
  const std::string before = std::string(array) + "[" + std::to_string(k - 1) + "]";
  if (time == previous) {
    return value.Get("t")->ErrorAt("duplicate key time " + FormatNumber(time) + " (" + before +
                                   " has the same time)");
  }
  return value.Get("t")->ErrorAt("key times must be strictly increasing (" + FormatNumber(time) +
                                 " after " + FormatNumber(previous) + " at " + before + ")");
}

Result<std::vector<animation::Key>> ReadKeys(const JsonValue& track, bool quaternion, int version) {
  Result<JsonValue> keys_value = track.Get("keys");
  if (!keys_value.ok()) return keys_value.error();
  Result<std::vector<JsonValue>> elements = keys_value->Elements();
  if (!elements.ok()) return elements.error();
  std::vector<animation::Key> keys;
  for (size_t k = 0; k < elements->size(); ++k) {
    const JsonValue& element = (*elements)[k];
    Result<animation::Key> key = ReadKey(element, quaternion, version);
    if (!key.ok()) return key.error();
    if (k > 0) {
      const Status order = CheckKeyOrder(element, "keys", k, keys.back().time, key->time);
      if (!order.ok()) return order.error();
    }
    keys.push_back(*key);
  }
  return keys;
}

// The optional "root_translation": [{"t": seconds ≥ 0, "offset": [x, y, z]}, ...], times
// strictly increasing.
Result<std::vector<animation::TranslationKey>> ReadRootTranslation(const JsonValue& root) {
  std::vector<animation::TranslationKey> keys;
  const std::optional<JsonValue> value = root.Find("root_translation");
  if (!value) return keys;
  Result<std::vector<JsonValue>> elements = value->Elements();
  if (!elements.ok()) return elements.error();
  for (size_t k = 0; k < elements->size(); ++k) {
    const JsonValue& element = (*elements)[k];
    Result<double> t = ReadMember(element, "t", &JsonValue::Number);
    if (!t.ok()) return t.error();
    if (*t < 0) return element.Get("t")->ErrorAt("negative time " + FormatNumber(*t));
    if (k > 0) {
      const Status order = CheckKeyOrder(element, "root_translation", k, keys.back().time, *t);
      if (!order.ok()) return order.error();
    }
    Result<Vec3> offset = ReadMember(element, "offset", &JsonValue::Vector3);
    if (!offset.ok()) return offset.error();
    keys.push_back({*t, *offset});
  }
  return keys;
}

// The "bone" member of a track or handle: its JSON value, its name, and the rig bone it names
// (-1 when the rig lacks it and the fingerprint differs).
struct BoneField {
  JsonValue value;
  std::string name;
  int bone = -1;
};

Result<BoneField> ReadBoneField(const JsonValue& value, BoneMatcher* matcher,
                                std::map<std::string, std::string>* seen) {
  Result<JsonValue> bone_value = value.Get("bone");
  if (!bone_value.ok()) return bone_value.error();
  Result<std::string> name = BoneMatcher::ReadName(*bone_value, seen);
  if (!name.ok()) return name.error();
  Result<int> bone = matcher->Find(*bone_value, *name);
  if (!bone.ok()) return bone.error();
  return BoneField{*bone_value, std::move(name).value(), *bone};
}

// A track's optional "rotation": "quaternion" (imported keys) or "xzx" (the default).
Result<bool> ReadTrackKind(const JsonValue& track) {
  const std::optional<JsonValue> kind = track.Find("rotation");
  if (!kind) return false;
  Result<std::string> name = kind->String();
  if (!name.ok()) return name.error();
  if (*name != "quaternion" && *name != "xzx") {
    return kind->ErrorAt("unknown rotation " + Quoted(*name) +
                         " (expected \"xzx\" or \"quaternion\")");
  }
  return *name == "quaternion";
}

// One element of "tracks": appended to *clip when its bone is in the rig and it has keys.
Status ReadTrack(const JsonValue& value, int version, BoneMatcher* matcher,
                 std::map<std::string, std::string>* seen, animation::Clip* clip) {
  Result<BoneField> field = ReadBoneField(value, matcher, seen);
  if (!field.ok()) return field.error();
  Result<bool> quaternion = ReadTrackKind(value);
  if (!quaternion.ok()) return quaternion.error();
  Result<std::vector<animation::Key>> keys = ReadKeys(value, *quaternion, version);
  if (!keys.ok()) return keys.error();
  if (field->bone < 0) {
    matcher->Drop(field->value, field->name, KeysLeftOut(keys->size()));
  } else if (!keys->empty()) {
    clip->tracks.push_back(animation::Track{field->bone, std::move(keys).value(), *quaternion});
  }
  return Status::Ok();
}

// The tracks in skeleton order.
Result<animation::Clip> ReadTracks(const JsonValue& root, int version, BoneMatcher* matcher) {
  Result<JsonValue> tracks = root.Get("tracks");
  if (!tracks.ok()) return tracks.error();
  Result<std::vector<JsonValue>> elements = tracks->Elements();
  if (!elements.ok()) return elements.error();
  animation::Clip clip;
  std::map<std::string, std::string> seen;
  for (const JsonValue& element : *elements) {
    const Status status = ReadTrack(element, version, matcher, &seen, &clip);
    if (!status.ok()) return status.error();
  }
  std::stable_sort(
      clip.tracks.begin(), clip.tracks.end(),
      [](const animation::Track& a, const animation::Track& b) { return a.bone < b.bone; });
  return clip;
}

// The optional `member` ("translations" or "scales", version 4) into *tracks, in skeleton
// order; tracks of bones the rig lacks are dropped with a warning.
Status ReadVectorTrackList(const JsonValue& root, std::string_view member, int version,
                           BoneMatcher* matcher, std::vector<animation::VectorTrack>* tracks) {
  const std::optional<JsonValue> list = root.Find(member);
  if (!list) return Status::Ok();
  if (version < 4) return list->ErrorAt("bone translations and scales need version 4");
  Result<std::vector<JsonValue>> elements = list->Elements();
  if (!elements.ok()) return elements.error();
  std::map<std::string, std::string> seen;
  for (const JsonValue& element : *elements) {
    Result<BoneField> field = ReadBoneField(element, matcher, &seen);
    if (!field.ok()) return field.error();
    Result<std::vector<animation::VectorKey>> keys = ReadVectorKeys(element);
    if (!keys.ok()) return keys.error();
    if (field->bone < 0) {
      matcher->Drop(field->value, field->name, KeysLeftOut(keys->size()));
    } else if (!keys->empty()) {
      tracks->push_back(animation::VectorTrack{field->bone, std::move(keys).value()});
    }
  }
  std::stable_sort(tracks->begin(), tracks->end(),
                   [](const auto& a, const auto& b) { return a.bone < b.bone; });
  return Status::Ok();
}

Result<bool> BoolMember(const JsonValue& value, std::string_view key) {
  Result<JsonValue> member = value.Get(key);
  if (!member.ok()) return member.error();
  return member->Bool();
}

// Version 2's "chain" (an integer ≥ 0) and "position_only" of a handle.
Status ReadChainAndPin(const JsonValue& value, rig::IkHandleSetup* handle) {
  Result<JsonValue> chain = value.Get("chain");
  if (!chain.ok()) return chain.error();
  const Result<int> count = chain->Int();
  if (!count.ok()) return count.error();
  if (*count < 0) return chain->ErrorAt("chain length must be ≥ 0 (0: up to the root)");
  const Result<bool> position_only = BoolMember(value, "position_only");
  if (!position_only.ok()) return position_only.error();
  handle->chain = *count;
  handle->position_only = *position_only;
  return Status::Ok();
}

// One element of "ik_handles". Version 1 handles reach up to the root, and their pins held the
// tip only.
Status ReadHandle(const JsonValue& value, int version, BoneMatcher* matcher,
                  std::map<std::string, std::string>* seen,
                  std::vector<rig::IkHandleSetup>* handles) {
  Result<BoneField> field = ReadBoneField(value, matcher, seen);
  if (!field.ok()) return field.error();
  const Result<bool> pinned = BoolMember(value, "pinned");
  if (!pinned.ok()) return pinned.error();
  rig::IkHandleSetup handle{field->bone, *pinned, 0, true};
  if (version >= 2) {
    const Status status = ReadChainAndPin(value, &handle);
    if (!status.ok()) return status;
  }
  if (field->bone < 0) {
    matcher->Drop(field->value, field->name, "the handle is left out");
  } else {
    handles->push_back(handle);
  }
  return Status::Ok();
}

Result<std::vector<rig::IkHandleSetup>> ReadHandles(const JsonValue& root, int version,
                                                    BoneMatcher* matcher) {
  Result<JsonValue> handles_value = root.Get("ik_handles");
  if (!handles_value.ok()) return handles_value.error();
  Result<std::vector<JsonValue>> elements = handles_value->Elements();
  if (!elements.ok()) return elements.error();
  std::vector<rig::IkHandleSetup> handles;
  std::map<std::string, std::string> seen;
  for (size_t i = 0; i < elements->size(); ++i) {
    const Status status = ReadHandle((*elements)[i], version, matcher, &seen, &handles);
    if (!status.ok()) return status.error();
  }
  return handles;
}

std::string FingerprintWarning(const JsonValue& root, const std::string& file_fingerprint,
                               const std::string& rig_fingerprint) {
  return root.Get("rig")
      ->Get("fingerprint")
      ->ErrorAt("the keys were made for a different rig (fingerprint " + file_fingerprint +
                ", this rig's is " + rig_fingerprint + "); tracks and handles are matched by " +
                "bone name")
      .message;
}

// "<file>: rig bones without a track: "a", "b" (and 3 more)", when tracks were left out (a bone
// may have been renamed); nothing otherwise.
void AddUnmatchedBonesWarning(std::string_view file, const rig::Skeleton& skeleton,
                              const animation::Clip& clip, std::vector<std::string>* warnings) {
  std::vector<std::string> names;
  for (int i = 0; i < skeleton.size(); ++i) {
    if (!clip.FindTrack(i)) names.push_back(Quoted(skeleton.bone(i).name));
  }
  if (names.empty()) return;
  std::string list;
  for (size_t i = 0; i < std::min(names.size(), kMaxListedBones); ++i) {
    list += (i == 0 ? "" : ", ") + names[i];
  }
  if (names.size() > kMaxListedBones) {
    list += " (and " + std::to_string(names.size() - kMaxListedBones) + " more)";
  }
  warnings->push_back(MakeError(file, "", "rig bones without a track: " + list).message);
}

// A clip's parts in `object` (the document, or an element of "other_clips"): its tracks, root
// translation, and translation and scale tracks.
Result<animation::Clip> ReadClipParts(const JsonValue& object, int version, BoneMatcher* matcher) {
  Result<animation::Clip> clip = ReadTracks(object, version, matcher);
  if (!clip.ok()) return clip.error();
  Result<std::vector<animation::TranslationKey>> translation = ReadRootTranslation(object);
  if (!translation.ok()) return translation.error();
  clip->root_translation = std::move(translation).value();
  for (const auto& [member, tracks] :
       {std::pair{"translations", &clip->translations}, std::pair{"scales", &clip->scales}}) {
    const Status status = ReadVectorTrackList(object, member, version, matcher, tracks);
    if (!status.ok()) return status.error();
  }
  return clip;
}

// Version 4's optional "clip", "skin" and "other_clips" (each {"index": i, "name": "...", and the
// clip's parts}) into *document.
Status ReadClipChoices(const JsonValue& root, int version, BoneMatcher* matcher,
                       KeyframeDocument* document) {
  for (const auto& [member, choice] :
       {std::pair{"clip", &document->clip_choice}, std::pair{"skin", &document->skin_choice}}) {
    Result<std::optional<KeyframeChoice>> read = ReadKeyframeChoice(root, member);
    if (!read.ok()) return read.error();
    *choice = *read;
  }
  const std::optional<JsonValue> others = root.Find("other_clips");
  if (!others) return Status::Ok();
  Result<std::vector<JsonValue>> elements = others->Elements();
  if (!elements.ok()) return elements.error();
  for (const JsonValue& element : *elements) {
    Result<std::optional<KeyframeChoice>> which = ReadKeyframeChoice(element, "clip");
    if (!which.ok()) return which.error();
    if (!*which) return element.ErrorAt("missing \"clip\"");
    Result<animation::Clip> clip = ReadClipParts(element, version, matcher);
    if (!clip.ok()) return clip.error();
    clip->name = (*which)->name;
    document->other_clips.emplace_back((*which)->index, std::move(clip).value());
  }
  return Status::Ok();
}

// Everything after the header: the parts of the document, matched to `skeleton`.
Status ReadBody(const JsonValue& root, int version, std::string_view file,
                const rig::Skeleton& skeleton, KeyframeLoad* load) {
  Result<KeyframeRigReference> reference = ReadKeyframeRigReference(root);
  if (!reference.ok()) return reference.error();
  Result<animation::TimeRange> range = ReadTimeRange(root);
  if (!range.ok()) return range.error();
  const std::string rig_fingerprint = SkeletonFingerprint(skeleton);
  load->fingerprint_matches = reference->fingerprint == rig_fingerprint;
  if (!load->fingerprint_matches) {
    load->warnings.push_back(FingerprintWarning(root, reference->fingerprint, rig_fingerprint));
  }
  BoneMatcher matcher(skeleton, load->fingerprint_matches, &load->warnings);
  Result<animation::Clip> clip = ReadClipParts(root, version, &matcher);
  if (!clip.ok()) return clip.error();
  const Status choices = ReadClipChoices(root, version, &matcher, &load->document);
  if (!choices.ok()) return choices.error();
  const int dropped_tracks = matcher.dropped();
  Result<std::vector<rig::IkHandleSetup>> handles = ReadHandles(root, version, &matcher);
  if (!handles.ok()) return handles.error();
  if (dropped_tracks > 0) AddUnmatchedBonesWarning(file, skeleton, *clip, &load->warnings);
  load->document.rig_path = std::move(reference->path);
  load->document.range = *range;
  load->document.clip = std::move(clip).value();
  load->document.clip.name =
      load->document.clip_choice ? load->document.clip_choice->name : ClipName(file);
  load->document.handles = std::move(handles).value();
  return Status::Ok();
}

}  // namespace

Result<KeyframeLoad> ReadKeyframeText(std::string_view text, std::string_view file,
                                      const rig::Skeleton& skeleton) {
  const Result<JsonDocument> json = JsonDocument::Parse(text, file);
  if (!json.ok()) return json.error();
  const JsonValue root = json->root();
  const Result<int> version = CheckKeyframeHeader(root);
  if (!version.ok()) return version.error();
  KeyframeLoad load;
  const Status body = ReadBody(root, *version, file, skeleton, &load);
  if (!body.ok()) return body.error();
  return load;
}

Result<KeyframeLoad> MatchKeyframeJson(const KeyframeJson& keys, const rig::Skeleton& skeleton) {
  KeyframeLoad load;
  const Status body = ReadBody(keys.json.root(), keys.version, keys.json.file(), skeleton, &load);
  if (!body.ok()) return body.error();
  return load;
}

}  // namespace marionette::io
