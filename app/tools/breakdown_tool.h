// The breakdown slider (Shift+E, Blender's breakdowner): the selected bones (all without a
// selection) blend between their keys before and after the playhead as the mouse moves left and
// right: 50 % where the mode began, 0 % and 100 % kBreakdownPixels / 2 to either side, and up to
// 50 % of overshoot beyond (edit::Editor::UpdateBreakdown). A click or Enter applies it (keyed at
// the playhead when auto-key is on), as does releasing E after moving the mouse while it was
// held; Esc or a right click cancels. One undo step.
#pragma once

#include <imgui.h>

#include <string>

#include "core/edit/editor.h"

namespace marionette::app {

class BreakdownTool {
 public:
  // Pixels of mouse travel from 0 % to 100 %.
  static constexpr float kBreakdownPixels = 400.0F;

  bool active() const { return active_; }
  // Opens the editor's breakdown at the mouse position `mouse` (window pixels), unless the
  // editor is already dragging.
  void Start(edit::Editor& editor, const ImVec2& mouse);
  // One frame while active: the factor from the mouse, then apply or cancel as above.
  void Frame(edit::Editor& editor);
  // The blend now: 0 = the previous key's pose, 1 = the next key's.
  double factor() const { return factor_; }
  // "Breakdown 62 %: click or Enter applies, Esc cancels".
  std::string Hint() const;

 private:
  void Close();
  bool active_ = false;
  bool e_held_ = true;  // E still down since Shift+E
  bool moved_ = false;
  ImVec2 start_;
  double factor_ = 0.5;
};

}  // namespace marionette::app
