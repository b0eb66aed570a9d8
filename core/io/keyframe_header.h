// Parts of the keyframe file reader shared by ReadKeyframeRigPath and ReadKeyframeText: the
// format/version check and the rig reference. Internal to core/io.
#pragma once

#include <string>
#include <string_view>

#include "core/base/result.h"
#include "core/io/json_access.h"

namespace marionette::io {

inline constexpr std::string_view kKeyframeFormat = "marionette-keys";
inline constexpr int kKeyframeVersion = 1;

// `root` must be an object with "format": "marionette-keys" and "version": 1. Errors name the
// member ("version: version 2 is not supported (supported: version 1)").
Status CheckKeyframeHeader(const JsonValue& root);

struct KeyframeRigReference {
  std::string path;         // as written: relative to the keyframe file's folder
  std::string fingerprint;  // 16 lowercase hex digits
};

// "rig": {"path": a non-empty string, "fingerprint": 16 lowercase hex digits}.
Result<KeyframeRigReference> ReadKeyframeRigReference(const JsonValue& root);

}  // namespace marionette::io
