#include "app/ui/dope_sheet_widget.h"

#include <GLFW/glfw3.h>

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include "app/tools/item_drag.h"
#include "app/ui/flat_fill.h"
#include "app/ui/key_diamond.h"
#include "app/ui/key_queue.h"
#include "app/ui/selection_box.h"
#include "core/view/dope_sheet.h"

namespace marionette::app {
namespace {

using edit::KeyRef;

constexpr ImU32 kSheetColor = IM_COL32(30, 30, 34, 255);
constexpr ImU32 kRangeColor = IM_COL32(44, 44, 50, 255);
constexpr ImU32 kOddRowColor = IM_COL32(255, 255, 255, 10);
constexpr ImU32 kSelectedRowColor = IM_COL32(255, 170, 40, 28);
constexpr ImU32 kNameColor = IM_COL32(200, 200, 205, 255);
constexpr ImU32 kSelectedNameColor = IM_COL32(255, 190, 90, 255);
constexpr ImU32 kHintColor = IM_COL32(140, 140, 150, 255);
constexpr float kNameInset = 6.0F;  // screen pixels from the sheet's left edge

// What the left mouse button is doing in the time area, kept in the window's ImGui storage.
enum class Gesture {
  kNone,
  kPressedKey,          // on a key, now selected; a drag moves the selection
  kPressedSelectedKey,  // on a key already selected; released in place, selects only it
  kMovingKeys,          // the editor's move-keys drag is open (an ItemDrag)
  kBoxSelect,           // from empty space
  kCancelled,           // the drag was cancelled; nothing happens until release
};

class GestureState {
 public:
  GestureState() : id_(ImGui::GetID("dope sheet gesture")) {}
  Gesture get() const { return static_cast<Gesture>(ImGui::GetStateStorage()->GetInt(id_, 0)); }
  void set(Gesture gesture) { ImGui::GetStateStorage()->SetInt(id_, static_cast<int>(gesture)); }

