#include "app/ui/properties_panel.h"

#include <GLFW/glfw3.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <string>
#include <vector>

#include "app/tools/item_drag.h"
#include "app/ui/key_queue.h"
#include "app/ui/panel_window.h"

namespace marionette::app {
namespace {

constexpr std::array<const char*, 3> kChannelLabels = {"theta1 twist", "theta2 bend",
                                                       "theta3 twist"};
constexpr ImU32 kKeyedColor = IM_COL32(255, 170, 40, 255);
constexpr ImU32 kDimColor = IM_COL32(150, 150, 150, 255);

bool HasKeyAtPlayhead(const edit::Editor& editor, int bone) {
  const animation::Track* track = editor.document().state().clip.FindTrack(bone);
  if (track == nullptr) return false;
  const double t = editor.timeline().playhead();
  for (const animation::Key& key : track->keys) {
    if (std::abs(key.time - t) <= animation::kSameKeyTime) return true;
  }
  return false;
}

// The rotation sliders' drag (ItemDrag) and which slider opened it: 0 for none, else its
// channel + 1. Both live in the window's ImGui storage from one frame to the next (the panel
// holds no state of its own).
class SliderDrag {
 public:
  explicit SliderDrag(edit::Editor& editor)
      : editor_(editor),
        owner_id_(ImGui::GetID("rotate slider owner")),
        phase_id_(ImGui::GetID("rotate slider drag")),
        owner_(ImGui::GetStateStorage()->GetInt(owner_id_, 0)),
        drag_(static_cast<ItemDrag::Phase>(ImGui::GetStateStorage()->GetInt(phase_id_, 0))) {}
  ~SliderDrag() {
    ImGui::GetStateStorage()->SetInt(owner_id_, owner_);
    ImGui::GetStateStorage()->SetInt(phase_id_, static_cast<int>(drag_.phase()));
  }
  SliderDrag(const SliderDrag&) = delete;
  SliderDrag& operator=(const SliderDrag&) = delete;

  // Closes a drag whose slider went away without being released (the active bone changed), and
  // cancels the drag on Esc (the slider stays active until released, but changes nothing more).
  void Settle() {
    if (owner_ == 0) return;
    if (!ImGui::IsAnyItemActive()) {
      drag_.End(editor_);
      owner_ = 0;
    } else {
      drag_.Hold(editor_, PressedThisFrame(GLFW_KEY_ESCAPE));
    }
  }

  // After the slider of `channel` of `bone`, whose value is now xzx[channel].
  void Track(int bone, int channel, const Vec3& xzx, bool changed) {
    if (ImGui::IsItemActivated() && drag_.Begin(editor_, [&] { editor_.BeginRotate(bone); })) {
      owner_ = channel + 1;
    }
    const bool mine = owner_ == channel + 1 && drag_.open() && editor_.dragging();
    if (mine && (changed || ImGui::IsItemDeactivatedAfterEdit())) editor_.UpdateRotate(xzx);
    if (ImGui::IsItemDeactivated() && owner_ == channel + 1) {
      drag_.End(editor_);
      owner_ = 0;
    }
  }

