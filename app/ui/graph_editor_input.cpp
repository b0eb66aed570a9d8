#include "app/ui/graph_editor_input.h"

#include <GLFW/glfw3.h>

#include <algorithm>
#include <cmath>
#include <optional>

#include "app/tools/item_drag.h"
#include "app/ui/key_queue.h"
#include "core/edit/graph_edits.h"

namespace marionette::app {
namespace {

using animation::CurvePoint;
using animation::GraphPart;
using animation::GraphPoint;

constexpr double kPickRadiusPx = 7.0;
constexpr double kFrameMarginPx = 24.0;
constexpr float kZoomPerWheelStep = 1.2F;

view::ScreenPoint ToPoint(const ImVec2& v) { return {v.x, v.y}; }

bool SamePoint(const GraphPoint& a, const GraphPoint& b) {
  return a.bone == b.bone && a.channel == b.channel && a.part == b.part &&
         std::abs(a.time - b.time) <= animation::kSameKeyTime;
}

bool IsSelected(const std::vector<GraphPoint>& selection, const GraphPoint& point) {
  return std::any_of(selection.begin(), selection.end(),
                     [&](const GraphPoint& s) { return SamePoint(s, point); });
}

void Toggle(std::vector<GraphPoint>* selection, const GraphPoint& point) {
  const auto it = std::find_if(selection->begin(), selection->end(),
                               [&](const GraphPoint& s) { return SamePoint(s, point); });
  if (it == selection->end()) {
    selection->push_back(point);
  } else {
    selection->erase(it);
  }
}

// A key with modifiers pressed this frame (modifiers must match exactly).
bool Pressed(int key, bool ctrl = false, bool shift = false, bool alt = false) {
  for (const KeyPress& press : PressesThisFrame()) {
    if (press.key == key && press.ctrl == ctrl && press.shift == shift && press.alt == alt &&
        !press.repeat) {
      return true;
    }
  }
  return false;
}

bool DraggedPastThreshold() {
  const ImGuiIO& io = ImGui::GetIO();
  return io.MouseDragMaxDistanceSqr[0] >= io.MouseDragThreshold * io.MouseDragThreshold;
}

std::vector<GraphPoint> ItemsInBox(const GraphScene& scene, const view::GraphLayout& layout,
                                   const view::ScreenRect& box) {
  std::vector<GraphPoint> points;
  for (const int i : view::ItemsInRect(scene.items, layout, scene.normalisations, box)) {
    points.push_back(scene.items[static_cast<size_t>(i)].ref);
  }
  return points;
}

// The normalisation of `point`'s curve in the scene (the identity when it is not shown).
view::ChannelNormalisation NormalisationOf(const GraphScene& scene, const GraphPoint& point) {
  if (scene.normalisations.empty()) return {};
  for (size_t i = 0; i < scene.items.size(); ++i) {
    if (SamePoint(scene.items[i].ref, point)) return scene.normalisations[i];
  }
  return {};
}

// Opens the editor's graph drag and records where its points start.
bool BeginPointDrag(edit::Editor& editor, GraphViewState* state, const GraphScene& scene) {
  if (editor.selection().graph.empty()) return false;
  ItemDrag drag;
  if (!drag.Begin(editor, [&] { editor.BeginGraphDrag(); })) return false;
  state->start.clear();
  state->start_norms.clear();
  for (const GraphPoint& point : editor.GraphDragPoints()) {
    const std::optional<CurvePoint> at =
        edit::GraphPointPosition(editor.document().state().clip, point);
    state->start.push_back(at ? *at : CurvePoint{point.time, 0.0});
    state->start_norms.push_back(NormalisationOf(scene, point));
  }
  return true;
}

// The middle of the points being moved, shown space.
CurvePoint Middle(const GraphViewState& state) {
  CurvePoint sum;
  for (size_t i = 0; i < state.start.size(); ++i) {
    const CurvePoint shown = state.start_norms[i].Normalise(state.start[i]);
    sum.time += shown.time;
    sum.value += shown.value;
  }
  const double n = std::max<size_t>(state.start.size(), 1);
  return {sum.time / n, sum.value / n};
}

// Each moved point's target for the mouse at `mouse`: moved by the mouse's travel since the
// press (G and drags), or scaled about the middle by the ratio of its distances (S).
std::vector<CurvePoint> Targets(const GraphViewState& state, const view::GraphLayout& layout,
                                const ImVec2& mouse) {
  const bool scale = state.gesture == GraphGesture::kScale;
  const view::ScreenPoint pivot = layout.ToScreen(state.pivot);
  const double from = std::hypot(state.press.x - pivot.x, state.press.y - pivot.y);
  const double factor = from > 1 ? std::hypot(mouse.x - pivot.x, mouse.y - pivot.y) / from : 1;
  const double dt = layout.PixelsToSeconds(mouse.x - state.press.x);
  const double dv = layout.PixelsToValue(mouse.y - state.press.y);
  std::vector<CurvePoint> targets;
  for (size_t i = 0; i < state.start.size(); ++i) {
    CurvePoint shown = state.start_norms[i].Normalise(state.start[i]);
    if (scale) {
      shown = {state.pivot.time + (shown.time - state.pivot.time) * factor,
               state.pivot.value + (shown.value - state.pivot.value) * factor};
    } else {
      shown = {shown.time + dt, shown.value + dv};
    }
    targets.push_back(state.start_norms[i].Denormalise(shown));
  }
  return targets;
}

void UpdatePointDrag(edit::Editor& editor, const GraphViewState& state,
                     const view::GraphLayout& layout) {
  const ImGuiIO& io = ImGui::GetIO();
  const bool snap = !io.KeyAlt;
  editor.UpdateGraphDrag(Targets(state, layout, io.MousePos), snap);
  const char* what = state.gesture == GraphGesture::kScale ? "Scale" : "Move";
  ImGui::SetTooltip(snap ? "%s: keys snapped to frames (Alt: no snap); click or Enter to apply, "
                           "Esc to cancel"
                         : "%s (Alt: no snap); click or Enter to apply, Esc to cancel",
                    what);
}

GraphGesture Press(edit::Editor& editor, const GraphScene& scene, const view::GraphLayout& layout) {
  const int hit = view::HitTest(scene.items, layout, scene.normalisations,
                                ToPoint(ImGui::GetIO().MouseClickedPos[0]), kPickRadiusPx);
  if (hit < 0) return GraphGesture::kBoxSelect;
  const GraphPoint point = scene.items[static_cast<size_t>(hit)].ref;
  std::vector<GraphPoint>& selection = editor.selection().graph;
  if (ImGui::GetIO().KeyShift) {
    Toggle(&selection, point);
    return IsSelected(selection, point) ? GraphGesture::kPressedPoint : GraphGesture::kCancelled;
  }
  if (IsSelected(selection, point)) return GraphGesture::kPressedSelected;
  selection = {point};
  return GraphGesture::kPressedPoint;
}

GraphGesture Hold(edit::Editor& editor, GraphViewState* state, const GraphScene& scene,
                  const view::GraphLayout& layout) {
  GraphGesture gesture = state->gesture;
  if (gesture == GraphGesture::kPressedPoint || gesture == GraphGesture::kPressedSelected) {
    if (!DraggedPastThreshold()) return gesture;
    if (!BeginPointDrag(editor, state, scene)) return GraphGesture::kCancelled;
    state->press = ImGui::GetIO().MouseClickedPos[0];
    gesture = state->gesture = GraphGesture::kDragging;
  }
  if (gesture != GraphGesture::kDragging) return gesture;
  if (!ItemDrag(ItemDrag::Phase::kOpen).Hold(editor, DragCancelPressed())) {
    return GraphGesture::kCancelled;
  }
  UpdatePointDrag(editor, *state, layout);
  return gesture;
}

void Release(edit::Editor& editor, const GraphViewState& state, const GraphScene& scene,
             const view::GraphLayout& layout, const ImVec2& max) {
  std::vector<GraphPoint>& selection = editor.selection().graph;
  switch (state.gesture) {
    case GraphGesture::kPressedSelected: {
      const int hit = view::HitTest(scene.items, layout, scene.normalisations,
                                    ToPoint(ImGui::GetIO().MouseClickedPos[0]), kPickRadiusPx);
      if (hit >= 0) selection = {scene.items[static_cast<size_t>(hit)].ref};
      break;
    }
    case GraphGesture::kDragging:
      ItemDrag(ItemDrag::Phase::kOpen).End(editor);
      break;
    case GraphGesture::kBoxSelect:
      if (DraggedPastThreshold()) {
        const std::vector<GraphPoint> inside = ItemsInBox(scene, layout, state.Box(max));
        if (!ImGui::GetIO().KeyShift) selection.clear();
        for (const GraphPoint& p : inside) {
          if (!IsSelected(selection, p)) selection.push_back(p);
        }
      } else if (!ImGui::GetIO().KeyShift) {
        selection.clear();
      }
      break;
    default:
      break;
  }
}

// G and S: the selection follows the mouse; a click or Enter applies, Esc or a right click
// cancels. Returns whether the mode is still on.
bool RunMode(edit::Editor& editor, GraphViewState* state, const view::GraphLayout& layout) {
  if (!editor.dragging()) {  // closed elsewhere
    state->gesture = GraphGesture::kNone;
    return false;
  }
  if (DragCancelPressed()) {
    editor.CancelDrag();
    state->gesture = GraphGesture::kCancelled;
    return false;
  }
  UpdatePointDrag(editor, *state, layout);
  if (ImGui::IsMouseClicked(0) || Pressed(GLFW_KEY_ENTER) || Pressed(GLFW_KEY_KP_ENTER)) {
    editor.CommitDrag();
    state->gesture = ImGui::IsMouseClicked(0) ? GraphGesture::kCancelled : GraphGesture::kNone;
    return false;
  }
  return true;
}

void StartMode(edit::Editor& editor, GraphViewState* state, const GraphScene& scene,
               GraphGesture mode) {
  if (!BeginPointDrag(editor, state, scene)) return;
  state->gesture = mode;
  state->press = ImGui::GetIO().MousePos;
  state->pivot = Middle(*state);
}

// Home: every shown point (keys and handles) in view, in value and time.
GraphEditorRequest FrameAll(GraphViewState* state, const GraphScene& scene,
                            view::GraphLayout* layout, const ImVec2& min, const ImVec2& max) {
  const std::vector<CurvePoint> shown = scene.Extent();
  if (shown.empty()) return {};
  const view::GraphLayout framed =
      view::GraphLayout::FramedOn(shown, {ToPoint(min), ToPoint(max)}, kFrameMarginPx);
  state->v_min = framed.v_min();
  state->v_max = framed.v_max();
  *layout = view::GraphLayout(layout->x0(), layout->y0(), layout->width(), layout->height(),
                              layout->t_min(), layout->t_max(), state->v_min, state->v_max);
  const auto [first, last] =
      std::minmax_element(shown.begin(), shown.end(),
                          [](const CurvePoint& a, const CurvePoint& b) { return a.time < b.time; });
  return {true, first->time, last->time};
}

void HandleTypeMenu(edit::Editor& editor) {
  if (!ImGui::BeginPopup("graph handle type")) return;
  ImGui::TextDisabled("Handle type");
  for (const animation::HandleType type :
       {animation::HandleType::kAutoClamped, animation::HandleType::kAuto,
        animation::HandleType::kVector, animation::HandleType::kAligned,
        animation::HandleType::kFree}) {
    const std::string name(animation::HandleTypeName(type));
    if (ImGui::MenuItem(name.c_str())) editor.SetGraphHandleType(type);
  }
  ImGui::EndPopup();
}

void InterpolationMenu(edit::Editor& editor) {
  if (!ImGui::BeginPopup("graph interpolation")) return;
  ImGui::TextDisabled("Interpolation");
  for (const auto& [label, interpolation] :
       {std::pair{"Catmull-Rom", animation::Interpolation::kCatmullRom},
        std::pair{"Bézier", animation::Interpolation::kBezier},
        std::pair{"Linear", animation::Interpolation::kLinear},
        std::pair{"Step", animation::Interpolation::kStep}}) {
    if (ImGui::MenuItem(label)) editor.SetKeyInterpolation(interpolation);
  }
  ImGui::Separator();
  ImGui::TextDisabled("Ease");
  for (const auto& [label, preset] : {std::pair{"Ease In", edit::EasePreset::kEaseIn},
                                      std::pair{"Ease Out", edit::EasePreset::kEaseOut},
                                      std::pair{"Ease In-Out", edit::EasePreset::kEaseInOut},
                                      std::pair{"Linear", edit::EasePreset::kLinear}}) {
    if (ImGui::MenuItem(label)) editor.ApplyEase(preset);
  }
  ImGui::EndPopup();
}

// G, S, V, T, A, Alt+A and Home while the mouse is over the curves.
GraphEditorRequest HandleKeys(edit::Editor& editor, GraphViewState* state, const GraphScene& scene,
                              view::GraphLayout* layout, const ImVec2& min, const ImVec2& max) {
  if (!state->hovered || ImGui::GetIO().WantTextInput || editor.dragging()) return {};
  if (Pressed(GLFW_KEY_G)) StartMode(editor, state, scene, GraphGesture::kGrab);
  if (Pressed(GLFW_KEY_S)) StartMode(editor, state, scene, GraphGesture::kScale);
  if (Pressed(GLFW_KEY_V) && !editor.selection().graph.empty()) {
    ImGui::OpenPopup("graph handle type");
  }
  if (Pressed(GLFW_KEY_T) && !editor.SelectedKeys().empty()) {
    ImGui::OpenPopup("graph interpolation");
  }
  if (Pressed(GLFW_KEY_A)) {
    editor.selection().graph.clear();
    for (const view::GraphItem& item : scene.items) editor.selection().graph.push_back(item.ref);
  }
  if (Pressed(GLFW_KEY_A, false, false, true)) editor.selection().graph.clear();
  if (Pressed(GLFW_KEY_HOME)) return FrameAll(state, scene, layout, min, max);
  return {};
}

// The wheel zooms the values about the mouse (Ctrl+wheel is the timeline's time zoom); a middle
// drag pans them.
void HandleNavigation(GraphViewState* state, view::GraphLayout* layout) {
  const ImGuiIO& io = ImGui::GetIO();
  if (!state->hovered) return;
  if (io.MouseWheel != 0 && !io.KeyCtrl && !io.KeyShift) {
    layout->ZoomAround(ToPoint(io.MousePos), 1.0, std::pow(kZoomPerWheelStep, io.MouseWheel));
  }
  if (ImGui::IsMouseDragging(2, 0.0F)) layout->Pan(0.0, io.MouseDelta.y);
  state->v_min = layout->v_min();
  state->v_max = layout->v_max();
}

}  // namespace

bool GraphViewState::ChannelVisible(int bone, int channel) const {
  const auto it = hidden.find({bone, channel});
  return it == hidden.end() || !it->second;
}

void GraphViewState::SetChannelVisible(int bone, int channel, bool visible) {
  hidden[{bone, channel}] = !visible;
}

bool GraphViewState::Boxing() const {
  return gesture == GraphGesture::kBoxSelect && ImGui::IsMouseDown(0) && DraggedPastThreshold();
}

view::ScreenRect GraphViewState::Box(const ImVec2& max) const {
  const ImGuiIO& io = ImGui::GetIO();
  const ImVec2 a = io.MouseClickedPos[0];
  return {ToPoint(a),
          {std::min<double>(io.MousePos.x, max.x), std::min<double>(io.MousePos.y, max.y)}};
}

view::GraphLayout GraphViewState::Layout(const view::TimelineLayout& timeline,
                                         const GraphScene& scene, const ImVec2& min,
                                         const ImVec2& max) {
  std::vector<int> bones;
  for (const view::GraphItem& item : scene.items) {
    if (bones.empty() || bones.back() != item.ref.bone) bones.push_back(item.ref.bone);
  }
  for (const GraphCurve& curve : scene.curves) {
    if (std::find(bones.begin(), bones.end(), curve.track->bone) == bones.end()) {
      bones.push_back(curve.track->bone);
    }
  }
  const bool refit = bones != framed_bones || normalise != framed_normalised;
  const std::vector<CurvePoint> shown = scene.Extent();
  if (refit && !shown.empty()) {
    const view::GraphLayout framed =
        view::GraphLayout::FramedOn(shown, {ToPoint(min), ToPoint(max)}, kFrameMarginPx);
    v_min = framed.v_min();
    v_max = framed.v_max();
  }
  framed_bones = bones;
  framed_normalised = normalise;
  if (!(v_min < v_max)) v_max = v_min + 1;
  return view::GraphLayout(min.x, min.y, max.x - min.x, max.y - min.y, timeline.XToTime(min.x),
                           timeline.XToTime(max.x), v_min, v_max);
}

std::vector<CurvePoint> GraphScene::Extent() const {
  std::vector<CurvePoint> points = view::ShownPositions(items, normalisations);
  points.insert(points.end(), extra_extent.begin(), extra_extent.end());
  return points;
}

namespace {

// A read-only curve's values at 64 times over its keys, for framing (shown space).
void AddCurveExtent(const GraphCurve& curve, std::vector<CurvePoint>* points) {
  constexpr int kSamples = 64;
  const std::vector<animation::Key>& keys = curve.track->keys;
  const double t0 = keys.front().time, t1 = keys.back().time;
  const view::GraphLayout unit(0, 0, kSamples, 1, t0, t0 < t1 ? t1 : t0 + 1, 0, 1);
  for (const view::ScreenPoint& p :
       view::CurvePolyline(*curve.track, curve.channel, unit, curve.normalisation)) {
    points->push_back({unit.XToTime(p.x), unit.YToValue(p.y)});
  }
}

}  // namespace

GraphViewState& TheGraphViewState() {
  static GraphViewState state;
  return state;
}

GraphScene BuildGraphScene(const edit::Editor& editor, const animation::Clip& clip,
                           const GraphViewState& state) {
  GraphScene scene;
  const rig::Skeleton& skeleton = editor.document().rig().skeleton;
  for (const int bone : editor.selection().bones) {
    const animation::Track* track = clip.FindTrack(bone);
    if (track == nullptr || track->keys.empty()) continue;
    std::array<bool, 3> visible{};
    for (int c = 0; c < 3; ++c) {
      visible[static_cast<size_t>(c)] = state.ChannelVisible(bone, c);
      if (!visible[static_cast<size_t>(c)]) continue;
      const view::ChannelNormalisation normalisation =
          state.normalise ? view::CurveNormalisation(*track, c) : view::ChannelNormalisation{};
      scene.curves.push_back({track, c, normalisation, track->quaternion});
      if (track->quaternion) AddCurveExtent(scene.curves.back(), &scene.extra_extent);
    }
    if (track->quaternion) {
      scene.notes.push_back(skeleton.bone(bone).name +
                            ": a quaternion track (slerp) that angle keys cannot represent "
                            "exactly, shown read-only");
      continue;
    }
    const std::vector<view::GraphItem> items =
        view::GraphItems(clip, std::span<const int>(&bone, 1), visible);
    scene.items.insert(scene.items.end(), items.begin(), items.end());
  }
  if (state.normalise) scene.normalisations = view::ItemNormalisations(clip, scene.items);
  return scene;
}

std::vector<bool> SelectedItems(const edit::Editor& editor, const GraphScene& scene) {
  std::vector<bool> selected(scene.items.size(), false);
  const std::vector<GraphPoint>& selection = editor.selection().graph;
  for (size_t i = 0; i < scene.items.size(); ++i) {
    selected[i] = IsSelected(selection, scene.items[i].ref);
  }
  return selected;
}

GraphEditorRequest HandleGraphInput(edit::Editor& editor, GraphViewState* state,
                                    const GraphScene& scene, view::GraphLayout* layout,
                                    const ImVec2& min, const ImVec2& max) {
  state->hovered = ImGui::IsWindowHovered() && ImGui::IsMouseHoveringRect(min, max, false);
  HandleNavigation(state, layout);
  const bool mode = state->gesture == GraphGesture::kGrab || state->gesture == GraphGesture::kScale;
  if (mode) RunMode(editor, state, *layout);
  ImGui::SetCursorScreenPos(min);
  ImGui::InvisibleButton("graph editor", ImVec2(max.x - min.x, max.y - min.y));
  if (ImGui::IsItemActivated() && state->gesture == GraphGesture::kNone) {
    state->gesture = Press(editor, scene, *layout);
  }
  if (ImGui::IsItemActive()) state->gesture = Hold(editor, state, scene, *layout);
  if (ImGui::IsItemDeactivated()) {
    Release(editor, *state, scene, *layout, max);
    state->gesture = GraphGesture::kNone;
  }
  const GraphEditorRequest request = HandleKeys(editor, state, scene, layout, min, max);
  HandleTypeMenu(editor);
  InterpolationMenu(editor);
  return request;
}

}  // namespace marionette::app
