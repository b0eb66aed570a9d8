// The graph editor's model of one frame (which curves and points it shows) and its view state
// and input: selection, drags, the G and S modes, the V and T menus, Home. Used by
// graph_editor_widget.cpp, which draws what these say (see graph_editor_widget.h for the
// gestures).
#pragma once

#include <imgui.h>

#include <map>
#include <string>
#include <utility>
#include <vector>

#include "app/ui/graph_editor_widget.h"
#include "core/view/graph_layout.h"

namespace marionette::app {

// One drawn curve: a channel of a track of the display clip (which must outlive it).
struct GraphCurve {
  const animation::Track* track = nullptr;
  int channel = 0;
  view::ChannelNormalisation normalisation;  // the identity unless Normalise is on
  bool read_only = false;                    // a quaternion track angles cannot represent
};

// What the graph editor shows this frame, in curve space (seconds, degrees).
struct GraphScene {
  std::vector<view::GraphItem> items;                      // pickable keys and handles
  std::vector<view::ChannelNormalisation> normalisations;  // one per item, or none
  std::vector<GraphCurve> curves;
  std::vector<std::string> notes;  // why a curve is read-only
  // What framing fits besides the items: read-only curves sampled at 64 times, shown space.
  std::vector<animation::CurvePoint> extra_extent;
  // The items' shown positions and extra_extent: what Home and the first view fit.
  std::vector<animation::CurvePoint> Extent() const;
};

enum class GraphGesture {
  kNone,
  kPressedPoint,     // on a point, now selected; a drag moves the selection
  kPressedSelected,  // on a point already selected; released in place, selects only it
  kDragging,         // the editor's graph drag follows the held mouse
  kBoxSelect,        // from empty space
  kGrab,             // G: the selection follows the mouse until a click or Enter
  kScale,            // S: the selection scales about its middle with the mouse
  kCancelled,        // nothing happens until the button is released
};

// The graph editor's state between frames (one graph editor per window).
struct GraphViewState {
  bool normalise = false;
  bool hovered = false;                // the mouse was over the curves last frame
  double v_min = -90.0, v_max = 90.0;  // the shown value range
  std::vector<int> framed_bones;       // the bones the value range was last fitted to
  bool framed_normalised = false;
  std::map<std::pair<int, int>, bool> hidden;  // (bone, channel) switched off in the list

  GraphGesture gesture = GraphGesture::kNone;
  ImVec2 press;                                         // where the drag or the mode began
  std::vector<animation::CurvePoint> start;             // the moved points then, curve space
  std::vector<view::ChannelNormalisation> start_norms;  // and their normalisations
  animation::CurvePoint pivot;                          // S: the middle, shown space

  bool ChannelVisible(int bone, int channel) const;
  void SetChannelVisible(int bone, int channel, bool visible);
  bool Boxing() const;
  // The box from the press to the mouse, kept inside the area up to `max`.
  view::ScreenRect Box(const ImVec2& max) const;
  // This frame's layout: time as `timeline` places it, values from the stored range, fitted to
  // the scene when the shown bones or the Normalise toggle changed.
  view::GraphLayout Layout(const view::TimelineLayout& timeline, const GraphScene& scene,
                           const ImVec2& min, const ImVec2& max);
};
GraphViewState& TheGraphViewState();

// The curves and points of the selected bones' visible channels in `clip` (the display clip:
// lossless quaternion tracks as angles).
GraphScene BuildGraphScene(const edit::Editor& editor, const animation::Clip& clip,
                           const GraphViewState& state);

// Per scene item: whether it is selected.
std::vector<bool> SelectedItems(const edit::Editor& editor, const GraphScene& scene);

// The mouse and keys over the curves area [min, max]; may zoom or pan *layout.
GraphEditorRequest HandleGraphInput(edit::Editor& editor, GraphViewState* state,
                                    const GraphScene& scene, view::GraphLayout* layout,
                                    const ImVec2& min, const ImVec2& max);

}  // namespace marionette::app
