// Interaction: one mouse drag as one undo step (DESIGN §3). Begin stores the before-state;
// Update previews by editing the document directly (no undo entry); Commit records exactly one
// step (none when nothing changed); Cancel restores the before-state.
#pragma once

#include <functional>
#include <string>

#include "core/edit/document.h"
#include "core/edit/undo_stack.h"

namespace marionette::edit {

class Interaction {
 public:
  // Begins a drag on `document` (which must outlive the interaction), labelled for the history.
  Interaction(Document* document, std::string label);

  // Sets the document to the before-state changed by `edit`: each update starts again from the
  // before-state, so a drag's updates never accumulate error.
  void Update(const std::function<void(DocumentState*)>& edit);

  // Records the whole change as one step; returns whether one was recorded. The interaction is
  // then closed.
  bool Commit(UndoStack* stack);
  // Restores the before-state; the interaction is then closed.
  void Cancel();

  bool open() const { return open_; }
  const DocumentState& before() const { return before_; }

 private:
  Document* document_;
  std::string label_;
  DocumentState before_;
  bool open_ = true;
};

}  // namespace marionette::edit
