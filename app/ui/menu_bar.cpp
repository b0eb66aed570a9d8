#include "app/ui/menu_bar.h"

#include <imgui.h>

#include <chrono>
#include <ctime>
#include <filesystem>
#include <string>

#include "app/ui/panel_window.h"
#include "core/base/printable_text.h"

namespace marionette::app {
namespace {

// "wave.keys.json  17:42:10  /home/ann/walk/": a recovery file's document, when it was written
// (local time, with the date when not today) and the document's folder.
std::string RecoveryLabel(const edit::RecoveryEntry& entry) {
  const std::time_t written = std::chrono::system_clock::to_time_t(entry.written);
  const std::time_t now = std::time(nullptr);
  std::tm when{}, today{};
  localtime_r(&written, &when);
  localtime_r(&now, &today);
  const bool same_day = when.tm_year == today.tm_year && when.tm_yday == today.tm_yday;
  char time[32];
  std::strftime(time, sizeof(time), same_day ? "%H:%M:%S" : "%Y-%m-%d %H:%M", &when);
  const std::filesystem::path document(entry.document);
  return document.filename().string() + "  " + time + "  " + document.parent_path().string() + "/";
}

void RecoverMenu(const std::vector<edit::RecoveryEntry>& recoveries, MenuChoice* choice) {
  if (!ImGui::BeginMenu("Recover Last Session", !recoveries.empty())) return;
  for (const edit::RecoveryEntry& entry : recoveries) {
    const std::string label = PrintableText(RecoveryLabel(entry));
    if (ImGui::MenuItem(label.c_str())) *choice = {Action::kOpen, entry.path};
    if (ImGui::IsItemHovered()) {
      ImGui::SetTooltip("%s", entry.newer_than_document
                                  ? "Unsaved changes, newer than the saved file"
                                  : "Older than the saved file");
    }
  }
  ImGui::EndMenu();
}

void FileMenu(const RecentFiles& recent, const std::vector<edit::RecoveryEntry>& recoveries,
              MenuChoice* choice) {
  if (!ImGui::BeginMenu("File")) return;
  if (ImGui::MenuItem("Open...", "Ctrl+O")) choice->action = Action::kOpen;
  if (ImGui::BeginMenu("Open Recent", !recent.files().empty())) {
    for (const std::string& file : recent.files()) {
      if (ImGui::MenuItem(file.c_str())) *choice = {Action::kOpen, file};
    }
    ImGui::EndMenu();
  }
  RecoverMenu(recoveries, choice);
  if (ImGui::MenuItem("Save", "Ctrl+S")) choice->action = Action::kSave;
  if (ImGui::MenuItem("Save As...", "Ctrl+Shift+S")) choice->action = Action::kSaveAs;
  ImGui::Separator();
  if (ImGui::MenuItem("Export glTF...")) choice->action = Action::kExport;
  ImGui::Separator();
  if (ImGui::MenuItem("Quit", "Ctrl+Q")) choice->action = Action::kQuit;
  ImGui::EndMenu();
}

// One menu item: `action` when clicked.
void Item(const char* label, const char* keys, Action action, MenuChoice* choice,
          bool enabled = true) {
  if (ImGui::MenuItem(label, keys, false, enabled)) choice->action = action;
}

void EditMenu(edit::Editor* editor, MenuChoice* choice) {
  if (!ImGui::BeginMenu("Edit")) return;
  Item("Undo", "Ctrl+Z", Action::kUndo, choice, editor->history().CanUndo());
  Item("Redo", "Ctrl+Shift+Z", Action::kRedo, choice, editor->history().CanRedo());
  ImGui::Separator();
  Item("Insert Keys", "I", Action::kInsertKey, choice);
  Item("Delete Keys at Frame", "Alt+I", Action::kDeleteKey, choice);
  Item("Reset Rotation", "Alt+R", Action::kResetRotation, choice);
  ImGui::Separator();
  Item("Copy Pose", "Ctrl+C", Action::kCopyPose, choice);
  Item("Paste Pose", "Ctrl+V", Action::kPastePose, choice);
  Item("Paste Pose Mirrored", "Ctrl+Shift+V", Action::kPastePoseMirrored, choice);
  ImGui::Separator();
  Item("Add/Remove IK Handle", "Shift+I", Action::kToggleIkHandle, choice);
  Item("Pin/Unpin IK Handle", "Shift+P", Action::kToggleIkPin, choice);
  ImGui::Separator();
  ImGui::MenuItem("Auto Key", nullptr, &editor->auto_key);
  ImGui::EndMenu();
}

void InterpolationItems(edit::Editor* editor, bool enabled) {
  if (!ImGui::BeginMenu("Interpolation", enabled)) return;
  using animation::Interpolation;
  if (ImGui::MenuItem("Catmull-Rom")) editor->SetKeyInterpolation(Interpolation::kCatmullRom);
  if (ImGui::MenuItem("Bézier")) editor->SetKeyInterpolation(Interpolation::kBezier);
  if (ImGui::MenuItem("Linear")) editor->SetKeyInterpolation(Interpolation::kLinear);
  if (ImGui::MenuItem("Step")) editor->SetKeyInterpolation(Interpolation::kStep);
  ImGui::EndMenu();
}

void EaseItems(edit::Editor* editor, bool enabled) {
  if (!ImGui::BeginMenu("Ease", enabled)) return;
  if (ImGui::MenuItem("Ease In")) editor->ApplyEase(edit::EasePreset::kEaseIn);
  if (ImGui::MenuItem("Ease Out")) editor->ApplyEase(edit::EasePreset::kEaseOut);
  if (ImGui::MenuItem("Ease In-Out")) editor->ApplyEase(edit::EasePreset::kEaseInOut);
  if (ImGui::MenuItem("Linear")) editor->ApplyEase(edit::EasePreset::kLinear);
  ImGui::EndMenu();
}

void HandleTypeItems(edit::Editor* editor) {
  if (!ImGui::BeginMenu("Handle Type", !editor->selection().graph.empty())) return;
  for (const animation::HandleType type :
       {animation::HandleType::kAutoClamped, animation::HandleType::kAuto,
        animation::HandleType::kVector, animation::HandleType::kAligned,
        animation::HandleType::kFree}) {
    const std::string name(animation::HandleTypeName(type));
    if (ImGui::MenuItem(name.c_str(), "V")) editor->SetGraphHandleType(type);
  }
  ImGui::EndMenu();
}

// The selected keys' interpolation, ease and handles (the dope sheet's or the graph editor's
// selection), the breakdown and the graph editor.
void KeyMenu(edit::Editor* editor, ViewOptions* view, MenuChoice* choice) {
  if (!ImGui::BeginMenu("Key")) return;
  const bool keys = !editor->SelectedKeys().empty();
  InterpolationItems(editor, keys);
  EaseItems(editor, keys);
  HandleTypeItems(editor);
  ImGui::Separator();
  Item("Breakdown", "Shift+E", Action::kBreakdown, choice);
  ImGui::MenuItem("Graph Editor", "Ctrl+Tab", &view->graph_editor);
  ImGui::EndMenu();
}

void SkinningMenu(edit::Editor* editor) {
  if (!ImGui::BeginMenu("Skinning")) return;
  using skinning::SkinningMethod;
  if (ImGui::MenuItem("Linear Blend (LBS)", "Alt+K",
                      editor->skinning == SkinningMethod::kLinearBlend)) {
    editor->skinning = SkinningMethod::kLinearBlend;
  }
  if (ImGui::MenuItem("Dual Quaternion (DQS)", "Alt+K",
                      editor->skinning == SkinningMethod::kDualQuaternion)) {
    editor->skinning = SkinningMethod::kDualQuaternion;
  }
  ImGui::EndMenu();
}

void ViewMenu(edit::Editor* editor, ViewOptions* view, MenuChoice* choice) {
  if (!ImGui::BeginMenu("View")) return;
  Item("Frame Selection", "F", Action::kFrameSelection, choice);
  ImGui::MenuItem("Textures", "Alt+X", &view->textures);
  ImGui::MenuItem("Wireframe", "Alt+Z", &view->wireframe);
  ImGui::MenuItem("Weight Heat Map", "Alt+W", &view->heat_map);
  ImGui::MenuItem("Onion Skin", "Alt+O", &view->onion_skin);
  ImGui::MenuItem("Motion Trail", "Alt+T", &view->motion_trail);
  ImGui::MenuItem("Bones", nullptr, &view->bones);
  ImGui::MenuItem("Grid", nullptr, &view->grid);
  ImGui::Separator();
  SkinningMenu(editor);
  ImGui::EndMenu();
}

}  // namespace

MenuChoice DrawMenuBar(edit::Editor* editor, ViewOptions* view, const RecentFiles& recent,
                       const std::vector<edit::RecoveryEntry>& recoveries) {
  MenuChoice choice;
  if (!ImGui::BeginMainMenuBar()) return choice;
  // Its border's anti-aliased edge blends with what lies under the bar: a cleared background,
  // as under the panels, so every frame draws the same pixels there.
  const ImVec2 pos = ImGui::GetWindowPos(), size = ImGui::GetWindowSize();
  NotePanelArea(pos, ImVec2(pos.x + size.x, pos.y + size.y));
  FileMenu(recent, recoveries, &choice);
  EditMenu(editor, &choice);
  KeyMenu(editor, view, &choice);
  ViewMenu(editor, view, &choice);
  if (ImGui::BeginMenu("Help")) {
    Item("Shortcuts", "F1", Action::kShowShortcuts, &choice);
    if (ImGui::MenuItem("About")) choice.show_about = true;
    ImGui::EndMenu();
  }
  ImGui::EndMainMenuBar();
  return choice;
}

}  // namespace marionette::app
