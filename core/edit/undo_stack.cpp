#include "core/edit/undo_stack.h"

namespace marionette::edit {

UndoStack::UndoStack(size_t max_steps, size_t max_bytes)
    : max_steps_(max_steps), max_bytes_(max_bytes) {}

bool UndoStack::Execute(Document* document, std::unique_ptr<Command> command) {
  if (!command) return false;
  command->Apply(&document->mutable_state());
  Record(std::move(command));
  return true;
}

bool UndoStack::RecordApplied(std::unique_ptr<Command> command) {
  if (!command) return false;
  Record(std::move(command));
  return true;
}

void UndoStack::Record(std::unique_ptr<Command> command) {
  while (CanRedo()) {
    bytes_ -= commands_.back()->ByteSize();
    commands_.pop_back();
  }
  if (saved_ > position_) saved_ = static_cast<size_t>(-1);  // the saved state can't come back
  bytes_ += command->ByteSize();
  commands_.push_back(std::move(command));
  ++position_;
  EnforceLimits();
}

void UndoStack::EnforceLimits() {
  while (commands_.size() > 1 && (commands_.size() > max_steps_ || bytes_ > max_bytes_)) {
    bytes_ -= commands_.front()->ByteSize();
    commands_.pop_front();
    ++first_;
  }
}

bool UndoStack::Undo(Document* document) {
  if (!CanUndo()) return false;
  --position_;
  commands_[position_ - first_]->Revert(&document->mutable_state());
  return true;
}

bool UndoStack::Redo(Document* document) {
  if (!CanRedo()) return false;
  commands_[position_ - first_]->Apply(&document->mutable_state());
  ++position_;
  return true;
}

std::vector<std::string> UndoStack::Labels() const {
  std::vector<std::string> labels;
  for (const auto& command : commands_) labels.push_back(command->label());
  return labels;
}

}  // namespace marionette::edit
