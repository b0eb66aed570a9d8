// Parts of the keyframe file reader shared by ReadKeyframeRigPath and ReadKeyframeText: the
// format/version check and the rig reference. Internal to core/io.
#pragma once

#include <string>
#include <string_view>

#include "core/base/result.h"
#include "core/io/json_access.h"

namespace marionette::io {

inline constexpr std::string_view kKeyframeFormat = "marionette-keys";
// Version 2 added the IK handles' "chain" and "position_only", version 3 Bézier keys ("bezier"
// and the keys' "handles"), version 4 the bones' "translations" and "scales"; versions 1 to 3
// are still read.
inline constexpr int kKeyframeVersion = 4;
inline constexpr int kOldestKeyframeVersion = 1;

// `root` must be an object with "format": "marionette-keys" and "version" 1 to 4; returns the
// version. Errors name the member ("version: version 5 is not supported (supported: versions 1
// to 4)").
Result<int> CheckKeyframeHeader(const JsonValue& root);

struct KeyframeRigReference {
  std::string path;         // as written: relative to the keyframe file's folder
  std::string fingerprint;  // 16 lowercase hex digits
};

// "rig": {"path": a non-empty string, "fingerprint": 16 lowercase hex digits}.
Result<KeyframeRigReference> ReadKeyframeRigReference(const JsonValue& root);

}  // namespace marionette::io
