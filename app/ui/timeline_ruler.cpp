#include "app/ui/timeline_ruler.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace marionette::app {
namespace {

constexpr ImU32 kRulerColor = IM_COL32(38, 38, 42, 255);
constexpr ImU32 kRangeColor = IM_COL32(58, 58, 66, 255);
constexpr ImU32 kTickColor = IM_COL32(140, 140, 150, 255);
constexpr ImU32 kLabelColor = IM_COL32(210, 210, 215, 255);
constexpr ImU32 kPlayheadColor = IM_COL32(80, 150, 255, 255);
constexpr ImU32 kPlayheadTextColor = IM_COL32(255, 255, 255, 255);
// Screen pixels.
constexpr float kLabelGap = 10.0F;         // between one label's end and the next tick
constexpr float kMinorTickSpacing = 5.0F;  // closer unlabelled ticks are not drawn
constexpr float kMinorTickLength = 5.0F;
constexpr float kLabelInset = 3.0F;     // from a tick to its label
constexpr float kHandlePadding = 3.0F;  // around the playhead's frame number

// The width of the widest frame label in view, plus the gap after it.
float LabelSpacing(const view::TimelineLayout& layout) {
  char left[16], right[16];
  std::snprintf(left, sizeof(left), "%d", static_cast<int>(std::floor(layout.left_frame())));
  std::snprintf(right, sizeof(right), "%d", static_cast<int>(std::ceil(layout.RightFrame())));
  const float widest = std::max(ImGui::CalcTextSize(left).x, ImGui::CalcTextSize(right).x);
  return widest + kLabelInset + kLabelGap;
}

void DrawRangeBand(const edit::Editor& editor, const view::TimelineLayout& layout,
                   const ImVec2& min, const ImVec2& max) {
  const animation::TimeRange& range = editor.document().state().range;
  const float x0 = std::max(min.x, static_cast<float>(layout.FrameToX(range.start_frame)));
  const float x1 = std::min(max.x, static_cast<float>(layout.FrameToX(range.end_frame)));
  if (x1 > x0)
    ImGui::GetWindowDrawList()->AddRectFilled(ImVec2(x0, min.y), ImVec2(x1, max.y), kRangeColor);
}

// Labelled ticks every TickStep frames, unlabelled ones between them when they are not crowded.
void DrawTicks(const view::TimelineLayout& layout, const ImVec2& min, const ImVec2& max) {
  ImDrawList* draw_list = ImGui::GetWindowDrawList();
  const int major = layout.TickStep(LabelSpacing(layout));
  const int minor = view::MinorTickStep(major);
  const bool show_minor = minor < major && minor * layout.pixels_per_frame() >= kMinorTickSpacing;
  const long long step = show_minor ? minor : major;
  const long long first = static_cast<long long>(std::ceil(layout.left_frame() / step)) * step;
  const double last = layout.RightFrame();
  for (long long frame = first; frame <= last; frame += step) {
    const float x = std::floor(static_cast<float>(layout.FrameToX(static_cast<double>(frame))));
    if (frame % major != 0) {
      draw_list->AddLine(ImVec2(x, max.y - kMinorTickLength), ImVec2(x, max.y), kTickColor);
      continue;
    }
    draw_list->AddLine(ImVec2(x, min.y), ImVec2(x, max.y), kTickColor);
    char label[24];
    std::snprintf(label, sizeof(label), "%lld", frame);
    draw_list->AddText(ImVec2(x + kLabelInset, min.y + 1.0F), kLabelColor, label);
  }
}

// While the ruler is held, the playhead follows the whole frame under the mouse (in the range).
void Scrub(edit::Editor& editor, const view::TimelineLayout& layout) {
  if (!ImGui::IsItemActive()) return;
  const animation::TimeRange& range = editor.document().state().range;
  const int frame = std::clamp(layout.XToNearestFrame(ImGui::GetIO().MousePos.x), range.start_frame,
                               range.end_frame);
  const double t = edit::FrameToSeconds(frame, range.fps);
  if (t != editor.timeline().playhead()) editor.SetPlayhead(t);
}

}  // namespace

void DrawTimelineRuler(edit::Editor& editor, const view::TimelineLayout& layout, const ImVec2& min,
                       const ImVec2& max) {
  if (max.x <= min.x || max.y <= min.y) return;
  ImDrawList* draw_list = ImGui::GetWindowDrawList();
  draw_list->PushClipRect(min, max, true);
  draw_list->AddRectFilled(min, max, kRulerColor);
  DrawRangeBand(editor, layout, min, max);
  DrawTicks(layout, min, max);
  draw_list->PopClipRect();
  ImGui::SetCursorScreenPos(min);
  ImGui::InvisibleButton("ruler", ImVec2(max.x - min.x, max.y - min.y));
  Scrub(editor, layout);
}

void DrawPlayhead(const edit::Editor& editor, const view::TimelineLayout& layout, float top,
                  float ruler_bottom, float bottom) {
  const float x = std::floor(static_cast<float>(layout.TimeToX(editor.timeline().playhead())));
  const float left = static_cast<float>(layout.x0());
  const float right = static_cast<float>(layout.x0() + layout.width());
  if (x < left || x > right) return;
  ImDrawList* draw_list = ImGui::GetWindowDrawList();
  draw_list->PushClipRect(ImVec2(left, top), ImVec2(right, bottom), true);
  draw_list->AddLine(ImVec2(x, top), ImVec2(x, bottom), kPlayheadColor, 2.0F);
  char label[16];
  std::snprintf(label, sizeof(label), "%d",
                editor.timeline().CurrentFrame(editor.document().state().range));
  const ImVec2 text = ImGui::CalcTextSize(label);
  const float half = 0.5F * text.x + kHandlePadding;
  const float handle_top = std::max(top, ruler_bottom - text.y - 2 * kHandlePadding);
  draw_list->AddRectFilled(ImVec2(x - half, handle_top), ImVec2(x + half, ruler_bottom),
                           kPlayheadColor, 3.0F);
  draw_list->AddText(ImVec2(x - 0.5F * text.x, handle_top + kHandlePadding), kPlayheadTextColor,
                     label);
  draw_list->PopClipRect();
}

}  // namespace marionette::app
