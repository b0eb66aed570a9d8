#include "app/ui/recovery_prompt.h"

#include <GLFW/glfw3.h>

#include <chrono>
#include <ctime>
#include <filesystem>

#include "app/ui/key_queue.h"
#include "core/base/printable_text.h"

namespace marionette::app {
namespace {

// "17:42:10" (local time).
std::string ClockTime(std::chrono::system_clock::time_point time) {
  const std::time_t t = std::chrono::system_clock::to_time_t(time);
  std::tm local{};
  localtime_r(&t, &local);
  char text[16];
  std::strftime(text, sizeof(text), "%H:%M:%S", &local);
  return text;
}

// A button whose centre goes to `buttons` under its label; true when clicked.
bool Button(const char* label, std::map<std::string, ImVec2>* buttons) {
  const bool clicked = ImGui::Button(label);
  const ImVec2 min = ImGui::GetItemRectMin(), max = ImGui::GetItemRectMax();
  (*buttons)[label] = ImVec2(0.5F * (min.x + max.x), 0.5F * (min.y + max.y));
  return clicked;
}

}  // namespace

std::optional<RecoveryAnswer> DrawRecoveryPrompt(const edit::RecoveryEntry& entry,
                                                 std::map<std::string, ImVec2>* buttons) {
  if (!ImGui::IsPopupOpen(kRecoveryPopup)) ImGui::OpenPopup(kRecoveryPopup);
  if (!ImGui::BeginPopupModal(kRecoveryPopup, nullptr, ImGuiWindowFlags_AlwaysAutoResize)) {
    return std::nullopt;
  }
  const std::string name = std::filesystem::path(entry.document).filename().string();
  ImGui::TextUnformatted(PrintableText(name + " has unsaved changes from " +
                                       ClockTime(entry.written) +
                                       " (autosaved), newer than the saved file.")
                             .c_str());
  ImGui::TextDisabled("%s", PrintableText(entry.path).c_str());
  std::optional<RecoveryAnswer> answer;
  if (Button("Recover", buttons) || PressedThisFrame(GLFW_KEY_ENTER)) {
    answer = RecoveryAnswer::kRecover;
  }
  ImGui::SameLine();
  if (Button("Open Saved File", buttons) || PressedThisFrame(GLFW_KEY_ESCAPE)) {
    answer = RecoveryAnswer::kOpenSaved;
  }
  ImGui::SameLine();
  if (Button("Discard", buttons)) answer = RecoveryAnswer::kDiscard;
  if (answer) ImGui::CloseCurrentPopup();
  ImGui::EndPopup();
  return answer;
}

}  // namespace marionette::app
