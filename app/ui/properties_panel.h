// The properties panel: the active bone's name, parent, rotation (three sliders in degrees,
// each dragged as one undo step), limits, IK handle and pin, whether it has a key at the
// playhead; the auto-key switch; and the list of IK handles.
#pragma once

#include <imgui.h>

#include "core/edit/editor.h"

namespace marionette::app {

// Draws the properties window at `pos` with `size` (screen pixels). Dragging a rotation slider
// opens a rotate drag on the editor (BeginRotate when the slider activates, UpdateRotate while it
// changes, CommitDrag when it is released; Esc during the drag cancels it); the other controls
// call single Editor operations. With no bone selected it shows a hint.
void DrawPropertiesPanel(edit::Editor& editor, const ImVec2& pos, const ImVec2& size);

}  // namespace marionette::app
