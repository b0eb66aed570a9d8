// UndoStack: the history of commands, with labels, a saved position for the dirty flag, and a
// memory bound (DESIGN §3).
#pragma once

#include <deque>
#include <memory>
#include <string>
#include <vector>

#include "core/edit/command.h"
#include "core/edit/document.h"

namespace marionette::edit {

class UndoStack {
 public:
  // The history keeps at most `max_steps` commands and about `max_bytes` of their data; the
  // oldest are dropped first (they can no longer be undone).
  explicit UndoStack(size_t max_steps = 1000, size_t max_bytes = 64u << 20);

  // Applies `command` to `document` and records it, discarding anything that could be redone.
  // A null command (nothing changed) records nothing. Returns true when a step was recorded.
  bool Execute(Document* document, std::unique_ptr<Command> command);
  // Records a command whose effect is already in the document (a committed Interaction).
  bool RecordApplied(std::unique_ptr<Command> command);

  bool CanUndo() const { return position_ > first_; }
  bool CanRedo() const { return position_ < first_ + commands_.size(); }
  bool Undo(Document* document);  // false when there is nothing to undo
  bool Redo(Document* document);  // false when there is nothing to redo

  // Labels of the recorded steps, oldest first, and how many of them are applied.
  std::vector<std::string> Labels() const;
  size_t AppliedCount() const { return position_ - first_; }

  // The dirty flag: the document differs from the last save unless the stack stands where it
  // stood at MarkSaved().
  void MarkSaved() { saved_ = position_; }
  // Dirty until the next MarkSaved, wherever the stack goes (a recovered document's state was
  // never saved).
  void MarkUnsaved() { saved_ = static_cast<size_t>(-1); }
  bool IsDirty() const { return position_ != saved_; }
  size_t ByteSize() const { return bytes_; }

 private:
  void Record(std::unique_ptr<Command> command);
  void EnforceLimits();

  std::deque<std::unique_ptr<Command>> commands_;
  size_t first_ = 0;     // absolute index of commands_.front()
  size_t position_ = 0;  // absolute count of applied commands
  size_t saved_ = 0;     // position at the last save
  size_t bytes_ = 0;
  size_t max_steps_;
  size_t max_bytes_;
};

}  // namespace marionette::edit
