#include "app/ui/timeline_transport.h"

#include <imgui.h>

#include <algorithm>
#include <string>
#include <vector>

namespace marionette::app {
namespace {

constexpr float kFrameFieldWidth = 110.0F;  // screen pixels
constexpr float kGroupSpacing = 20.0F;      // between groups of controls, screen pixels
constexpr ImU32 kPlayingColor = IM_COL32(215, 115, 25, 255);

// A button with a tooltip; returns whether it was clicked.
bool ButtonWithTip(const char* label, const char* tip, const ImVec2& size = ImVec2(0, 0)) {
  const bool clicked = ImGui::Button(label, size);
  if (ImGui::IsItemHovered()) ImGui::SetTooltip("%s", tip);
  return clicked;
}

void DrawJumpBackButtons(edit::Editor& editor) {
  if (ButtonWithTip("|<", "Jump to the start")) editor.JumpToStart();
  ImGui::SameLine();
  if (ButtonWithTip("<K", "Jump to the previous key")) editor.JumpToPreviousKey();
}

void DrawPlayButton(edit::Editor& editor) {
  const bool playing = editor.timeline().playing();
  // As wide as its longer label, so the row does not shift when it changes.
  const float width = ImGui::CalcTextSize("Pause").x + 2 * ImGui::GetStyle().FramePadding.x;
  if (playing) ImGui::PushStyleColor(ImGuiCol_Button, kPlayingColor);
  if (ButtonWithTip(playing ? "Pause###play" : "Play###play", playing ? "Pause playback" : "Play",
                    ImVec2(width, 0))) {
    editor.TogglePlay();
  }
  if (playing) ImGui::PopStyleColor();
}

void DrawJumpForwardButtons(edit::Editor& editor) {
  if (ButtonWithTip("K>", "Jump to the next key")) editor.JumpToNextKey();
  ImGui::SameLine();
  if (ButtonWithTip(">|", "Jump to the end")) editor.JumpToEnd();
}

// The frame nearest the playhead; typing a frame (Enter) or the +/- buttons move the playhead.
void DrawFrameField(edit::Editor& editor) {
  const animation::TimeRange& range = editor.document().state().range;
  int frame = editor.timeline().CurrentFrame(range);
  ImGui::AlignTextToFramePadding();
  ImGui::TextUnformatted("Frame");
  ImGui::SameLine();
  ImGui::SetNextItemWidth(kFrameFieldWidth);
  if (ImGui::InputInt("##frame", &frame, 1, 10, ImGuiInputTextFlags_EnterReturnsTrue)) {
    frame = std::clamp(frame, range.start_frame, range.end_frame);
    editor.SetPlayhead(edit::FrameToSeconds(frame, range.fps));
  }
}

constexpr float kClipPickerWidth = 160.0F;  // screen pixels

// The clip picker of a document with several clips (a glTF file's animations): picking one edits
// it instead, one undo step (Editor::SwitchClip).
void DrawClipPicker(edit::Editor& editor) {
  const std::vector<std::string> names = editor.ClipNames();
  if (names.size() < 2) return;
  ImGui::SameLine(0.0F, kGroupSpacing);
  ImGui::AlignTextToFramePadding();
  ImGui::TextUnformatted("Clip");
  ImGui::SameLine();
  ImGui::SetNextItemWidth(kClipPickerWidth);
  const int current = editor.clip_index();
  if (!ImGui::BeginCombo("##clip", names[static_cast<size_t>(current)].c_str())) return;
  for (int c = 0; c < static_cast<int>(names.size()); ++c) {
    const std::string label = names[static_cast<size_t>(c)] + "##clip" + std::to_string(c);
    if (ImGui::Selectable(label.c_str(), c == current) && c != current) editor.SwitchClip(c);
  }
  ImGui::EndCombo();
}

}  // namespace

void DrawTimelineTransport(edit::Editor& editor) {
  DrawJumpBackButtons(editor);
  ImGui::SameLine();
  DrawPlayButton(editor);
  ImGui::SameLine();
  DrawJumpForwardButtons(editor);
  ImGui::SameLine();
  bool loop = editor.timeline().looping();
  if (ImGui::Checkbox("Loop", &loop)) editor.SetLooping(loop);
  ImGui::SameLine(0.0F, kGroupSpacing);
  DrawFrameField(editor);
  ImGui::SameLine(0.0F, kGroupSpacing);
  const animation::TimeRange& range = editor.document().state().range;
  ImGui::Text("Range %d to %d, %.4g fps", range.start_frame, range.end_frame, range.fps);
  DrawClipPicker(editor);
}

}  // namespace marionette::app
