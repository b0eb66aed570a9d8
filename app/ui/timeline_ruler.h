// The timeline's ruler and playhead. The ruler shows frame numbers with ticks spaced for the
// zoom (labels never overlap) over the playback range; a click or drag in it scrubs: the
// playhead goes to the whole frame under the mouse (Editor::SetPlayhead).
#pragma once

#include <imgui.h>

#include "core/edit/editor.h"
#include "core/view/timeline_layout.h"

namespace marionette::app {

// Draws the ruler in the screen rectangle [min, max] (pixels), the time area of `layout`, and
// handles scrubbing there.
void DrawTimelineRuler(edit::Editor& editor, const view::TimelineLayout& layout, const ImVec2& min,
                       const ImVec2& max);

// Draws the playhead as a vertical line from y = top to y = bottom (screen pixels) with a
// handle showing its frame in the ruler, y in [top, ruler_bottom]; nothing when out of view.
void DrawPlayhead(const edit::Editor& editor, const view::TimelineLayout& layout, float top,
                  float ruler_bottom, float bottom);

}  // namespace marionette::app
