// Parts of the keyframe file reader shared by ReadKeyframeRigPath and ReadKeyframeText: the
// format/version check and the rig reference. Internal to core/io.
#pragma once

#include <optional>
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

// Which of a rig file's clips or skins (version 4's "clip" and "skin"): its index in the file and
// its name.
struct KeyframeChoice {
  int index = 0;
  std::string name;
  bool operator==(const KeyframeChoice&) const = default;
};

// The optional `member` ("clip" or "skin") of `root`: {"index": an integer ≥ 0, "name": a
// string}; nothing when absent. Errors name the place ("clip.index: must be ≥ 0 (got -1)").
Result<std::optional<KeyframeChoice>> ReadKeyframeChoice(const JsonValue& root,
                                                         std::string_view member);

struct KeyframeRigReference {
  std::string path;         // as written: relative to the keyframe file's folder
  std::string fingerprint;  // 16 lowercase hex digits
};

// "rig": {"path": a non-empty string, "fingerprint": 16 lowercase hex digits}.
Result<KeyframeRigReference> ReadKeyframeRigReference(const JsonValue& root);

}  // namespace marionette::io
