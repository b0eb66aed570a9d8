#include "app/ui/timeline_panel.h"

#include <GLFW/glfw3.h>

#include <algorithm>
#include <cmath>

#include "app/ui/dope_sheet_widget.h"
#include "app/ui/graph_editor_widget.h"
#include "app/ui/key_queue.h"
#include "app/ui/panel_window.h"
#include "app/ui/timeline_ruler.h"
#include "app/ui/timeline_transport.h"
#include "core/view/timeline_layout.h"

namespace marionette::app {
namespace {

// Screen pixels.
constexpr float kRulerHeight = 22.0F;
constexpr float kRowHeight = 20.0F;
constexpr float kKeyRadius = 5.0F;
constexpr float kMinNameWidth = 90.0F;
constexpr float kMaxNameWidth = 220.0F;
constexpr float kGraphNameWidth = 150.0F;  // room for the channel check boxes
constexpr float kNamePadding = 16.0F;
constexpr float kPanPerWheelStep = 40.0F;
constexpr float kZoomPerWheelStep = 1.25F;  // factor
constexpr int kRowsPerWheelStep = 3;
constexpr double kFitMarginFrames = 2.0;
constexpr double kFarthestFrame = 1e7;  // the view's left edge stays within ± this, frames

// The screen rectangles of the panel's parts (pixels).
struct TimelineAreas {
  ImVec2 ruler_min, ruler_max;  // the ruler, over the time area only
  ImVec2 sheet_min, sheet_max;  // the dope sheet, names and time area
  float time_x0 = 0.0F;         // where the time area begins
};

// Zoom, horizontal position and row scroll between frames, in the window's ImGui storage.
struct TimelineView {
  bool fitted = false;  // fitted to [fit_start, fit_end] once
  int fit_start = 0, fit_end = 0;
  float left_frame = 0.0F;
  float pixels_per_frame = 1.0F;
  int first_row = 0;
};

TimelineView LoadView() {
  const ImGuiStorage* storage = ImGui::GetStateStorage();
  TimelineView view;
  view.fitted = storage->GetBool(ImGui::GetID("fitted"), false);
  view.fit_start = storage->GetInt(ImGui::GetID("fit start"), 0);
  view.fit_end = storage->GetInt(ImGui::GetID("fit end"), 0);
  view.left_frame = storage->GetFloat(ImGui::GetID("left frame"), 0.0F);
  view.pixels_per_frame = storage->GetFloat(ImGui::GetID("pixels per frame"), 1.0F);
  view.first_row = storage->GetInt(ImGui::GetID("first row"), 0);
  return view;
}

void StoreView(const TimelineView& view) {
  ImGuiStorage* storage = ImGui::GetStateStorage();
  storage->SetBool(ImGui::GetID("fitted"), view.fitted);
  storage->SetInt(ImGui::GetID("fit start"), view.fit_start);
  storage->SetInt(ImGui::GetID("fit end"), view.fit_end);
  storage->SetFloat(ImGui::GetID("left frame"), view.left_frame);
  storage->SetFloat(ImGui::GetID("pixels per frame"), view.pixels_per_frame);
  storage->SetInt(ImGui::GetID("first row"), view.first_row);
}

// Wide enough for the longest row name (the summary and the keyed bones), within limits.
float NameColumnWidth(const edit::Editor& editor) {
  float widest = ImGui::CalcTextSize("Summary").x;
  for (const animation::Track& track : editor.document().state().clip.tracks) {
    const char* name = editor.document().rig().skeleton.bone(track.bone).name.c_str();
    widest = std::max(widest, ImGui::CalcTextSize(name).x);
  }
  return std::clamp(widest + kNamePadding, kMinNameWidth, kMaxNameWidth);
}

// Below the cursor (after the transport row), filling the rest of the window.
TimelineAreas LayOutAreas(float name_width) {
  const ImVec2 origin = ImGui::GetCursorScreenPos();
  const ImVec2 avail = ImGui::GetContentRegionAvail();
  TimelineAreas areas;
  areas.time_x0 = origin.x + std::min(name_width, avail.x);
  const float right = origin.x + avail.x;
  const float bottom = std::max(origin.y + kRulerHeight, origin.y + avail.y);
  areas.ruler_min = ImVec2(areas.time_x0, origin.y);
  areas.ruler_max = ImVec2(right, origin.y + kRulerHeight);
  areas.sheet_min = ImVec2(origin.x, origin.y + kRulerHeight);
  areas.sheet_max = ImVec2(right, bottom);
  return areas;
}

int VisibleRows(const TimelineAreas& areas) {
  return std::max(1, static_cast<int>((areas.sheet_max.y - areas.sheet_min.y) / kRowHeight));
}

// The layout of this frame: the stored view, refitted when the playback range changed.
view::TimelineLayout MakeLayout(const edit::Editor& editor, TimelineView* view,
                                const TimelineAreas& areas) {
  const animation::TimeRange& range = editor.document().state().range;
  view::TimelineLayout layout(range.fps, areas.time_x0, areas.ruler_max.x - areas.time_x0,
                              view->left_frame, view->pixels_per_frame);
  if (!view->fitted || view->fit_start != range.start_frame || view->fit_end != range.end_frame) {
    layout.Fit(range.start_frame, range.end_frame, kFitMarginFrames);
    *view = {true, range.start_frame, range.end_frame, 0.0F, 0.0F, 0};
  }
  return layout;
}

bool MouseOver(const ImVec2& min, const ImVec2& max) {
  return ImGui::IsWindowHovered() && ImGui::IsMouseHoveringRect(min, max, /*clip=*/false);
}

// Wheel: rows; Ctrl+wheel: zoom around the mouse; Shift+wheel or a horizontal wheel: pan.
void HandleWheel(const TimelineAreas& areas, view::TimelineLayout* layout, TimelineView* view,
                 bool graph_editor) {
  const ImGuiIO& io = ImGui::GetIO();
  if (!MouseOver(ImVec2(areas.sheet_min.x, areas.ruler_min.y), areas.sheet_max)) return;
  if (io.MouseWheel != 0 && io.KeyCtrl) {
    const float x = std::max(io.MousePos.x, areas.time_x0);
    layout->ZoomAround(x, std::pow(kZoomPerWheelStep, io.MouseWheel));
  } else if (io.MouseWheel != 0 && io.KeyShift) {
    layout->Pan(-io.MouseWheel * kPanPerWheelStep);
  } else if (io.MouseWheel != 0 && !graph_editor) {  // the graph editor zooms its values
    view->first_row -= static_cast<int>(std::round(io.MouseWheel * kRowsPerWheelStep));
  }
  if (io.MouseWheelH != 0) layout->Pan(-io.MouseWheelH * kPanPerWheelStep);
}

// Rows scroll no further than to show the last row at the bottom (also when rows go away).
int ClampFirstRow(int first_row, int row_count, const TimelineAreas& areas) {
  return std::clamp(first_row, 0, std::max(0, row_count - VisibleRows(areas)));
}

// Delete or X deletes the selected keys while the mouse is over the panel.
void HandleDeleteKeys(edit::Editor& editor) {
  const ImGuiIO& io = ImGui::GetIO();
  if (!ImGui::IsWindowHovered(ImGuiHoveredFlags_ChildWindows) || io.WantTextInput) return;
  if (io.KeyCtrl || io.KeyAlt || io.KeySuper || editor.dragging()) return;
  if (PressedThisFrame(GLFW_KEY_DELETE) || PressedThisFrame(GLFW_KEY_X)) {
    editor.DeleteSelectedKeys();
  }
}

void RememberLayout(const view::TimelineLayout& layout, TimelineView* view) {
  view->left_frame =
      static_cast<float>(std::clamp(layout.left_frame(), -kFarthestFrame, kFarthestFrame));
  view->pixels_per_frame = static_cast<float>(layout.pixels_per_frame());
}

RulerOnScreen& LastRuler() {
  static RulerOnScreen ruler;
  return ruler;
}

// The width the "Dope Sheet" / "Graph" tabs need (pixels): the names column is at least this wide.
float ModeTabsWidth() {
  return ImGui::CalcTextSize("Dope Sheet").x + ImGui::CalcTextSize("Graph").x + 4 * 4.0F + 8.0F;
}

// The "Dope Sheet" / "Graph" tabs in the names column's corner by the ruler.
void DrawModeTabs(const TimelineAreas& areas, bool* graph_editor) {
  ImGui::SetCursorScreenPos(ImVec2(areas.sheet_min.x + 2, areas.ruler_min.y + 1));
  ImGui::PushStyleVar(ImGuiStyleVar_FramePadding, ImVec2(4, 1));
  for (const bool graph : {false, true}) {
    if (graph) ImGui::SameLine(0, 2);
    const bool active = *graph_editor == graph;
    if (active)
      ImGui::PushStyleColor(ImGuiCol_Button, ImGui::GetStyleColorVec4(ImGuiCol_ButtonActive));
    if (ImGui::SmallButton(graph ? "Graph" : "Dope Sheet")) *graph_editor = graph;
    if (active) ImGui::PopStyleColor();
  }
  ImGui::PopStyleVar();
}

void DrawTimelineContents(edit::Editor& editor, bool* graph_editor) {
  DrawTimelineTransport(editor);
  const TimelineAreas areas = LayOutAreas(
      std::max({NameColumnWidth(editor), ModeTabsWidth(), *graph_editor ? kGraphNameWidth : 0.0F}));
  TimelineView view = LoadView();
  view::TimelineLayout layout = MakeLayout(editor, &view, areas);
  HandleWheel(areas, &layout, &view, *graph_editor);
  const int rows = 1 + static_cast<int>(editor.document().state().clip.tracks.size());
  view.first_row = ClampFirstRow(view.first_row, rows, areas);
  layout.SetRows(areas.sheet_min.y, kRowHeight, view.first_row);
  layout.SetKeyRadius(kKeyRadius);
  RememberLayout(layout, &view);
  StoreView(view);
  LastRuler() = {0.5 * (areas.ruler_min.y + areas.ruler_max.y), layout.FrameToX(0),
                 layout.pixels_per_frame()};
  DrawTimelineRuler(editor, layout, areas.ruler_min, areas.ruler_max);
  if (*graph_editor) {
    const GraphEditorRequest request =
        DrawGraphEditor(editor, layout, areas.sheet_min, areas.sheet_max);
    if (request.frame_time) {
      const double fps = editor.document().state().range.fps;
      layout.Fit(request.start_seconds * fps, request.end_seconds * fps, kFitMarginFrames);
      RememberLayout(layout, &view);
      StoreView(view);
    }
  } else {
    DrawDopeSheet(editor, layout, areas.sheet_min, areas.sheet_max);
  }
  DrawModeTabs(areas, graph_editor);
  DrawPlayhead(editor, layout, areas.ruler_min.y, areas.ruler_max.y, areas.sheet_max.y);
  HandleDeleteKeys(editor);
}

}  // namespace

RulerOnScreen LastRulerOnScreen() { return LastRuler(); }

void DrawTimelinePanel(edit::Editor& editor, const ImVec2& pos, const ImVec2& size,
                       bool* graph_editor) {
  constexpr ImGuiWindowFlags kFlags = ImGuiWindowFlags_NoTitleBar | ImGuiWindowFlags_NoScrollbar |
                                      ImGuiWindowFlags_NoScrollWithMouse;
  if (BeginPanelWindow("Timeline", pos, size, kFlags)) DrawTimelineContents(editor, graph_editor);
  ImGui::End();
}

}  // namespace marionette::app
