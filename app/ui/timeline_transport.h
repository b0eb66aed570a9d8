// The timeline's transport row: jumps, play/pause, loop, the current frame, fps and range, and a
// clip picker when the document has several clips.
#pragma once

#include "core/edit/editor.h"

namespace marionette::app {

// Draws the row at the cursor of the current window. Moves the playhead only through
// Editor::SetPlayhead (which discards an unkeyed pose edit) and play state through the timeline.
void DrawTimelineTransport(edit::Editor& editor);

}  // namespace marionette::app
