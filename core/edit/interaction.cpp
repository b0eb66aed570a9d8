#include "core/edit/interaction.h"

#include <cassert>

namespace marionette::edit {

Interaction::Interaction(Document* document, std::string label)
    : document_(document), label_(std::move(label)), before_(document->state()) {}

void Interaction::Update(const std::function<void(DocumentState*)>& edit) {
  assert(open_ && "Update on a closed interaction");
  DocumentState state = before_;
  edit(&state);
  document_->mutable_state() = std::move(state);
}

bool Interaction::Commit(UndoStack* stack) {
  assert(open_ && "Commit on a closed interaction");
  open_ = false;
  return stack->RecordApplied(Command::FromStates(label_, before_, document_->state()));
}

void Interaction::Cancel() {
  assert(open_ && "Cancel on a closed interaction");
  open_ = false;
  document_->mutable_state() = before_;
}

}  // namespace marionette::edit
