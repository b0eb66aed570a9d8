// What the menu bar and the keyboard shortcuts ask the editor application to do.
#pragma once

namespace marionette::app {

enum class Action {
  kNone,
  // File
  kOpen,
  kSave,
  kSaveAs,
  kExport,
  kQuit,
  // Edit
  kUndo,
  kRedo,
  kInsertKey,
  kDeleteKey,
  kCopyPose,
  kPastePose,
  kPastePoseMirrored,
  kResetRotation,
  kToggleIkHandle,
  kToggleIkPin,
  kSelectParent,
  kSelectChild,
  kBreakdown,
  // Timeline
  kPlayPause,
  kNextFrame,
  kPreviousFrame,
  kNextKey,
  kPreviousKey,
  kFirstFrame,
  kLastFrame,
  // View
  kFrameSelection,
  kToggleWireframe,
  kToggleTextures,
  kToggleHeatMap,
  kToggleOnionSkin,
  kToggleMotionTrail,
  kToggleSkinning,     // LBS <-> DQS
  kToggleGraphEditor,  // the timeline: dope sheet <-> graph editor
  kShowShortcuts,
};

}  // namespace marionette::app
