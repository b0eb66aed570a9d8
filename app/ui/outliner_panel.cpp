#include "app/ui/outliner_panel.h"

#include <algorithm>
#include <cstdint>
#include <vector>

#include "app/ui/key_diamond.h"
#include "app/ui/panel_window.h"

namespace marionette::app {
namespace {

constexpr ImU32 kHandleColor = IM_COL32(90, 200, 230, 255);
constexpr ImU32 kPinnedColor = IM_COL32(240, 110, 90, 255);
constexpr float kMarkerDiamondRadius = 4.0F;  // screen pixels
constexpr float kIndentSpacing = 12.0F;       // per tree level, screen pixels (deep skeletons)

// The children of every bone and the roots, in index order.
struct Hierarchy {
  std::vector<std::vector<int>> children;  // #bones lists
  std::vector<int> roots;
};

Hierarchy BuildHierarchy(const rig::Skeleton& skeleton) {
  Hierarchy hierarchy;
  hierarchy.children.resize(static_cast<size_t>(skeleton.size()));
  for (int b = 0; b < skeleton.size(); ++b) {
    const int parent = skeleton.bone(b).parent;
    if (parent < 0) {
      hierarchy.roots.push_back(b);
    } else {
      hierarchy.children[static_cast<size_t>(parent)].push_back(b);
    }
  }
  return hierarchy;
}

// Per bone: whether it is a strict ancestor of `bone` (all false when bone is -1).
std::vector<bool> AncestorsOf(const rig::Skeleton& skeleton, int bone) {
  std::vector<bool> ancestors(static_cast<size_t>(skeleton.size()), false);
  for (int b = bone < 0 ? -1 : skeleton.bone(bone).parent; b >= 0; b = skeleton.bone(b).parent) {
    ancestors[static_cast<size_t>(b)] = true;
  }
  return ancestors;
}

bool Contains(const std::vector<int>& bones, int bone) {
  return std::find(bones.begin(), bones.end(), bone) != bones.end();
}

// A click replaces the selection with `bone`; a toggle adds it (as the active bone) or removes it.
void ClickBone(edit::Selection* selection, int bone, bool toggle) {
  std::vector<int>& bones = selection->bones;
  if (!toggle) {
    bones = {bone};
  } else if (Contains(bones, bone)) {
    bones.erase(std::find(bones.begin(), bones.end(), bone));
  } else {
    bones.push_back(bone);
  }
}

// After the bone's label: "IK" (or "IK pinned") for a handle, a diamond for a keyed bone.
void DrawMarkers(const edit::Editor& editor, int bone) {
  if (const rig::IkHandleSetup* handle = rig::FindHandle(editor.document().state().handles, bone)) {
    ImGui::SameLine();
    if (handle->pinned) {
      ImGui::TextColored(ImColor(kPinnedColor), "IK pinned");
    } else {
      ImGui::TextColored(ImColor(kHandleColor), "IK");
    }
  }
  if (editor.document().state().clip.FindTrack(bone) != nullptr) {
    ImGui::SameLine();
    const float size = ImGui::GetTextLineHeight();
    const ImVec2 corner = ImGui::GetCursorScreenPos();
    ImGui::Dummy(ImVec2(size, size));
    DrawKeyDiamond(ImGui::GetWindowDrawList(),
                   ImVec2(corner.x + 0.5F * size, corner.y + 0.5F * size), kMarkerDiamondRadius,
                   kKeyColor);
  }
}

struct TreeContext {
  edit::Editor& editor;
  const Hierarchy& hierarchy;
  const std::vector<bool>& reveal;  // per bone: open it this frame (an ancestor of a new active)
  int scroll_to;                    // the bone to scroll into view, or -1
};

void DrawBone(const TreeContext& context, int bone) {
  edit::Selection& selection = context.editor.selection();
  const std::vector<int>& children = context.hierarchy.children[static_cast<size_t>(bone)];
  ImGuiTreeNodeFlags flags = ImGuiTreeNodeFlags_OpenOnArrow | ImGuiTreeNodeFlags_DefaultOpen;
  if (children.empty()) flags |= ImGuiTreeNodeFlags_Leaf | ImGuiTreeNodeFlags_NoTreePushOnOpen;
  if (Contains(selection.bones, bone)) flags |= ImGuiTreeNodeFlags_Selected;
  if (context.reveal[static_cast<size_t>(bone)]) ImGui::SetNextItemOpen(true);
  const char* name = context.editor.document().rig().skeleton.bone(bone).name.c_str();
  const bool open =
      ImGui::TreeNodeEx(reinterpret_cast<void*>(static_cast<intptr_t>(bone)), flags, "%s", name);
  if (ImGui::IsItemClicked() && !ImGui::IsItemToggledOpen()) {
    ClickBone(&selection, bone, ImGui::GetIO().KeyCtrl);
  }
  if (bone == context.scroll_to && !ImGui::IsItemVisible()) ImGui::SetScrollHereY();
  DrawMarkers(context.editor, bone);
  if (!open || children.empty()) return;
  for (const int child : children) DrawBone(context, child);
  ImGui::TreePop();
}

// The active bone when it differs from the one seen last frame (kept in the window's storage),
// else -1.
int NewActiveBone(const edit::Editor& editor) {
  ImGuiStorage* storage = ImGui::GetStateStorage();
  const ImGuiID id = ImGui::GetID("last active bone");
  const int active = editor.selection().active_bone();
  const int last = storage->GetInt(id, -1);
  storage->SetInt(id, active);
  return active != last ? active : -1;
}

}  // namespace

void DrawOutlinerPanel(edit::Editor& editor, const ImVec2& pos, const ImVec2& size) {
  if (BeginPanelWindow("Outliner", pos, size, ImGuiWindowFlags_HorizontalScrollbar)) {
    const rig::Skeleton& skeleton = editor.document().rig().skeleton;
    const Hierarchy hierarchy = BuildHierarchy(skeleton);
    const int new_active = NewActiveBone(editor);
    const std::vector<bool> reveal = AncestorsOf(skeleton, new_active);
    const TreeContext context{editor, hierarchy, reveal, new_active};
    ImGui::PushStyleVar(ImGuiStyleVar_IndentSpacing, kIndentSpacing);
    for (const int root : hierarchy.roots) DrawBone(context, root);
    ImGui::PopStyleVar();
  }
  ImGui::End();
}

int ParentOfSelection(const edit::Editor& editor) {
  const int active = editor.selection().active_bone();
  return active < 0 ? -1 : editor.document().rig().skeleton.bone(active).parent;
}

int FirstChildOfSelection(const edit::Editor& editor) {
  const int active = editor.selection().active_bone();
  if (active < 0) return -1;
  const std::vector<int> children = editor.document().rig().skeleton.Children(active);
  return children.empty() ? -1 : children.front();
}

}  // namespace marionette::app
