// The status bar along the window's bottom: frame time, the last IK solve, the skinning (with
// DQS's warning when bones scale or shear), the file and whether it has unsaved changes.
#pragma once

#include "app/ui/viewport.h"
#include "core/edit/editor.h"

namespace marionette::app {

// Draws it at window pixels (0, y), `width` by `height`; `frame_ms` is the smoothed frame time.
void DrawStatusBar(const edit::Editor& editor, const Viewport& viewport, double frame_ms, float y,
                   float width, float height);

}  // namespace marionette::app
