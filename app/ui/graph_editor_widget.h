// The graph editor: the timeline's alternative to the dope sheet (the tabs at its top left, or
// Ctrl+Tab). It shows the curves of the selected bones' channels (θ1 red, θ2 green, θ3 blue; time
// along x as on the ruler, degrees up), their keys and the Bézier handles of the segments that
// have them (Catmull-Rom and linear keys show the handles that keep their curve; dragging one
// makes the segment Bézier). The names column lists the bones with a check box per channel
// (visibility) and the Normalise toggle (each curve scaled to −1 … 1).
//
// Mouse, over the curves: a click selects a key or handle (Shift adds or removes), a click on
// empty space clears the selection, a box drag on empty space selects what is inside (Shift
// adds); dragging a selected point moves the selection (keys snapped to frames unless Alt is
// held) as one undo step. The wheel zooms the values about the mouse (Ctrl+wheel zooms time, as
// on the dope sheet); a middle drag pans the values.
// Keys, while the mouse is over it: G moves and S scales the selection (about its middle) with
// the mouse until a click or Enter (Esc or a right click cancels; one undo step), V sets the
// handle type, T the interpolation or an ease preset, A selects every point, Alt+A none, Home
// frames every curve. Quaternion tracks that angle keys represent exactly are shown and edited
// as angles; others are drawn read-only, with a note.
#pragma once

#include <imgui.h>

#include <vector>

#include "core/animation/graph_point.h"
#include "core/edit/editor.h"
#include "core/view/timeline_layout.h"

namespace marionette::app {

// What the graph editor asks of the timeline around it: Home frames the keys' times too.
struct GraphEditorRequest {
  bool frame_time = false;
  double start_seconds = 0.0, end_seconds = 0.0;
};

// Draws the graph editor in the screen rectangle [min, max] (pixels): the names column from min.x
// to layout.x0(), the curves from layout.x0() to max.x, with time placed by `layout`.
GraphEditorRequest DrawGraphEditor(edit::Editor& editor, const view::TimelineLayout& layout,
                                   const ImVec2& min, const ImVec2& max);

// Where the last DrawGraphEditor drew each pickable point (window pixels), for the app report.
struct GraphPointOnScreen {
  animation::GraphPoint point;
  double x = 0.0, y = 0.0;
  bool selected = false;
};
const std::vector<GraphPointOnScreen>& LastGraphOnScreen();

// Whether the mouse was over the graph editor's curves in the last frame: its keys (G, S, V, T,
// A, Home) are then its own, not the application's shortcuts.
bool GraphEditorHovered();

}  // namespace marionette::app