 private:
  ImGuiID id_;
};

view::ScreenPoint ToPoint(const ImVec2& v) { return {v.x, v.y}; }

bool DraggedPastThreshold() {
  const ImGuiIO& io = ImGui::GetIO();
  return io.MouseDragMaxDistanceSqr[0] >= io.MouseDragThreshold * io.MouseDragThreshold;
}

bool IsSelected(const std::vector<KeyRef>& selection, const KeyRef& key) {
  return std::find(selection.begin(), selection.end(), key) != selection.end();
}

// Adds `keys` to the selection, each once (the selection comes out sorted by bone, then time).
void AddKeys(std::vector<KeyRef>* selection, const std::vector<KeyRef>& keys) {
  selection->insert(selection->end(), keys.begin(), keys.end());
  std::sort(selection->begin(), selection->end(), [](const KeyRef& a, const KeyRef& b) {
    return a.bone != b.bone ? a.bone < b.bone : a.time < b.time;
  });
  selection->erase(std::unique(selection->begin(), selection->end()), selection->end());
}

// The keys of the diamond under `p`, or none.
std::vector<KeyRef> KeysAt(const view::TimelineLayout& layout, const view::DopeSheet& sheet,
                           view::ScreenPoint p) {
  const int hit = layout.KeyAt(sheet.keys, p);
  if (hit < 0) return {};
  return view::KeysOfDiamonds(sheet, std::span<const int>(&hit, 1));
}

// The box from the press to the mouse, kept inside the time area.
view::ScreenRect SelectionBox(const ImVec2& min, const ImVec2& max) {
  const ImGuiIO& io = ImGui::GetIO();
  const ImVec2 a = io.MouseClickedPos[0];
  const ImVec2 b(std::clamp(io.MousePos.x, min.x, max.x), std::clamp(io.MousePos.y, min.y, max.y));
  return {ToPoint(a), ToPoint(b)};
}

// The key selection a box drag gives: the keys inside, added to the selection with Shift.
std::vector<KeyRef> BoxSelection(const edit::Editor& editor, const view::TimelineLayout& layout,
                                 const view::DopeSheet& sheet, const view::ScreenRect& box) {
  const std::vector<int> inside = layout.KeysInRect(sheet.keys, box);
  const std::vector<KeyRef> keys = view::KeysOfDiamonds(sheet, inside);
  if (!ImGui::GetIO().KeyShift) return keys;
  std::vector<KeyRef> selection = editor.selection().keys;
  AddKeys(&selection, keys);
  return selection;
}

Gesture Press(edit::Editor& editor, const view::TimelineLayout& layout,
              const view::DopeSheet& sheet) {
  const std::vector<KeyRef> keys =
      KeysAt(layout, sheet, ToPoint(ImGui::GetIO().MouseClickedPos[0]));
  if (keys.empty()) return Gesture::kBoxSelect;
  std::vector<KeyRef>& selection = editor.selection().keys;
  if (ImGui::GetIO().KeyShift) {
    AddKeys(&selection, keys);
    return Gesture::kPressedKey;
  }
  const bool all_selected = std::all_of(keys.begin(), keys.end(),
                                        [&](const KeyRef& k) { return IsSelected(selection, k); });
  if (all_selected) return Gesture::kPressedSelectedKey;
  selection = keys;
  return Gesture::kPressedKey;
}

// Moves the selected keys by the mouse's horizontal travel since the press.
void UpdateMove(edit::Editor& editor, const view::TimelineLayout& layout) {
  const ImGuiIO& io = ImGui::GetIO();
  const double dx = io.MousePos.x - io.MouseClickedPos[0].x;
  const bool snap = !io.KeyAlt;
  editor.UpdateMoveKeys(layout.PixelsToSeconds(dx), snap);
  ImGui::SetTooltip(snap ? "%+.1f frames, keys snapped to frames" : "%+.1f frames (Alt: no snap)",
                    dx / layout.pixels_per_frame());
}

Gesture Hold(edit::Editor& editor, const view::TimelineLayout& layout, Gesture gesture) {
  if (gesture == Gesture::kPressedKey || gesture == Gesture::kPressedSelectedKey) {
    if (!DraggedPastThreshold()) return gesture;
    ItemDrag drag;
    if (editor.selection().keys.empty() || !drag.Begin(editor, [&] { editor.BeginMoveKeys(); })) {
      return Gesture::kCancelled;
    }
    gesture = Gesture::kMovingKeys;
  }
  if (gesture != Gesture::kMovingKeys) return gesture;
  ItemDrag drag(ItemDrag::Phase::kOpen);
  if (!drag.Hold(editor, DragCancelPressed())) return Gesture::kCancelled;
  UpdateMove(editor, layout);
  return gesture;
}

void Release(edit::Editor& editor, const view::TimelineLayout& layout, const view::DopeSheet& sheet,
             const ImVec2& min, const ImVec2& max, Gesture gesture) {
  std::vector<KeyRef>& selection = editor.selection().keys;
  switch (gesture) {
    case Gesture::kPressedSelectedKey:
      selection = KeysAt(layout, sheet, ToPoint(ImGui::GetIO().MouseClickedPos[0]));
      break;
    case Gesture::kMovingKeys:
      ItemDrag(ItemDrag::Phase::kOpen).End(editor);
      break;
    case Gesture::kBoxSelect:
      if (DraggedPastThreshold()) {
        selection = BoxSelection(editor, layout, sheet, SelectionBox(min, max));
      } else if (!ImGui::GetIO().KeyShift) {
        selection.clear();
      }
      break;
    default:
      break;
  }
}

// The mouse in the time area [min, max]: an invisible button owns it; returns the gesture.
Gesture HandleTimeAreaMouse(edit::Editor& editor, const view::TimelineLayout& layout,
                            const view::DopeSheet& sheet, const ImVec2& min, const ImVec2& max) {
  GestureState state;
  ImGui::SetCursorScreenPos(min);
  ImGui::InvisibleButton("dope sheet", ImVec2(max.x - min.x, max.y - min.y));
  Gesture gesture = state.get();
  if (ImGui::IsItemActivated()) gesture = Press(editor, layout, sheet);
  if (ImGui::IsItemActive()) gesture = Hold(editor, layout, gesture);
  if (ImGui::IsItemDeactivated()) {
    Release(editor, layout, sheet, min, max, gesture);
    gesture = Gesture::kNone;
  }
  state.set(gesture);
  return gesture;
}

// A click on a row's name selects its bone.
void HandleNameClicks(edit::Editor& editor, const view::TimelineLayout& layout,
                      const view::DopeSheet& sheet, const ImVec2& min, const ImVec2& max) {
  ImGui::SetCursorScreenPos(min);
  ImGui::InvisibleButton("bone names", ImVec2(max.x - min.x, max.y - min.y));
  if (!ImGui::IsItemClicked()) return;
  const int row = layout.YToRow(ImGui::GetIO().MousePos.y);
  if (row <= 0 || row >= static_cast<int>(sheet.row_bones.size())) return;
  editor.selection().bones = {sheet.row_bones[static_cast<size_t>(row)]};
}

std::string RowName(const edit::Editor& editor, int bone) {
  if (bone == view::kSummaryRowBone) return "Summary";
  return editor.document().rig().skeleton.bone(bone).name;
}

// One band of rows from y0 to y1 (screen pixels): the sheet colour, the playback range
// [r0, r1) lighter, under `tint` (0: none).
void FillBand(ImDrawList* draw_list, float x_min, float x_max, float r0, float r1, float y0,
              float y1, ImU32 tint) {
  if (y1 <= y0) return;
  const ImU32 sheet = tint == 0 ? kSheetColor : OpaqueOver(kSheetColor, tint);
  const ImU32 range = tint == 0 ? kRangeColor : OpaqueOver(kRangeColor, tint);
  FillWithSpan(draw_list, ImVec2(x_min, y0), ImVec2(x_max, y1), r0, r1, sheet, range);
}

// Backgrounds: the playback range lighter, every other row and the selected bones' rows tinted.
// Each pixel is filled once, opaque (flat_fill.h).
void DrawRowBackgrounds(const edit::Editor& editor, const view::TimelineLayout& layout,
                        const view::DopeSheet& sheet, const ImVec2& min, const ImVec2& max) {
  ImDrawList* draw_list = ImGui::GetWindowDrawList();
  const float x0 = static_cast<float>(layout.x0());
  const animation::TimeRange& range = editor.document().state().range;
  const float r0 = std::max(x0, static_cast<float>(layout.FrameToX(range.start_frame)));
  const float r1 = std::min(max.x, static_cast<float>(layout.FrameToX(range.end_frame)));
  const std::vector<int>& bones = editor.selection().bones;
  float y = min.y;  // filled above y
  for (int row = layout.first_row(); row < static_cast<int>(sheet.row_bones.size()); ++row) {
    const float top = std::max(y, static_cast<float>(layout.RowTop(row)));
    if (top >= max.y) break;
    const float bottom = std::min(max.y, top + static_cast<float>(layout.row_height()));
    FillBand(draw_list, min.x, max.x, r0, r1, y, top, 0);
    const int bone = sheet.row_bones[static_cast<size_t>(row)];
    const ImU32 tint = std::find(bones.begin(), bones.end(), bone) != bones.end()
                           ? kSelectedRowColor
                       : row % 2 == 1 ? kOddRowColor
                                      : 0;
    FillBand(draw_list, min.x, max.x, r0, r1, top, bottom, tint);
    y = bottom;
  }
  FillBand(draw_list, min.x, max.x, r0, r1, y, max.y, 0);
}

void DrawNames(const edit::Editor& editor, const view::TimelineLayout& layout,
               const view::DopeSheet& sheet, const ImVec2& min, const ImVec2& max) {
  ImDrawList* draw_list = ImGui::GetWindowDrawList();
  draw_list->PushClipRect(min, ImVec2(static_cast<float>(layout.x0()), max.y), true);
  const std::vector<int>& bones = editor.selection().bones;
  const float text_offset =
      0.5F * (static_cast<float>(layout.row_height()) - ImGui::GetTextLineHeight());
  for (int row = layout.first_row(); row < static_cast<int>(sheet.row_bones.size()); ++row) {
    const float top = static_cast<float>(layout.RowTop(row));
    if (top >= max.y) break;
    const int bone = sheet.row_bones[static_cast<size_t>(row)];
    const bool selected = std::find(bones.begin(), bones.end(), bone) != bones.end();
    draw_list->AddText(ImVec2(min.x + kNameInset, top + text_offset),
                       selected ? kSelectedNameColor : kNameColor, RowName(editor, bone).c_str());
  }
  draw_list->PopClipRect();
}

void DrawDiamonds(const view::TimelineLayout& layout, const view::DopeSheet& sheet,
                  const std::vector<bool>& selected, const ImVec2& min, const ImVec2& max) {
  ImDrawList* draw_list = ImGui::GetWindowDrawList();
  const float x0 = static_cast<float>(layout.x0());
  draw_list->PushClipRect(ImVec2(x0, min.y), max, true);
  const float radius = static_cast<float>(layout.key_radius());
  for (size_t i = 0; i < sheet.keys.size(); ++i) {
    const view::ScreenPoint c = layout.KeyCenter(sheet.keys[i]);
    if (c.x < x0 - radius || c.x > max.x + radius) continue;
    if (c.y < min.y - radius || c.y > max.y + radius) continue;
    const ImU32 fill = selected[i]              ? kSelectedKeyColor
                       : sheet.keys[i].row == 0 ? kSummaryKeyColor
                                                : kKeyColor;
    DrawKeyDiamond(draw_list,
                   ImVec2(std::floor(static_cast<float>(c.x)) + 0.5F,
                          std::floor(static_cast<float>(c.y)) + 0.5F),
                   radius, fill);
  }
  draw_list->PopClipRect();
}

}  // namespace

void DrawDopeSheet(edit::Editor& editor, const view::TimelineLayout& layout, const ImVec2& min,
                   const ImVec2& max) {
  const ImVec2 time_min(static_cast<float>(layout.x0()), min.y);
  if (max.x <= time_min.x || max.y <= min.y) return;
  const view::DopeSheet picked = view::BuildDopeSheet(editor.document().state().clip);
  const Gesture gesture = HandleTimeAreaMouse(editor, layout, picked, time_min, max);
  HandleNameClicks(editor, layout, picked, min, ImVec2(time_min.x, max.y));
  // Drawn as the clip is after this frame's edits (a key drag moves keys).
  const view::DopeSheet sheet = view::BuildDopeSheet(editor.document().state().clip);
  DrawRowBackgrounds(editor, layout, sheet, min, max);
  DrawNames(editor, layout, sheet, min, max);
  const bool boxing = gesture == Gesture::kBoxSelect && DraggedPastThreshold();
  const view::ScreenRect box = SelectionBox(time_min, max);
  const std::vector<KeyRef> shown =
      boxing ? BoxSelection(editor, layout, sheet, box) : editor.selection().keys;
  DrawDiamonds(layout, sheet, view::SelectedDiamonds(sheet, shown), time_min, max);
  if (boxing) DrawSelectionBox(box);
  if (sheet.keys.empty()) {
    ImGui::GetWindowDrawList()->AddText(
        ImVec2(time_min.x + kNameInset, static_cast<float>(layout.RowTop(0)) + 2.0F), kHintColor,
        "No keys yet");
  }
}

}  // namespace marionette::app
