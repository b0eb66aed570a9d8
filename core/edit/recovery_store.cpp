#include "core/edit/recovery_store.h"

#include <algorithm>
#include <cstdio>
#include <filesystem>

#include "core/base/fnv1a.h"
#include "core/io/json_access.h"
#include "core/io/keyframe_recovery.h"
#include "core/io/write_file_atomic.h"

namespace marionette::edit {
namespace {

namespace fs = std::filesystem;

std::string Absolute(const std::string& path) {
  std::error_code error;
  const fs::path absolute = fs::absolute(path, error);
  return (error ? fs::path(path) : absolute).lexically_normal().string();
}

// The modification time of `path`, or nullopt when it cannot be read (no such file).
std::optional<fs::file_time_type> Modified(const std::string& path) {
  std::error_code error;
  const fs::file_time_type time = fs::last_write_time(path, error);
  if (error) return std::nullopt;
  return time;
}

std::chrono::system_clock::time_point SystemTime(fs::file_time_type time) {
  return std::chrono::time_point_cast<std::chrono::system_clock::duration>(
      std::chrono::file_clock::to_sys(time));
}

// The entry for the recovery file at `path` written at `written`, keeping `document`.
RecoveryEntry Entry(const std::string& path, const std::string& document,
                    fs::file_time_type written) {
  const std::optional<fs::file_time_type> saved = Modified(document);
  return {path, document, SystemTime(written), !saved || *saved < written};
}

// The document a recovery file keeps, or nullopt when it is not a readable recovery file.
std::optional<std::string> KeptDocument(const std::string& path) {
  const Result<io::JsonDocument> json = io::JsonDocument::Read(path);
  if (!json.ok()) return std::nullopt;
  const std::optional<io::JsonValue> recovery = json->root().Find("recovery");
  if (!recovery) return std::nullopt;
  const Result<io::JsonValue> document = recovery->Get("document");
  if (!document.ok()) return std::nullopt;
  Result<std::string> text = document->String();
  if (!text.ok()) return std::nullopt;
  return std::move(text).value();
}

}  // namespace

std::string RecoveryFolder(const std::string& state_folder) {
  return state_folder.empty() ? "" : (fs::path(state_folder) / "recovery").string();
}

std::string RecoveryPath(const std::string& folder, const std::string& document_path) {
  std::string name = fs::path(document_path).filename().string();
  if (name.ends_with(".keys.json")) name.resize(name.size() - 10);
  name = fs::path(name).stem().string();
  char hex[17];
  std::snprintf(hex, sizeof(hex), "%016llx",
                static_cast<unsigned long long>(Fnv1a(Absolute(document_path))));
  return (fs::path(folder) / (name + "-" + hex + ".keys.json")).string();
}

std::vector<RecoveryEntry> ListRecoveries(const std::string& folder) {
  std::vector<RecoveryEntry> entries;
  std::error_code error;
  for (const fs::directory_entry& file : fs::directory_iterator(folder, error)) {
    const std::string path = file.path().string();
    if (!path.ends_with(".keys.json")) continue;
    const std::optional<fs::file_time_type> written = Modified(path);
    const std::optional<std::string> document = KeptDocument(path);
    if (written && document) entries.push_back(Entry(path, *document, *written));
  }
  std::sort(entries.begin(), entries.end(),
            [](const RecoveryEntry& a, const RecoveryEntry& b) { return a.written > b.written; });
  return entries;
}

std::optional<RecoveryEntry> PendingRecovery(const std::string& folder,
                                             const std::string& document_path) {
  if (folder.empty()) return std::nullopt;
  const std::string path = RecoveryPath(folder, document_path);
  const std::optional<fs::file_time_type> written = Modified(path);
  if (!written) return std::nullopt;
  RecoveryEntry entry = Entry(path, Absolute(document_path), *written);
  if (!entry.newer_than_document) return std::nullopt;
  return entry;
}

void RemoveRecovery(const std::string& folder, const std::string& document_path) {
  if (folder.empty()) return;
  std::error_code error;
  fs::remove(RecoveryPath(folder, document_path), error);
}

RecoverySnapshot SnapshotForRecovery(const Editor& editor, const std::string& recovery_path) {
  const Document& document = editor.document();
  RecoverySnapshot snapshot;
  snapshot.path = recovery_path;
  const fs::path folder = fs::absolute(recovery_path).parent_path();
  snapshot.keys.rig_path =
      fs::absolute(document.rig_path()).lexically_relative(folder).generic_string();
  snapshot.keys.range = document.state().range;
  snapshot.keys.clip = document.state().clip;
  snapshot.keys.handles = document.state().handles;
  snapshot.keys.recovery =
      io::KeyframeRecovery{Absolute(document.path()), document.state().clip.name,
                           editor.timeline().playhead(), document.state().pose_override};
  snapshot.skeleton = document.rig().skeleton;
  return snapshot;
}

Status WriteRecovery(const RecoverySnapshot& snapshot) {
  std::error_code error;
  fs::create_directories(fs::path(snapshot.path).parent_path(), error);
  return io::WriteFileAtomic(snapshot.path,
                             io::WriteKeyframeText(snapshot.keys, snapshot.skeleton));
}

}  // namespace marionette::edit
