// The timeline's dope sheet: a summary row with every key time, then one row per keyed bone,
// bone names at the left and key diamonds at their times (selected keys highlighted).
//
// Mouse, in the time area: a click on a key selects it (Shift+click adds it; a click on a key
// already selected keeps the selection for a drag and selects only that key when released
// without moving); a click on empty space clears the key selection; a box drag on empty space
// selects the keys inside (Shift adds); dragging a selected key moves all selected keys as one
// undo step (BeginMoveKeys, UpdateMoveKeys snapped to frames unless Alt is held, CommitDrag on
// release; Esc or a right click during the drag cancels it). A click on a bone's name selects
// the bone.
#pragma once

#include <imgui.h>

#include "core/edit/editor.h"
#include "core/view/timeline_layout.h"

namespace marionette::app {

// Draws the dope sheet of the editor's clip (view::BuildDopeSheet) with its rows placed by
// `layout` (SetRows done) in the screen rectangle from `min` to `max` (pixels): names from min.x
// to layout.x0(), times from layout.x0() to max.x.
void DrawDopeSheet(edit::Editor& editor, const view::TimelineLayout& layout, const ImVec2& min,
                   const ImVec2& max);

}  // namespace marionette::app