 private:
  edit::Editor& editor_;
  ImGuiID owner_id_, phase_id_;
  int owner_;
  ItemDrag drag_;
};

void DrawBoneHeader(const edit::Editor& editor, int bone) {
  const rig::Skeleton& skeleton = editor.document().rig().skeleton;
  ImGui::Text("Bone: %s", skeleton.bone(bone).name.c_str());
  const int parent = skeleton.bone(bone).parent;
  if (parent < 0) {
    ImGui::TextUnformatted("Parent: none (root)");
  } else {
    ImGui::Text("Parent: %s", skeleton.bone(parent).name.c_str());
  }
}

// Three sliders, degrees, each within the bone's limits; a locked channel is shown disabled.
void DrawRotationSliders(edit::Editor& editor, int bone, SliderDrag& drag) {
  const rig::Bone& b = editor.document().rig().skeleton.bone(bone);
  Vec3 xzx = editor.CurrentPose()[static_cast<size_t>(bone)];
  ImGui::TextUnformatted("Rotation, degrees (twist-bend-twist)");
  ImGui::PushID(bone);
  for (int c = 0; c < 3; ++c) {
    const double lo = b.xzx_min[c], hi = b.xzx_max[c];
    double value = xzx[c];
    ImGui::BeginDisabled(lo == hi);
    const bool changed =
        ImGui::SliderScalar(kChannelLabels[static_cast<size_t>(c)], ImGuiDataType_Double, &value,
                            &lo, &hi, "%.1f", ImGuiSliderFlags_AlwaysClamp);
    ImGui::EndDisabled();
    xzx[c] = value;
    drag.Track(bone, c, xzx, changed);
  }
  ImGui::PopID();
  if (ImGui::Button("Reset rotation (Alt+R)")) editor.ResetBone(bone);
}

void DrawLimits(const rig::Bone& bone) {
  ImGui::TextUnformatted("Limits, degrees:");
  for (int c = 0; c < 3; ++c) {
    const char* label = kChannelLabels[static_cast<size_t>(c)];
    if (bone.xzx_min[c] == bone.xzx_max[c]) {
      ImGui::TextColored(ImColor(kDimColor), "  %s: locked at %.1f", label, bone.xzx_min[c]);
    } else {
      ImGui::Text("  %s: %.1f to %.1f", label, bone.xzx_min[c], bone.xzx_max[c]);
    }
  }
}

// The fast IK solver's stiffness and preferred bend of the bone, when it has any.
void DrawIkTuning(const rig::Bone& bone) {
  if (bone.stiffness != Vec3::Zero()) {
    ImGui::Text("IK stiffness: %.2f, %.2f, %.2f", bone.stiffness.x(), bone.stiffness.y(),
                bone.stiffness.z());
    if (ImGui::IsItemHovered()) {
      ImGui::SetTooltip(
          "0 moves freely, 1 never moves: a stiff channel moves only when the\n"
          "softer ones cannot reach the target");
    }
  }
  if (bone.preferred_xzx) {
    ImGui::Text("Preferred bend: %.0f, %.0f, %.0f", bone.preferred_xzx->x(),
                bone.preferred_xzx->y(), bone.preferred_xzx->z());
  }
}

// The handle's chain length and pin: one undo step per change.
void DrawHandleSetup(edit::Editor& editor, const rig::IkHandleSetup& handle) {
  int chain = handle.chain;
  ImGui::SetNextItemWidth(100);
  if (ImGui::InputInt("Chain length", &chain))
    editor.SetHandleChain(handle.bone, std::max(chain, 0));
  if (ImGui::IsItemHovered()) {
    ImGui::SetTooltip("Bones a drag of this handle moves above its own (0: up to the root)");
  }
  ImGui::SameLine();
  ImGui::TextColored(ImColor(kDimColor), "%s", handle.chain == 0 ? "(to the root)" : "");
  bool position_only = handle.position_only;
  ImGui::BeginDisabled(!handle.pinned);
  if (ImGui::Checkbox("Position only", &position_only)) {
    editor.SetPinPositionOnly(handle.bone, position_only);
  }
  ImGui::EndDisabled();
  if (ImGui::IsItemHovered(ImGuiHoveredFlags_AllowWhenDisabled)) {
    ImGui::SetTooltip(
        "A pin holds its bone's position and orientation (planted);\n"
        "position only holds the tip and lets the bone turn about it");
  }
}

void DrawHandleControls(edit::Editor& editor, int bone) {
  const rig::IkHandleSetup* handle = rig::FindHandle(editor.document().state().handles, bone);
  bool has_handle = handle != nullptr;
  bool pinned = handle != nullptr && handle->pinned;
  if (ImGui::Checkbox("IK handle", &has_handle)) editor.ToggleHandle(bone);
  ImGui::SameLine();
  ImGui::BeginDisabled(handle == nullptr);
  if (ImGui::Checkbox("Pinned", &pinned)) editor.TogglePin(bone);
  ImGui::EndDisabled();
  // A copy: the commands above may have replaced the handle list.
  if (const rig::IkHandleSetup* now = rig::FindHandle(editor.document().state().handles, bone)) {
    DrawHandleSetup(editor, rig::IkHandleSetup(*now));
  }
}

void DrawKeyState(const edit::Editor& editor, int bone) {
  const int frame = editor.timeline().CurrentFrame(editor.document().state().range);
  if (HasKeyAtPlayhead(editor, bone)) {
    ImGui::TextColored(ImColor(kKeyedColor), "Keyed at the playhead (frame %d)", frame);
  } else {
    ImGui::Text("No key at the playhead (frame %d)", frame);
  }
  if (!editor.document().state().pose_override.empty()) {
    ImGui::PushStyleColor(ImGuiCol_Text, kDimColor);
    ImGui::TextWrapped("The pose is edited but not keyed: it is lost when the playhead moves.");
    ImGui::PopStyleColor();
  }
}

void DrawActiveBone(edit::Editor& editor, SliderDrag& drag) {
  const int bone = editor.selection().active_bone();
  if (bone < 0) {
    ImGui::TextWrapped("No bone selected. Click a bone in the viewport or the outliner.");
    return;
  }
  DrawBoneHeader(editor, bone);
  ImGui::Separator();
  DrawRotationSliders(editor, bone, drag);
  DrawLimits(editor.document().rig().skeleton.bone(bone));
  DrawIkTuning(editor.document().rig().skeleton.bone(bone));
  ImGui::Separator();
  DrawHandleControls(editor, bone);
  DrawKeyState(editor, bone);
}

// Every IK handle: its bone (a button that selects it) and a pin toggle.
void DrawHandleList(edit::Editor& editor) {
  // A copy: toggling a pin replaces the document's handle list.
  const std::vector<rig::IkHandleSetup> handles = editor.document().state().handles;
  ImGui::Text("IK handles (%d)", static_cast<int>(handles.size()));
  if (handles.empty()) {
    ImGui::TextColored(ImColor(kDimColor), "None. Tick \"IK handle\" on a bone to add one.");
    return;
  }
  constexpr ImGuiTableFlags kTableFlags = ImGuiTableFlags_RowBg | ImGuiTableFlags_BordersInnerV;
  if (!ImGui::BeginTable("IK handles", 2, kTableFlags)) return;
  ImGui::TableSetupColumn("Bone");
  ImGui::TableSetupColumn("Pinned", ImGuiTableColumnFlags_WidthFixed);
  for (const rig::IkHandleSetup& handle : handles) {
    ImGui::PushID(handle.bone);
    ImGui::TableNextRow();
    ImGui::TableNextColumn();
    const std::string& name = editor.document().rig().skeleton.bone(handle.bone).name;
    const bool active = editor.selection().active_bone() == handle.bone;
    if (ImGui::Selectable(name.c_str(), active)) editor.selection().bones = {handle.bone};
    ImGui::TableNextColumn();
    bool pinned = handle.pinned;
    if (ImGui::Checkbox("Pinned", &pinned)) editor.TogglePin(handle.bone);
    ImGui::PopID();
  }
  ImGui::EndTable();
}

}  // namespace

void DrawPropertiesPanel(edit::Editor& editor, const ImVec2& pos, const ImVec2& size) {
  const bool visible = BeginPanelWindow("Properties", pos, size);
  SliderDrag drag(editor);
  drag.Settle();
  if (visible) {
    DrawActiveBone(editor, drag);
    ImGui::Separator();
    ImGui::Checkbox("Auto key", &editor.auto_key);
    if (ImGui::IsItemHovered()) {
      ImGui::SetTooltip("Key the changed bones at the playhead when a pose drag ends");
    }
    ImGui::Separator();
    DrawHandleList(editor);
  }
  ImGui::End();
}

}  // namespace marionette::app
