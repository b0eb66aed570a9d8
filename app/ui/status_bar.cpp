#include "app/ui/status_bar.h"

#include <imgui.h>

#include <string>

#include "app/ui/panel_window.h"
#include "core/base/error_location.h"
#include "core/base/printable_text.h"

namespace marionette::app {
namespace {

const ImVec4 kWarning(1.0F, 0.7F, 0.2F, 1.0F);

// While the mouse holds still the solve goes on each frame, and the residual falls.
void DrawIk(const edit::Editor& editor, const Viewport& viewport) {
  const std::optional<ik::IkResult>& ik = viewport.last_ik();
  if (!ik.has_value()) {
    ImGui::TextDisabled("IK idle");
    return;
  }
  const std::string state = ik->stop_reason == ik::StopReason::kConverged ? "reached"
                            : editor.dragging()                           ? "solving..."
                                                : std::string(ik::StopReasonName(ik->stop_reason));
  ImGui::Text("IK %.0f us, %d iterations, residual %.2g m, %s", 1e6 * ik->seconds, ik->iterations,
              ik->residual, state.c_str());
}

void DrawSkinning(const edit::Editor& editor, const Viewport& viewport) {
  if (editor.skinning == skinning::SkinningMethod::kLinearBlend) {
    ImGui::TextDisabled("LBS skinning");
  } else if (viewport.nonrigid_bones() == 0) {
    ImGui::TextDisabled("DQS skinning (Alt+K)");
  } else {  // the warning, once for the rig, where the animator looks
    ImGui::TextColored(kWarning,
                       "DQS skinning: %d bones with scale or shear skin their vertices by LBS",
                       viewport.nonrigid_bones());
  }
}

}  // namespace

void DrawStatusBar(const edit::Editor& editor, const Viewport& viewport, double frame_ms,
                   const AutosaveNote& autosave, float y, float width, float height) {
  ImGui::PushStyleVar(ImGuiStyleVar_WindowPadding, ImVec2(8, 4));
  BeginPanelWindow("##status", ImVec2(0, y), ImVec2(width, height), ImGuiWindowFlags_NoDecoration);
  if (frame_ms > 0) {
    ImGui::Text("frame %.1f ms", frame_ms);
  } else {
    ImGui::TextDisabled("frame -- ms");  // nothing played or dragged yet
  }
  ImGui::SameLine(0, 24);
  DrawIk(editor, viewport);
  ImGui::SameLine(0, 24);
  DrawSkinning(editor, viewport);
  ImGui::SameLine(0, 24);
  ImGui::Text("%s", BaseName(editor.document().path()).c_str());
  if (editor.dirty()) {
    ImGui::SameLine();
    ImGui::TextColored(kWarning, "* unsaved changes");
  }
  if (!autosave.text.empty()) {
    ImGui::SameLine(0, 24);
    if (autosave.failed) {
      ImGui::TextColored(kWarning, "%s", PrintableText(autosave.text).c_str());
    } else {
      ImGui::TextDisabled("%s", autosave.text.c_str());
    }
  }
  ImGui::End();
  ImGui::PopStyleVar();
}

}  // namespace marionette::app
