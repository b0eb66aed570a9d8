#include "app/ui/file_browser.h"

#include <GLFW/glfw3.h>
#include <imgui.h>

#include <algorithm>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <system_error>

#include "app/ui/key_queue.h"
#include "core/io/file_kind.h"

namespace marionette::app {
namespace {

constexpr const char* kPopup = "File##browser";

// A row of the list: returns whether it was double-clicked (clicked: whether it was clicked).
bool Entry(const std::string& label, bool selected, bool* clicked) {
  *clicked = ImGui::Selectable(label.c_str(), selected, ImGuiSelectableFlags_AllowDoubleClick);
  return ImGui::IsItemHovered() && ImGui::IsMouseDoubleClicked(ImGuiMouseButton_Left);
}

}  // namespace

void FileBrowser::Open(Mode mode, const std::string& folder, const std::string& file_name) {
  mode_ = mode;
  std::error_code error;
  folder_ = folder.empty() ? std::filesystem::current_path(error).string() : folder;
  std::snprintf(name_, sizeof(name_), "%s", file_name.c_str());
  open_ = just_opened_ = focus_name_ = true;
  ReadFolder();
}

void FileBrowser::ReadFolder() {
  folders_.clear();
  files_.clear();
  error_.clear();
  std::error_code error;
  for (const auto& entry : std::filesystem::directory_iterator(folder_, error)) {
    const std::string name = entry.path().filename().string();
    if (name.empty() || name[0] == '.') continue;
    std::error_code kind_error;
    if (entry.is_directory(kind_error)) {
      folders_.push_back(name);
    } else if (entry.path().extension() == ".json" || io::IsBvhPath(name) || io::IsGltfPath(name)) {
      files_.push_back(name);
    }
  }
  if (error) error_ = folder_ + ": " + error.message();
  std::sort(folders_.begin(), folders_.end());
  std::sort(files_.begin(), files_.end());
}

bool FileBrowser::DrawEntries(std::string* accepted) {
  bool chosen = false, clicked = false;
  std::string enter;  // a folder to go into
  ImGui::BeginChild("entries", ImVec2(560, 300), true);
  if (Entry("../", false, &clicked)) enter = "..";
  for (const std::string& name : folders_) {
    if (Entry(name + "/", false, &clicked)) enter = name;
  }
  for (const std::string& name : files_) {
    const bool double_clicked = Entry(name, name == name_, &clicked);
    if (clicked || double_clicked) std::snprintf(name_, sizeof(name_), "%s", name.c_str());
    if (double_clicked) chosen = true;
  }
  ImGui::EndChild();
  if (!enter.empty()) {
    const std::filesystem::path folder(folder_);
    folder_ = (enter == ".." ? folder.parent_path() : folder / enter).string();
    ReadFolder();
  }
  if (chosen) *accepted = (std::filesystem::path(folder_) / name_).string();
  return chosen;
}

std::optional<std::string> FileBrowser::Draw() {
  if (!open_) return std::nullopt;
  if (just_opened_) {
    ImGui::OpenPopup(kPopup);
    just_opened_ = false;
  }
  std::optional<std::string> result;
  if (!ImGui::BeginPopupModal(kPopup, nullptr, ImGuiWindowFlags_AlwaysAutoResize)) {
    open_ = false;
    return result;
  }
  ImGui::TextUnformatted(mode_ == Mode::kOpen     ? "Open a rig or keyframe file"
                         : mode_ == Mode::kSaveAs ? "Save the keyframe file as"
                                                  : "Export as glTF 2.0 (.glb or .gltf)");
  ImGui::TextDisabled("%s", folder_.c_str());
  if (!error_.empty()) ImGui::TextColored(ImVec4(1, 0.4F, 0.3F, 1), "%s", error_.c_str());
  std::string accepted;
  bool accept = DrawEntries(&accepted);
  ImGui::SetNextItemWidth(460);
  if (focus_name_) {
    ImGui::SetKeyboardFocusHere();
    focus_name_ = false;
  }
  if (ImGui::InputText("##name", name_, sizeof(name_), ImGuiInputTextFlags_EnterReturnsTrue) ||
      PressedThisFrame(GLFW_KEY_ENTER) || PressedThisFrame(GLFW_KEY_KP_ENTER)) {
    accept = true;
  }
  ImGui::SameLine();
  const char* verb = mode_ == Mode::kOpen ? "Open" : mode_ == Mode::kSaveAs ? "Save" : "Export";
  if (ImGui::Button(verb)) accept = true;
  ImGui::SameLine();
  const bool cancel = ImGui::Button("Cancel") || PressedThisFrame(GLFW_KEY_ESCAPE);
  if (accept && name_[0] != '\0') {
    const std::filesystem::path typed(name_);
    result = accepted.empty()
                 ? (typed.is_absolute() ? typed : std::filesystem::path(folder_) / typed).string()
                 : accepted;
  }
  if (result || cancel) {
    open_ = false;
    ImGui::CloseCurrentPopup();
  }
  ImGui::EndPopup();
  return result;
}

}  // namespace marionette::app
