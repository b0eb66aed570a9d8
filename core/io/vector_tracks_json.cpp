#include "core/io/vector_tracks_json.h"

#include <algorithm>
#include <string>

#include "core/base/format_number.h"

namespace marionette::io {
namespace {

using animation::Interpolation;

void WriteKey(const animation::VectorKey& key, JsonWriter* json) {
  json->BeginObject().Key("t").Number(key.time).Key("v").Vec3(key.value);
  if (key.interpolation == Interpolation::kCubicSpline) {
    json->Key("in").Vec3(key.in_tangent).Key("out").Vec3(key.out_tangent);
  }
  json->Key("interpolation").String(animation::InterpolationName(key.interpolation));
  json->EndObject();
}

Result<Vec3> VectorMember(const JsonValue& value, std::string_view name) {
  Result<JsonValue> member = value.Get(name);
  if (!member.ok()) return member.error();
  return member->Vector3();
}

Status ReadInterpolation(const JsonValue& value, animation::VectorKey* key) {
  Result<JsonValue> member = value.Get("interpolation");
  if (!member.ok()) return member.error();
  Result<std::string> name = member->String();
  if (!name.ok()) return name.error();
  if (animation::ParseInterpolation(*name, &key->interpolation) &&
      key->interpolation != Interpolation::kBezier) {
    return Status::Ok();
  }
  return member->ErrorAt("unknown interpolation \"" + *name +
                         "\" (expected \"catmull-rom\", \"linear\", \"step\" or "
                         "\"cubic-spline\")");
}

Result<animation::VectorKey> ReadKey(const JsonValue& value) {
  animation::VectorKey key;
  Result<JsonValue> t = value.Get("t");
  if (!t.ok()) return t.error();
  Result<double> time = t->Number();
  if (!time.ok()) return time.error();
  if (*time < 0) return t->ErrorAt("negative time " + FormatNumber(*time));
  key.time = *time;
  const Status interpolation = ReadInterpolation(value, &key);
  if (!interpolation.ok()) return interpolation.error();
  Result<Vec3> v = VectorMember(value, "v");
  if (!v.ok()) return v.error();
  key.value = *v;
  if (key.interpolation != Interpolation::kCubicSpline) return key;
  Result<Vec3> in = VectorMember(value, "in");
  if (!in.ok()) return in.error();
  Result<Vec3> out = VectorMember(value, "out");
  if (!out.ok()) return out.error();
  key.in_tangent = *in;
  key.out_tangent = *out;
  return key;
}

}  // namespace

void WriteVectorTracks(std::string_view member, const std::vector<animation::VectorTrack>& tracks,
                       const rig::Skeleton& skeleton, JsonWriter* json) {
  std::vector<const animation::VectorTrack*> kept;
  for (const animation::VectorTrack& track : tracks) {
    if (!track.keys.empty()) kept.push_back(&track);
  }
  if (kept.empty()) return;
  std::stable_sort(kept.begin(), kept.end(),
                   [](const auto* a, const auto* b) { return a->bone < b->bone; });
  json->NewLine(1).Key(member).BeginArray();
  for (const animation::VectorTrack* track : kept) {
    json->NewLine(2).BeginObject().Key("bone").String(skeleton.bone(track->bone).name);
    json->Key("keys").BeginArray();
    for (const animation::VectorKey& key : track->keys) {
      json->NewLine(4);
      WriteKey(key, json);
    }
    json->EndArray().EndObject();
  }
  json->EndArray();
}

Result<std::vector<animation::VectorKey>> ReadVectorKeys(const JsonValue& track) {
  Result<JsonValue> keys_value = track.Get("keys");
  if (!keys_value.ok()) return keys_value.error();
  Result<std::vector<JsonValue>> elements = keys_value->Elements();
  if (!elements.ok()) return elements.error();
  std::vector<animation::VectorKey> keys;
  for (const JsonValue& element : *elements) {
    Result<animation::VectorKey> key = ReadKey(element);
    if (!key.ok()) return key.error();
    if (!keys.empty() && !(key->time > keys.back().time)) {
      return element.Get("t")->ErrorAt("key times must be strictly increasing (" +
                                       FormatNumber(key->time) + " after " +
                                       FormatNumber(keys.back().time) + ")");
    }
    keys.push_back(*key);
  }
  return keys;
}

}  // namespace marionette::io
