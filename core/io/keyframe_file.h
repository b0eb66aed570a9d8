// The keyframe file, "marionette-keys" version 2: a rig reference, fps and range, tracks by bone
// name, and the IK handle set-up. See docs/KEYFRAME_FILE.md.
#pragma once

#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "core/animation/time_range.h"
#include "core/animation/track.h"
#include "core/base/result.h"
#include "core/io/json_access.h"
#include "core/io/keyframe_header.h"
#include "core/io/keyframe_recovery.h"
#include "core/rig/ik_handle_setup.h"
#include "core/rig/skeleton.h"

namespace marionette::io {

// What a keyframe file holds, with bones as indices of the rig it was matched to.
struct KeyframeDocument {
  std::string rig_path;  // the rig file, relative to the keyframe file's folder
  animation::TimeRange range;
  animation::Clip clip;  // tracks by skeleton index, keys in seconds and degrees
  std::vector<rig::IkHandleSetup> handles;
  // Version 4: which of the rig file's clips `clip` is and which skin the rig was made of, by
  // index and name (nothing: the first of each, as files that do not say).
  std::optional<KeyframeChoice> clip_choice, skin_choice;
  // Version 4: the rig file's other clips that were edited, by their index in the file (the rest
  // are the rig file's own).
  std::vector<std::pair<int, animation::Clip>> other_clips;
  // Recovery files only (written last; keyframe_recovery.h): the document the file keeps. Reading
  // a keyframe file leaves it empty.
  std::optional<KeyframeRecovery> recovery;
};

// A stable fingerprint of a skeleton: 16 lowercase hex digits of a 64-bit FNV-1a hash over, per
// bone in skeleton order: name, '\0', parent index as decimal text, '\0', the 12 numbers of
// rest_T's top 3 rows (row-major, each as its 17-digit FormatNumber text, joined by ','), '\0'.
std::string SkeletonFingerprint(const rig::Skeleton& skeleton);

// The file's text for `document` on `skeleton` (bones written by name, the fingerprint of
// `skeleton`). Deterministic: the same document gives the same bytes; numbers have 17 significant
// digits; tracks in skeleton order, keys in time order, tracks without keys left out; ends with a
// newline. Programmer mistakes (asserted): bone indices outside the skeleton, two tracks or two
// handles for one bone, equal key times, non-finite numbers.
std::string WriteKeyframeText(const KeyframeDocument& document, const rig::Skeleton& skeleton);

struct KeyframeLoad {
  KeyframeDocument document;
  bool fingerprint_matches = true;
  std::vector<std::string> warnings;  // e.g. tracks whose bone the rig does not have
};

// Whether `path` names a keyframe file: its name ends in ".keys.json", or it is a ".json" file
// whose top-level "format" is "marionette-keys". False for files that cannot be read or parsed.
bool IsKeyframeFile(const std::string& path);
// Whether parsed JSON is a keyframe file's: its top-level "format" is "marionette-keys".
bool HasKeyframeFormat(const JsonDocument& json);

// The rig path a keyframe file names, resolved against the file's folder (to load that rig
// before ReadKeyframeText). Checks the format and version first. Errors name the file and JSON
// path ("walk.keys.json: rig.path: rig file \"../arm.json\" not found (looked for /x/arm.json)").
Result<std::string> ReadKeyframeRigPath(const std::string& path);

// Parses a keyframe file's text and matches it to `skeleton` by bone names. Validates
// everything and names the JSON path of the first problem ("tracks[3].keys[2].t: not a
// number"). A fingerprint that differs is not an error: tracks are matched by name and the
// warnings say which bones did not match. A bone the rig lacks is an error when the fingerprint
// matches (the file contradicts itself). `file` is the name used in messages; the clip is named
// after it without ".keys.json" (or its extension). The rules: docs/KEYFRAME_FILE.md.
Result<KeyframeLoad> ReadKeyframeText(std::string_view text, std::string_view file,
                                      const rig::Skeleton& skeleton);

// A keyframe file parsed once, before its rig is read: the header checked and the rig file it
// names found.
struct KeyframeJson {
  JsonDocument json;
  int version = 0;
  std::string rig_path;  // rig.path resolved against the keyframe file's folder
};

// Reads and parses the keyframe file at `path` (errors as ReadKeyframeRigPath's).
Result<KeyframeJson> ReadKeyframeJson(const std::string& path);
// The same for JSON already parsed from `path`.
Result<KeyframeJson> KeyframeJsonFrom(JsonDocument json, const std::string& path);
// The parsed file matched to `skeleton`, as ReadKeyframeText does.
Result<KeyframeLoad> MatchKeyframeJson(const KeyframeJson& keys, const rig::Skeleton& skeleton);

// Reads and parses the file at `path`.
Result<KeyframeLoad> ReadKeyframeFile(const std::string& path, const rig::Skeleton& skeleton);

// Writes the file atomically (temporary file in the same folder, flush, rename). On failure the
// old file at `path` is unchanged and the error says why ("walk.keys.json: write failed: No
// space left on device").
Status SaveKeyframeFile(const std::string& path, const KeyframeDocument& document,
                        const rig::Skeleton& skeleton);

}  // namespace marionette::io
