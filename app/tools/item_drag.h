// One editor drag driven by one item held down, the same way for the rotation sliders, the dope
// sheet's keys and the viewport's tools (ImGui's item lifecycle: activated -> held -> released):
// Begin opens the editor's interaction when the item is activated; each frame the item is held,
// Hold says whether to update it (false after a cancel: the document is back as before the press
// and the item does nothing more until released); End commits it as one undo step on release.
// The phase is a plain value, so a panel without state of its own can keep it in ImGui's storage.
#pragma once

#include <functional>

#include "core/edit/editor.h"

namespace marionette::app {

class ItemDrag {
 public:
  enum class Phase { kIdle = 0, kOpen = 1, kCancelled = 2 };

  ItemDrag() = default;
  explicit ItemDrag(Phase phase) : phase_(phase) {}
  Phase phase() const { return phase_; }
  bool open() const { return phase_ == Phase::kOpen; }

  // Opens the drag with `begin` (for one, [&] { editor.BeginRotate(bone); }) unless the editor is
  // already dragging; returns whether it opened.
  bool Begin(edit::Editor& editor, const std::function<void()>& begin);
  // The item is held this frame: cancels an open drag when `cancel`, and notices one closed
  // elsewhere (a global Esc). True while the caller should update the drag.
  bool Hold(edit::Editor& editor, bool cancel);
  // The item was released: an open drag is committed (one undo step); back to idle.
  void End(edit::Editor& editor);

 private:
  Phase phase_ = Phase::kIdle;
};

// The cancel gesture of every drag: Esc pressed this frame, or a right click.
bool DragCancelPressed();

}  // namespace marionette::app
