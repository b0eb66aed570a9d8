// The recovery files that autosave (autosave.h) writes: one per document with unsaved changes, in
// a folder of their own (<state folder>/recovery, io::StateFolder), never over the document. Each
// is a keyframe file of the document's keys, range and IK handles, with its rig named relative to
// the recovery folder, plus a "recovery" member: the document's own file, the playhead and the
// unkeyed pose edit (io::KeyframeRecovery).
#pragma once

#include <chrono>
#include <optional>
#include <string>
#include <vector>

#include "core/base/result.h"
#include "core/edit/editor.h"
#include "core/io/keyframe_file.h"

namespace marionette::edit {

// The recovery folder in `state_folder` ("" when there is none: no recovery).
std::string RecoveryFolder(const std::string& state_folder);

// The recovery file of the document at `document_path` in `folder`:
// <folder>/<document file name without extension>-<16 hex digits>.keys.json, the digits a
// 64-bit FNV-1a hash of the document's absolute path (documents of one name in two folders get
// two files).
std::string RecoveryPath(const std::string& folder, const std::string& document_path);

struct RecoveryEntry {
  std::string path;      // the recovery file
  std::string document;  // the document it keeps (absolute)
  std::chrono::system_clock::time_point written;
  bool newer_than_document = false;  // the document is older, or gone
};

// The recovery files in `folder`, newest first. Files that cannot be read as recovery files are
// left out (and left alone).
std::vector<RecoveryEntry> ListRecoveries(const std::string& folder);

// The recovery file of `document_path`, when there is one newer than the document (what a start
// on that document offers to recover). Reads no file: it compares modification times.
std::optional<RecoveryEntry> PendingRecovery(const std::string& folder,
                                             const std::string& document_path);

// Removes the recovery file of `document_path`, if there is one.
void RemoveRecovery(const std::string& folder, const std::string& document_path);

// What one autosave writes, copied from the editor on its thread (cheap: the keys, not the mesh),
// so the text can be made and written on another.
struct RecoverySnapshot {
  std::string path;  // the recovery file
  io::KeyframeDocument keys;
  rig::Skeleton skeleton;
};

// The editor's document as of now, for the recovery file at `recovery_path`.
RecoverySnapshot SnapshotForRecovery(const Editor& editor, const std::string& recovery_path);

// Writes the snapshot's file (creating its folder), atomically (io::WriteFileAtomic).
Status WriteRecovery(const RecoverySnapshot& snapshot);

}  // namespace marionette::edit
