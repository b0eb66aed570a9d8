// The timeline panel: the transport row, the ruler with the playhead, and the dope sheet.
#pragma once

#include <imgui.h>

#include "core/edit/editor.h"

namespace marionette::app {

// Draws the timeline window at `pos` with `size` (screen pixels), without a title bar.
//
// Transport: jump to start / previous key / next key / end, play/pause, loop, the current frame
// (Enter or the +/- buttons move the playhead), fps and the frame range. Ruler: a click or drag
// scrubs to the whole frame under the mouse. Dope sheet: see dope_sheet_widget.h.
//
// While the mouse is over the panel: the wheel scrolls the dope sheet's rows, Ctrl+wheel zooms
// time around the mouse, Shift+wheel (or a horizontal wheel) pans time; Delete or X (without
// Ctrl, Alt or Super, and no text field active) deletes the selected keys. During a key drag, Esc
// or a right click cancels it. The zoom, pan and row scroll are view state kept in the window's
// ImGui storage; the view fits the playback range on first use and whenever the range changes.
//
// *graph_editor picks what fills the panel below the ruler: the dope sheet (false) or the graph
// editor (true, graph_editor_widget.h); the "Dope Sheet" and "Graph" tabs at the top left switch
// it, as Ctrl+Tab does (the application's shortcut). The graph editor's Home also fits the time
// to its keys.
void DrawTimelinePanel(edit::Editor& editor, const ImVec2& pos, const ImVec2& size,
                       bool* graph_editor);

// Where the last DrawTimelinePanel drew the ruler (window pixels), for tests that scrub with real
// input: frame f is at x = frame0_x + f · pixels_per_frame, at height y.
struct RulerOnScreen {
  double y = 0, frame0_x = 0, pixels_per_frame = 0;
};
RulerOnScreen LastRulerOnScreen();

}  // namespace marionette::app
