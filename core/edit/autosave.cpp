#include "core/edit/autosave.h"

#include <algorithm>
#include <utility>

#include "core/edit/recovery_store.h"

namespace marionette::edit {

Autosave::Autosave(std::string folder, double interval_seconds)
    : folder_(std::move(folder)), interval_(interval_seconds) {}

Autosave::~Autosave() { Wait(); }

void Autosave::Wait() {
  if (writer_.joinable()) writer_.join();
}

AutosaveStats Autosave::stats() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return stats_;
}

bool Autosave::Tick(const Editor& editor, double now_seconds) {
  if (!enabled()) return false;
  if (last_write_ < 0) last_write_ = now_seconds;
  if (!editor.dirty()) {
    ForgetWritten();
    return false;
  }
  if (editor.document().revision() == written_revision_) return false;
  if (now_seconds - last_write_ < interval_) return false;
  {
    std::lock_guard<std::mutex> lock(mutex_);
    if (writing_) return false;
  }
  last_write_ = now_seconds;
  Write(editor);
  return true;
}

void Autosave::Write(const Editor& editor) {
  Wait();  // the previous writer has finished (writing_ is false): join it
  const auto start = std::chrono::steady_clock::now();
  if (!written_document_.empty() && written_document_ != editor.document().path()) {
    RemoveRecovery(folder_, written_document_);  // the document has a new file (Save As)
  }
  RecoverySnapshot snapshot =
      SnapshotForRecovery(editor, RecoveryPath(folder_, editor.document().path()));
  written_revision_ = editor.document().revision();
  written_document_ = editor.document().path();
  {
    std::lock_guard<std::mutex> lock(mutex_);
    writing_ = true;
  }
  writer_ = std::thread([this, snapshot = std::move(snapshot)] {
    const Status written = WriteRecovery(snapshot);
    std::lock_guard<std::mutex> lock(mutex_);
    writing_ = false;
    ++stats_.writes;
    stats_.last_path = snapshot.path;
    stats_.last_written = std::chrono::system_clock::now();
    stats_.last_error = written.ok() ? "" : written.error().message;
  });
  const double stall_ms =
      std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
  std::lock_guard<std::mutex> lock(mutex_);
  stats_.last_stall_ms = stall_ms;
  stats_.max_stall_ms = std::max(stats_.max_stall_ms, stall_ms);
}

void Autosave::Forget(const std::string& document_path) {
  if (document_path == written_document_) {
    ForgetWritten();
    return;
  }
  Wait();
  RemoveRecovery(folder_, document_path);
}

void Autosave::ForgetWritten() {
  if (written_document_.empty()) return;
  Wait();
  RemoveRecovery(folder_, written_document_);
  written_document_.clear();
  written_revision_ = 0;
}

}  // namespace marionette::edit
