// The rectangle a box selection drags out, drawn the same way in the dope sheet and the graph
// editor.
#pragma once

#include "core/view/timeline_layout.h"

namespace marionette::app {

// Draws `box` (screen pixels, corners in any order) on the current window: a translucent fill
// and an edge.
void DrawSelectionBox(const view::ScreenRect& box);

}  // namespace marionette::app
