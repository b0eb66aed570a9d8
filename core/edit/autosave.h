// Autosave: while the editor's document has unsaved changes, its recovery file
// (recovery_store.h) is written every `interval` seconds, so a crash, a kill or a power cut loses
// at most that much work. The editor's thread only copies the keys (SnapshotForRecovery, tens of
// microseconds at the default character's size: docs/PERFORMANCE.md); the text is made and
// written, atomically and flushed to disk, on a thread of its own. A document that is clean again
// (saved, or undone back to its saved state) has no recovery file.
#pragma once

#include <chrono>
#include <cstdint>
#include <mutex>
#include <string>
#include <thread>

#include "core/edit/editor.h"

namespace marionette::edit {

struct AutosaveStats {
  int writes = 0;              // recovery files written
  double last_stall_ms = 0.0;  // the editor thread's share of the last write (the snapshot)
  double max_stall_ms = 0.0;
  std::string last_path;  // the last recovery file written ("" = none yet)
  std::chrono::system_clock::time_point last_written;  // when it was written
  std::string last_error;                              // the last write's error ("" = it succeeded)
};

class Autosave {
 public:
  // Writes into `folder` (RecoveryFolder; "" = autosave off) every `interval_seconds` (0 = off).
  Autosave(std::string folder, double interval_seconds);
  ~Autosave();  // waits for a write in progress
  Autosave(const Autosave&) = delete;
  Autosave& operator=(const Autosave&) = delete;

  // Called once a frame on the editor's thread with a steady clock's time in seconds. Starts a
  // write when the document has unsaved changes, has changed since the last write, `interval`
  // has passed since the last write (or since construction), and no write is in progress. Removes
  // this document's recovery file once it is clean again. True when it started a write.
  bool Tick(const Editor& editor, double now_seconds);

  // The document at `document_path` was saved or deliberately closed (quit or open without
  // saving): its recovery file goes, after any write in progress.
  void Forget(const std::string& document_path);

  // Removes the recovery file this wrote, if any (after any write in progress).
  void ForgetWritten();

  // Waits for a write in progress.
  void Wait();

  bool enabled() const { return !folder_.empty() && interval_ > 0; }
  const std::string& folder() const { return folder_; }
  AutosaveStats stats() const;

 private:
  void Write(const Editor& editor);

  std::string folder_;
  double interval_;
  double last_write_ = -1.0;       // seconds; < 0 = not yet (set by the first Tick)
  uint64_t written_revision_ = 0;  // the document revision last written (0 = none)
  std::string written_document_;   // the document whose recovery file this wrote
  std::thread writer_;
  mutable std::mutex mutex_;  // guards stats_ (the writer sets the outcome)
  AutosaveStats stats_;
  bool writing_ = false;  // guarded by mutex_
};

}  // namespace marionette::edit
