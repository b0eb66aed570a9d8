#include "app/ui/shortcuts.h"

#include <GLFW/glfw3.h>

#include <array>

#include "app/ui/key_queue.h"

namespace marionette::app {
namespace {

constexpr std::array<Shortcut, 46> kShortcuts = {{
    {"I", "insert keys for the selected bones (all without a selection)", Action::kInsertKey},
    {"Alt+I", "delete the keys at the current frame", Action::kDeleteKey},
    {"Space", "play / pause", Action::kPlayPause},
    {"Right / Left", "next / previous frame", Action::kNextFrame},
    {"Up / Down", "jump to the next / previous key", Action::kNextKey},
    {"Shift+Right / Shift+Left", "jump to the last / first frame", Action::kLastFrame},
    {"Ctrl+Z", "undo", Action::kUndo},
    {"Ctrl+Shift+Z, Ctrl+Y", "redo", Action::kRedo},
    {"Ctrl+O", "open a rig or keyframe file", Action::kOpen},
    {"Ctrl+S", "save", Action::kSave},
    {"Ctrl+Shift+S", "save as", Action::kSaveAs},
    {"Ctrl+Q", "quit", Action::kQuit},
    {"Ctrl+C", "copy the pose of the selected bones", Action::kCopyPose},
    {"Ctrl+V", "paste the pose", Action::kPastePose},
    {"Ctrl+Shift+V", "paste the pose mirrored (left <-> right)", Action::kPastePoseMirrored},
    {"Alt+R", "reset the rotation of the selected bones", Action::kResetRotation},
    {"Shift+I", "add or remove an IK handle on the active bone", Action::kToggleIkHandle},
    {"Shift+P", "pin or unpin the active bone's IK handle", Action::kToggleIkPin},
    {"[ / ]", "select the parent / first child", Action::kSelectParent},
    {"F", "frame the selection (everything without one)", Action::kFrameSelection},
    {"Alt+Z", "wireframe on / off", Action::kToggleWireframe},
    {"Alt+X", "textures (the materials' colours and images) / plain shading",
     Action::kToggleTextures},
    {"Alt+W", "weight heat map of the active bone on / off", Action::kToggleHeatMap},
    {"Alt+O", "onion skin on / off", Action::kToggleOnionSkin},
    {"Alt+T", "motion trail on / off", Action::kToggleMotionTrail},
    {"Alt+K", "skinning: linear blend (LBS) / dual quaternion (DQS)", Action::kToggleSkinning},
    {"Ctrl+Tab", "timeline: dope sheet / graph editor", Action::kToggleGraphEditor},
    {"Shift+E",
     "breakdown: blend the selected bones between the keys either side (mouse left / right)",
     Action::kBreakdown},
    {"F1", "this list", Action::kShowShortcuts},
    {"Left click", "select a bone (Shift: add or remove)", Action::kNone},
    {"R", "rotate the active bone about the view axis, following the mouse", Action::kNone},
    {"R, then R", "rotate with the trackball instead", Action::kNone},
    {"R, then X / Y / Z", "rotate about the world axis (twice: the bone's local axis)",
     Action::kNone},
    {"R, then digits, Enter", "rotate by the typed degrees (Enter or click confirms)",
     Action::kNone},
    {"G", "move the active bone with the mouse (bones with a translation track only)",
     Action::kNone},
    {"G, then X / Y / Z", "move along the world axis (Enter or click confirms)", Action::kNone},
    {"Left drag", "drag a rotation ring or an IK handle, or rotate the active bone (trackball)",
     Action::kNone},
    {"Middle drag / Alt+left drag", "orbit (Shift: pan)", Action::kNone},
    {"Wheel", "zoom", Action::kNone},
    {"Esc / right click", "cancel the drag or the rotate", Action::kNone},
    {"G / S (graph editor)",
     "move / scale the selected keys and handles with the mouse (Alt: no snapping to frames)",
     Action::kNone},
    {"V (graph editor)", "handle type of the selected keys and handles", Action::kNone},
    {"T (graph editor)", "interpolation or ease preset of the selected keys", Action::kNone},
    {"A / Alt+A (graph editor)", "select every key and handle / none", Action::kNone},
    {"Home (graph editor)", "frame every curve", Action::kNone},
    {"Wheel (graph editor)", "zoom the values (Ctrl+wheel: time)", Action::kNone},
}};

constexpr std::array<KeyBinding, 35> kBindings = {{
    {GLFW_KEY_I, false, false, false, Action::kInsertKey},
    {GLFW_KEY_I, false, false, true, Action::kDeleteKey},
    {GLFW_KEY_SPACE, false, false, false, Action::kPlayPause},
    {GLFW_KEY_RIGHT, false, false, false, Action::kNextFrame},
    {GLFW_KEY_LEFT, false, false, false, Action::kPreviousFrame},
    {GLFW_KEY_UP, false, false, false, Action::kNextKey},
    {GLFW_KEY_DOWN, false, false, false, Action::kPreviousKey},
    {GLFW_KEY_RIGHT, false, true, false, Action::kLastFrame},
    {GLFW_KEY_LEFT, false, true, false, Action::kFirstFrame},
    {GLFW_KEY_Z, true, false, false, Action::kUndo},
    {GLFW_KEY_Z, true, true, false, Action::kRedo},
    {GLFW_KEY_Y, true, false, false, Action::kRedo},
    {GLFW_KEY_O, true, false, false, Action::kOpen},
    {GLFW_KEY_S, true, false, false, Action::kSave},
    {GLFW_KEY_S, true, true, false, Action::kSaveAs},
    {GLFW_KEY_Q, true, false, false, Action::kQuit},
    {GLFW_KEY_C, true, false, false, Action::kCopyPose},
    {GLFW_KEY_V, true, false, false, Action::kPastePose},
    {GLFW_KEY_V, true, true, false, Action::kPastePoseMirrored},
    {GLFW_KEY_R, false, false, true, Action::kResetRotation},
    {GLFW_KEY_I, false, true, false, Action::kToggleIkHandle},
    {GLFW_KEY_P, false, true, false, Action::kToggleIkPin},
    {GLFW_KEY_LEFT_BRACKET, false, false, false, Action::kSelectParent},
    {GLFW_KEY_RIGHT_BRACKET, false, false, false, Action::kSelectChild},
    {GLFW_KEY_F, false, false, false, Action::kFrameSelection},
    {GLFW_KEY_Z, false, false, true, Action::kToggleWireframe},
    {GLFW_KEY_X, false, false, true, Action::kToggleTextures},
    {GLFW_KEY_W, false, false, true, Action::kToggleHeatMap},
    {GLFW_KEY_O, false, false, true, Action::kToggleOnionSkin},
    {GLFW_KEY_T, false, false, true, Action::kToggleMotionTrail},
    {GLFW_KEY_K, false, false, true, Action::kToggleSkinning},
    {GLFW_KEY_F1, false, false, false, Action::kShowShortcuts},
    {GLFW_KEY_HOME, false, false, false, Action::kFrameSelection},
    {GLFW_KEY_TAB, true, false, false, Action::kToggleGraphEditor},
    {GLFW_KEY_E, false, true, false, Action::kBreakdown},
}};

}  // namespace

std::span<const Shortcut> AllShortcuts() { return kShortcuts; }

std::span<const KeyBinding> AllBindings() { return kBindings; }

Action ShortcutFor(const KeyPress& press) {
  for (const KeyBinding& b : kBindings) {
    if (press.key == b.key && press.ctrl == b.ctrl && press.shift == b.shift &&
        press.alt == b.alt &&
        (!press.repeat || b.action == Action::kNextFrame || b.action == Action::kPreviousFrame)) {
      return b.action;
    }
  }
  return Action::kNone;
}

}  // namespace marionette::app
