// Editor: one open document with its history and view state (selection, playhead, clipboard),
// and the operations the GUI calls. Everything that changes the document goes through commands:
// single operations are one step each, drags (Begin… / Update… / Commit or Cancel) are one step
// per drag. The GUI holds no document state of its own.
#pragma once

#include <functional>
#include <memory>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "core/animation/graph_point.h"
#include "core/edit/document.h"
#include "core/edit/graph_edits.h"
#include "core/edit/interaction.h"
#include "core/edit/keyframe_edits.h"
#include "core/edit/pose_mirror.h"
#include "core/edit/timeline.h"
#include "core/edit/undo_stack.h"
#include "core/frame/frame.h"
#include "core/ik/ik_problem.h"
#include "core/ik/ik_result.h"
#include "core/skinning/skinning_method.h"

namespace marionette::edit {

struct Selection {
  std::vector<int> bones;                    // selected bones, the active one last
  std::vector<KeyRef> keys;                  // selected keys on the dope sheet
  std::vector<animation::GraphPoint> graph;  // selected keys and handles in the graph editor
  int active_bone() const { return bones.empty() ? -1 : bones.back(); }
};

class Editor {
 public:
  explicit Editor(std::unique_ptr<Document> document);

  const Document& document() const { return *document_; }
  const UndoStack& history() const { return history_; }
  // Read-only: every playhead move goes through the Editor (below), so none bypasses it.
  const Timeline& timeline() const { return timeline_; }
  Selection& selection() { return selection_; }
  const Selection& selection() const { return selection_; }

  bool auto_key = false;  // when on, a committed pose drag keys the changed bones at the playhead
  // How this document's mesh follows its bones in the viewport (View ▸ Skinning): LBS, the
  // lecture's formula, unless the animator picks DQS. A view setting: not undoable, not saved.
  skinning::SkinningMethod skinning = skinning::SkinningMethod::kLinearBlend;

  // The pose shown now (#bones xzx degrees): the unkeyed edit, else the clip at the playhead.
  std::vector<Vec3> CurrentPose() const;
  // The clip's root translation and bone translations and scales at the playhead (imported
  // motion; frame::PoseOffsets).
  frame::PoseOffsets CurrentOffsets() const;
  // Forward kinematics of what is shown: CurrentPose with CurrentOffsets (#bones, rest space ->
  // posed space).
  AffineList CurrentTransforms() const;
  // What is shown as a frame (frame::EvaluatePose of CurrentPose): transforms and bone tips.
  frame::Frame CurrentFrame() const;

  // Moves the playhead; an unkeyed pose edit is discarded, as in Blender.
  void SetPlayhead(double t);
  // Advances playback by elapsed wall time (seconds); returns whether the playhead moved.
  bool AdvancePlayback(double elapsed);
  // Playback and the timeline's moves (Timeline's, within the document's range); each moves the
  // playhead as SetPlayhead does. The jumps to keys return false when there is no such key.
  void Play() { timeline_.Play(); }
  void Pause() { timeline_.Pause(); }
  void TogglePlay() { timeline_.TogglePlay(); }
  void SetLooping(bool loop) { timeline_.SetLooping(loop); }
  void StepFrames(int frames);
  void JumpToStart();
  void JumpToEnd();
  bool JumpToNextKey();
  bool JumpToPreviousKey();

  // Undo and redo are refused (false) while a drag is open.
  bool Undo();
  bool Redo();
  bool dragging() const { return drag_.has_value(); }

