#include "app/ui/menu_bar.h"

#include <imgui.h>

namespace marionette::app {
namespace {

void FileMenu(const RecentFiles& recent, MenuChoice* choice) {
  if (!ImGui::BeginMenu("File")) return;
  if (ImGui::MenuItem("Open...", "Ctrl+O")) choice->action = Action::kOpen;
  if (ImGui::BeginMenu("Open Recent", !recent.files().empty())) {
    for (const std::string& file : recent.files()) {
      if (ImGui::MenuItem(file.c_str())) *choice = {Action::kOpen, file};
    }
    ImGui::EndMenu();
  }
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

MenuChoice DrawMenuBar(edit::Editor* editor, ViewOptions* view, const RecentFiles& recent) {
  MenuChoice choice;
  if (!ImGui::BeginMainMenuBar()) return choice;
  FileMenu(recent, &choice);
  EditMenu(editor, &choice);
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
