// The outliner: the skeleton's bones as a tree. A click selects a bone, Ctrl+click adds it to or
// removes it from the selection; markers show IK handles (and pins) and bones with keys.
#pragma once

#include <imgui.h>

#include "core/edit/editor.h"

namespace marionette::app {

// Draws the outliner window at `pos` with `size` (screen pixels). Changes only the editor's
// bone selection (the active bone is kept last). When the active bone changes, its ancestors
// are opened and it is scrolled into view.
void DrawOutlinerPanel(edit::Editor& editor, const ImVec2& pos, const ImVec2& size);

// The parent of the active bone; -1 when no bone is selected or the active bone is a root.
int ParentOfSelection(const edit::Editor& editor);
// The first child (lowest index) of the active bone; -1 when no bone is selected or it has none.
int FirstChildOfSelection(const edit::Editor& editor);

}  // namespace marionette::app