  // --- drags: one undo step each -------------------------------------------------------
  // Rotating one bone: xzx degrees, clamped to its limits.
  void BeginRotate(int bone);
  void UpdateRotate(const Vec3& xzx);
  // Moving one bone (the G tool): only a bone with a translation track moves (CanTranslate:
  // imported motion that moves it; the lecture's bones are rotation-only). UpdateTranslate puts
  // its tail `world_offset` (posed space) from where it was when the drag began, as the unkeyed
  // translation edit (DocumentState::translation_override); auto-key keys it on commit.
  bool CanTranslate(int bone) const;
  void BeginTranslate(int bone);
  void UpdateTranslate(const Vec3& world_offset);
  // Dragging the IK handle of `bone` to a target (posed space): the fast solver moves the
  // handle's chain from the drag's current pose (warm start, least change from it), with the
  // other pinned handles held as they were when the drag began (planted, or position only). One
  // call changes no channel by more than ik::DragChangeCap of the target's motion since the last
  // call (10° while it moves at most 1 % of the rig size), so a limb never jumps; calling again
  // with the same target (the mouse held still) goes on toward it. Returns the solve.
  // `budget_microseconds` is the solve's wall-time budget for a frame. A call whose solve the
  // budget stopped gives the next call twice its budget, up to kMaxIkDragBudgetScale times
  // `budget_microseconds`, and any other call goes back to it: on a slow machine or a large rig
  // the limb keeps moving (at a lower frame rate) instead of the solve running out before it can
  // improve on the start and returning it every frame.
  void BeginIkDrag(int bone);
  ik::IkResult UpdateIkDrag(const Vec3& target, double budget_microseconds = 2000);
  // The budget (microseconds) the next UpdateIkDrag call with `budget_microseconds` gets.
  double NextIkDragBudget(double budget_microseconds) const;
  static constexpr double kMaxIkDragBudgetScale = 8.0;
  // The bones the open IK drag may move (its handle's chain, nearest first); empty otherwise.
  std::vector<int> IkDragChain() const;
  // Moving the selected keys by dt seconds (snapped to frames when snap is on).
  void BeginMoveKeys();
  void UpdateMoveKeys(double dt, bool snap);
  // Moving the graph editor's selected points: each to its target (curve space, the order of
  // selection().graph when the drag began; graph_edits.h PlaceGraphPoints), keys snapped to
  // frames when snap is on. The selection follows the points.
  void BeginGraphDrag();
  void UpdateGraphDrag(std::span<const animation::CurvePoint> targets, bool snap);
  // The points the open graph drag moves, as they were when it began (empty otherwise).
  const std::vector<animation::GraphPoint>& GraphDragPoints() const;
  // The breakdown slider (Shift+E): UpdateBreakdown shows the selected bones (all when none)
  // blended between their keys on either side of the playhead by `factor` (0 = the previous
  // key's pose, 1 = the next's, clamped to −0.5 … 1.5; breakdown_pose.h), as the unkeyed pose
  // edit. CommitDrag records it as one step, keyed at the playhead when auto-key is on.
  void BeginBreakdown();
  void UpdateBreakdown(double factor);
  // Whether the open drag is the breakdown slider.
  bool breakdown_open() const { return dragging() && drag_->kind == DragKind::kBreakdown; }
  // Closes the open drag: Commit records one step (none when nothing changed), Cancel restores.
  bool CommitDrag();
  void CancelDrag();

