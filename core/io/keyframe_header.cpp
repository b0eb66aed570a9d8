#include "core/io/keyframe_header.h"

#include <algorithm>

#include "core/io/json_writer.h"

namespace marionette::io {
namespace {

// The string member `key` of `object`, or the error naming it.
Result<std::string> StringMember(const JsonValue& object, std::string_view key) {
  Result<JsonValue> member = object.Get(key);
  if (!member.ok()) return member.error();
  return member->String();
}

bool IsFingerprint(const std::string& text) {
  return text.size() == 16 && std::all_of(text.begin(), text.end(), [](char c) {
           return (c >= '0' && c <= '9') || (c >= 'a' && c <= 'f');
         });
}

}  // namespace

Result<int> CheckKeyframeHeader(const JsonValue& root) {
  if (!root.IsObject()) {
    return root.ErrorAt("expected an object with \"format\": \"marionette-keys\" (got " +
                        std::string(root.TypeName()) + ")");
  }
  const Result<std::string> format = StringMember(root, "format");
  if (!format.ok()) return format.error();
  if (*format != kKeyframeFormat) {
    return root.Get("format")->ErrorAt(JsonString(*format) +
                                       " is not a keyframe file (expected \"marionette-keys\")");
  }
  Result<JsonValue> version_value = root.Get("version");
  if (!version_value.ok()) return version_value.error();
  const Result<int> version = version_value->Int();
  if (!version.ok()) return version.error();
  if (*version < kOldestKeyframeVersion || *version > kKeyframeVersion) {
    return version_value->ErrorAt(
        "version " + std::to_string(*version) + " is not supported (supported: versions " +
        std::to_string(kOldestKeyframeVersion) + " to " + std::to_string(kKeyframeVersion) + ")");
  }
  return *version;
}

Result<std::optional<KeyframeChoice>> ReadKeyframeChoice(const JsonValue& root,
                                                         std::string_view member) {
  const std::optional<JsonValue> value = root.Find(member);
  if (!value) return std::optional<KeyframeChoice>();
  Result<JsonValue> index_value = value->Get("index");
  if (!index_value.ok()) return index_value.error();
  Result<int> index = index_value->Int();
  if (!index.ok()) return index.error();
  if (*index < 0) {
    return index_value->ErrorAt("must be ≥ 0 (got " + std::to_string(*index) + ")");
  }
  Result<std::string> name = StringMember(*value, "name");
  if (!name.ok()) return name.error();
  return std::optional<KeyframeChoice>(KeyframeChoice{*index, std::move(name).value()});
}

Result<KeyframeRigReference> ReadKeyframeRigReference(const JsonValue& root) {
  Result<JsonValue> rig = root.Get("rig");
  if (!rig.ok()) return rig.error();
  KeyframeRigReference reference;
  Result<std::string> path = StringMember(*rig, "path");
  if (!path.ok()) return path.error();
  if (path->empty()) return rig->Get("path")->ErrorAt("empty path");
  Result<std::string> fingerprint = StringMember(*rig, "fingerprint");
  if (!fingerprint.ok()) return fingerprint.error();
  if (!IsFingerprint(*fingerprint)) {
    return rig->Get("fingerprint")
        ->ErrorAt(JsonString(*fingerprint) + " is not 16 lowercase hex digits");
  }
  reference.path = std::move(path).value();
  reference.fingerprint = std::move(fingerprint).value();
  return reference;
}

}  // namespace marionette::io
