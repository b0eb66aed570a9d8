#include "app/ui/graph_editor_widget.h"

#include <GLFW/glfw3.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <map>
#include <optional>
#include <string>
#include <utility>

#include "app/ui/flat_fill.h"
#include "app/ui/graph_editor_input.h"
#include "app/ui/key_diamond.h"
#include "app/ui/selection_box.h"
#include "core/animation/lossless_angle_track.h"

namespace marionette::app {
namespace {

using animation::CurvePoint;
using animation::GraphPart;
using animation::GraphPoint;

constexpr ImU32 kBackgroundColor = IM_COL32(30, 30, 34, 255);
constexpr ImU32 kRangeColor = IM_COL32(40, 40, 46, 255);
constexpr ImU32 kGridColor = IM_COL32(255, 255, 255, 18);
constexpr ImU32 kZeroColor = IM_COL32(255, 255, 255, 45);
constexpr ImU32 kGridTextColor = IM_COL32(130, 130, 140, 255);
constexpr ImU32 kNameColor = IM_COL32(200, 200, 205, 255);
constexpr ImU32 kHintColor = IM_COL32(140, 140, 150, 255);
constexpr ImU32 kNoteColor = IM_COL32(230, 190, 110, 255);
constexpr ImU32 kHandleLineColor = IM_COL32(200, 200, 200, 110);
// θ1, θ2, θ3 as Blender colours X, Y, Z.
constexpr std::array<ImU32, 3> kChannelColors = {
    IM_COL32(235, 90, 90, 255), IM_COL32(120, 210, 90, 255), IM_COL32(90, 150, 255, 255)};
constexpr std::array<const char*, 3> kChannelNames = {"theta1 twist", "theta2 bend",
                                                      "theta3 twist"};
constexpr float kKeySize = 4.0F;     // half the key square's side, pixels
constexpr float kHandleSize = 3.0F;  // handle dot radius, pixels
constexpr float kNameInset = 6.0F;
constexpr double kGridSpacingPx = 40.0;  // about this far apart, pixels

std::vector<GraphPointOnScreen>& LastPoints() {
  static std::vector<GraphPointOnScreen> points;
  return points;
}

// The tracks the graph editor shows (the selected bones'), with quaternion tracks that angle keys
// represent exactly replaced by those angle tracks (graph_edits.h edits them the same way).
animation::Clip DisplayClip(const animation::Clip& clip, const std::vector<int>& bones) {
  animation::Clip shown;
  for (const int bone : bones) {
    if (const animation::Track* track = clip.FindTrack(bone)) shown.tracks.push_back(*track);
  }
  for (animation::Track& track : shown.tracks) {
    if (!track.quaternion) continue;
    if (std::optional<animation::Track> angles = animation::LosslessAngleTrack(track)) {
      track = std::move(angles).value();
    }
  }
  return shown;
}

// The shown value range's grid step: 1, 2 or 5 times a power of ten, about kGridSpacingPx apart.
double GridStep(const view::GraphLayout& layout) {
  const double raw = std::abs(layout.PixelsToValue(kGridSpacingPx));
  const double power = std::pow(10.0, std::floor(std::log10(raw)));
  for (const double m : {1.0, 2.0, 5.0}) {
    if (m * power >= raw) return m * power;
  }
  return 10 * power;
}

void DrawBackground(const edit::Editor& editor, const view::GraphLayout& layout, const ImVec2& min,
                    const ImVec2& max) {
  ImDrawList* draw = ImGui::GetWindowDrawList();
  const animation::TimeRange& range = editor.document().state().range;
  FillWithSpan(draw, min, max, static_cast<float>(layout.TimeToX(range.start_frame / range.fps)),
               static_cast<float>(layout.TimeToX(range.end_frame / range.fps)), kBackgroundColor,
               kRangeColor);
  const double step = GridStep(layout);
  for (double v = std::ceil(layout.v_min() / step) * step; v <= layout.v_max(); v += step) {
    const float y = static_cast<float>(layout.ValueToY(v));
    draw->AddLine(ImVec2(min.x, y), ImVec2(max.x, y),
                  std::abs(v) < step / 2 ? kZeroColor : kGridColor);
    char label[32];
    std::snprintf(label, sizeof(label), "%g", std::abs(v) < step / 2 ? 0.0 : v);
    draw->AddText(ImVec2(min.x + 3, y - ImGui::GetTextLineHeight()), kGridTextColor, label);
  }
}

ImVec2 ToImVec(const view::ScreenPoint& p) {
  return ImVec2(static_cast<float>(p.x), static_cast<float>(p.y));
}

void DrawCurves(const GraphScene& scene, const view::GraphLayout& layout) {
  ImDrawList* draw = ImGui::GetWindowDrawList();
  for (const GraphCurve& curve : scene.curves) {
    const std::vector<view::ScreenPoint> line =
        view::CurvePolyline(*curve.track, curve.channel, layout, curve.normalisation);
    std::vector<ImVec2> points;
    points.reserve(line.size());
    for (const view::ScreenPoint& p : line) points.push_back(ToImVec(p));
    ImU32 color = kChannelColors[static_cast<size_t>(curve.channel)];
    if (curve.read_only) color = (color & 0x00FFFFFF) | 0x70000000;
    draw->AddPolyline(points.data(), static_cast<int>(points.size()), color, 0,
                      curve.read_only ? 1.0F : 1.5F);
  }
}

void DrawPoints(const GraphScene& scene, const view::GraphLayout& layout,
                const std::vector<bool>& selected) {
  ImDrawList* draw = ImGui::GetWindowDrawList();
  const std::vector<CurvePoint> shown = view::ShownPositions(scene.items, scene.normalisations);
  for (size_t i = 0; i < scene.items.size(); ++i) {
    const view::GraphItem& item = scene.items[i];
    const ImVec2 at = ToImVec(layout.ToScreen(shown[i]));
    const ImU32 fill = selected[i] ? kSelectedKeyColor : kKeyColor;
    if (item.ref.part == GraphPart::kKey) {
      draw->AddRectFilled(ImVec2(at.x - kKeySize, at.y - kKeySize),
                          ImVec2(at.x + kKeySize, at.y + kKeySize), fill);
      continue;
    }
    const CurvePoint key = scene.normalisations.empty()
                               ? item.key_position
                               : scene.normalisations[i].Normalise(item.key_position);
    draw->AddLine(ToImVec(layout.ToScreen(key)), at, kHandleLineColor);
    draw->AddCircleFilled(at, kHandleSize, fill);
  }
}

// While a box is dragged, what it would select: the points inside (added to the selection with
// Shift, instead of it without).
void ShowBoxSelection(const GraphScene& scene, const view::GraphLayout& layout,
                      const view::ScreenRect& box, std::vector<bool>* selected) {
  if (!ImGui::GetIO().KeyShift) selected->assign(selected->size(), false);
  for (const int i : view::ItemsInRect(scene.items, layout, scene.normalisations, box)) {
    (*selected)[static_cast<size_t>(i)] = true;
  }
}

// The names column: Normalise, then each shown bone with a check box per channel.
void DrawChannelList(const edit::Editor& editor, GraphViewState* state, const ImVec2& min,
                     float width) {
  ImGui::SetCursorScreenPos(ImVec2(min.x + kNameInset, min.y + 2));
  ImGui::PushItemWidth(width - 2 * kNameInset);
  ImGui::Checkbox("Normalise", &state->normalise);
  for (const int bone : editor.selection().bones) {
    ImGui::PushID(bone);
    ImGui::SetCursorScreenPos(ImVec2(min.x + kNameInset, ImGui::GetCursorScreenPos().y));
    ImGui::TextColored(ImGui::ColorConvertU32ToFloat4(kNameColor), "%s",
                       editor.document().rig().skeleton.bone(bone).name.c_str());
    for (int c = 0; c < 3; ++c) {
      ImGui::SetCursorScreenPos(ImVec2(min.x + kNameInset, ImGui::GetCursorScreenPos().y));
      ImGui::PushStyleColor(ImGuiCol_Text, kChannelColors[static_cast<size_t>(c)]);
      bool visible = state->ChannelVisible(bone, c);
      if (ImGui::Checkbox(kChannelNames[static_cast<size_t>(c)], &visible)) {
        state->SetChannelVisible(bone, c, visible);
      }
      ImGui::PopStyleColor();
    }
    ImGui::PopID();
  }
  ImGui::PopItemWidth();
}

void DrawNotes(const GraphScene& scene, const ImVec2& min) {
  float y = min.y + 4;
  ImDrawList* draw = ImGui::GetWindowDrawList();
  for (const std::string& note : scene.notes) {
    draw->AddText(ImVec2(min.x + 40, y), kNoteColor, note.c_str());
    y += ImGui::GetTextLineHeightWithSpacing();
  }
  if (scene.curves.empty() && scene.notes.empty()) {
    draw->AddText(
        ImVec2(min.x + 40, y), kHintColor,
        "Select bones with keys to see their curves (theta1 red, theta2 green, theta3 blue)");
  }
}

void RememberPoints(const GraphScene& scene, const view::GraphLayout& layout,
                    const std::vector<bool>& selected) {
  std::vector<GraphPointOnScreen>& last = LastPoints();
  last.clear();
  const std::vector<CurvePoint> shown = view::ShownPositions(scene.items, scene.normalisations);
  for (size_t i = 0; i < scene.items.size(); ++i) {
    const view::ScreenPoint p = layout.ToScreen(shown[i]);
    last.push_back({scene.items[i].ref, p.x, p.y, selected[i]});
  }
}

}  // namespace

GraphEditorRequest DrawGraphEditor(edit::Editor& editor, const view::TimelineLayout& layout,
                                   const ImVec2& min, const ImVec2& max) {
  const ImVec2 curves_min(static_cast<float>(layout.x0()), min.y);
  GraphViewState& state = TheGraphViewState();
  if (max.x <= curves_min.x + 1 || max.y <= min.y + 1) return {};
  const animation::Clip shown_clip =
      DisplayClip(editor.document().state().clip, editor.selection().bones);
  GraphScene scene = BuildGraphScene(editor, shown_clip, state);
  view::GraphLayout graph = state.Layout(layout, scene, curves_min, max);
  GraphEditorRequest request = HandleGraphInput(editor, &state, scene, &graph, curves_min, max);
  // Drawn as the clip is after this frame's edits.
  const animation::Clip after =
      DisplayClip(editor.document().state().clip, editor.selection().bones);
  scene = BuildGraphScene(editor, after, state);
  std::vector<bool> selected = SelectedItems(editor, scene);
  if (state.Boxing()) ShowBoxSelection(scene, graph, state.Box(max), &selected);
  DrawBackground(editor, graph, curves_min, max);
  ImGui::GetWindowDrawList()->PushClipRect(curves_min, max, true);
  DrawCurves(scene, graph);
  DrawPoints(scene, graph, selected);
  if (state.Boxing()) DrawSelectionBox(state.Box(max));
  DrawNotes(scene, curves_min);
  ImGui::GetWindowDrawList()->PopClipRect();
  DrawChannelList(editor, &state, min, curves_min.x - min.x);
  RememberPoints(scene, graph, selected);
  return request;
}

const std::vector<GraphPointOnScreen>& LastGraphOnScreen() { return LastPoints(); }

bool GraphEditorHovered() { return TheGraphViewState().hovered; }

}  // namespace marionette::app