  // --- single operations: one undo step each ---------------------------------------------
  // Keys at the playhead for the selected bones (all bones when none is selected or `all`), and
  // for every bone the unkeyed pose edit changed (an IK drag moves a whole chain while only the
  // dragged bone is selected: its key holds the whole pose the user sees).
  bool InsertKeys(bool all = false);
  // Deletes SelectedKeys (the dope sheet's and the graph editor's).
  bool DeleteSelectedKeys();
  // The keys within half a frame of the playhead on the selected bones (all bones when none is
  // selected); selected keys elsewhere stay selected.
  bool DeleteKeysAtPlayhead();
  // The active bone's rotation back to rest (in the shown pose).
  bool ResetBone(int bone);
  bool ToggleHandle(int bone);
  // The document's clips by name, in file order (one entry for a document of one clip), and the
  // edited one's index.
  std::vector<std::string> ClipNames() const;
  int clip_index() const { return document_->state().clip_index; }
  // Edits clip `index` instead (one undo step, "Switch to clip Walk"): the clip being edited
  // goes back to its place with its keys, the range becomes the new clip's (frame 0 to its last
  // key at the same fps) and the playhead stays. False for the clip already edited or an index
  // out of range, and while a drag is open.
  bool SwitchClip(int index);
  bool TogglePin(int bone);
  // The chain length of the handle on `bone` (≥ 0; 0 = up to the root), and whether its pin holds
  // the tip only. False (no step) when there is no handle on `bone` or nothing changes.
  bool SetHandleChain(int bone, int chain);
  bool SetPinPositionOnly(int bone, bool position_only);
  // The keys the key menu acts on: the dope sheet's selected keys and the keys of the graph
  // editor's selected points, each once.
  std::vector<KeyRef> SelectedKeys() const;
  // The interpolation of the segments starting at SelectedKeys (keeping the curve where the
  // target can represent it: keyframe_edits.h SetInterpolation).
  bool SetKeyInterpolation(animation::Interpolation interpolation);
  // The handle type of the graph editor's selected points (both sides of a selected key).
  bool SetGraphHandleType(animation::HandleType type);
  // An ease preset on the segments starting at SelectedKeys.
  bool ApplyEase(EasePreset preset);
  void CopyPose();  // the selected bones (all when none), by name
  bool PastePose(bool mirrored);

  // After a successful save to `path`: the document's file and the clean state.
  void MarkSaved(const std::string& path);
  // After opening a recovery file (open_recovery.h): the playhead where it was autosaved, and
  // unsaved changes until the next save. The unkeyed pose edit it held stays shown.
  void MarkRecovered(double playhead);
  bool dirty() const { return history_.IsDirty(); }

 private:
  // A copy of the timeline moved by `move`; when its playhead changed, SetPlayhead takes it there
  // (a move that goes nowhere keeps an unkeyed pose edit).
  void MovePlayheadLike(const std::function<void(Timeline*)>& move);
  enum class DragKind { kRotate, kIk, kMoveKeys, kGraph, kBreakdown, kTranslate };
  struct Drag {
    DragKind kind;
    int bone = -1;
    std::unique_ptr<Interaction> interaction;
    std::vector<KeyRef> keys;                  // kMoveKeys: the keys as they were
    std::vector<animation::GraphPoint> graph;  // kGraph: the points as they were
    std::vector<Vec3> pose;                    // the pose when the drag began
    std::optional<Vec3> last_target;           // kIk: the target of the last update
    double budget_scale = 1.0;                 // kIk: the next update's budget multiple
    // kIk: the skeleton the solver poses, moved by CurrentOffsets' translations when the drag
    // began (kinematics::OffsetRestSkeleton).
    std::optional<rig::Skeleton> ik_skeleton;
    // kTranslate: the translations when the drag began (#bones), and the map from a posed-space
    // offset of the bone's tail to its canonical-frame translation ((T_parent · rest_T)⁻¹'s
    // linear part).
    std::vector<Vec3> translations;
    Mat3 world_to_bone = Mat3::Identity();
  };
  bool Apply(const std::string& label, const std::function<void(DocumentState*)>& edit);
  void BeginDrag(DragKind kind, int bone, const std::string& label);
  std::vector<int> AllBones() const;
  ik::IkProblem IkDragProblem(const Vec3& target) const;
  std::vector<int> SelectedOrAllBones() const;
  // Bones whose angles in the unkeyed pose edit differ from the clip at the playhead.
  std::vector<int> EditedBones() const;
  // Bones whose translation in the unkeyed edit differs from the clip at the playhead.
  std::vector<int> MovedBones() const;
  void AutoKey(DocumentState* state, const std::vector<int>& bones) const;

  std::unique_ptr<Document> document_;
  UndoStack history_;
  Timeline timeline_;
  Selection selection_;
  PoseClipboard clipboard_;
  std::optional<Drag> drag_;
};

}  // namespace marionette::edit
