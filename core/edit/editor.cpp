#include "core/edit/editor.h"

#include <algorithm>
#include <cassert>
#include <cmath>

#include "core/animation/sample_track.h"
#include "core/animation/sample_vector_track.h"
#include "core/edit/breakdown_pose.h"
#include "core/edit/open_document.h"
#include "core/frame/evaluate_frame.h"
#include "core/ik/drag_change_cap.h"
#include "core/ik/fast_solver.h"
#include "core/kinematics/offset_rest_skeleton.h"
#include "core/kinematics/transformed_tips.h"
#include "core/rig/ik_chain.h"

namespace marionette::edit {
namespace {

Vec3 ClampToLimits(const rig::Bone& bone, const Vec3& xzx) {
  return xzx.cwiseMax(bone.xzx_min).cwiseMin(bone.xzx_max);
}

}  // namespace

Editor::Editor(std::unique_ptr<Document> document) : document_(std::move(document)) {}

std::vector<Vec3> Editor::CurrentPose() const { return document_->PoseAt(timeline_.playhead()); }

frame::PoseOffsets Editor::CurrentOffsets() const {
  const animation::Clip& clip = document_->state().clip;
  const double t = timeline_.playhead();
  const int n = document_->rig().skeleton.size();
  frame::PoseOffsets offsets;
  offsets.root_translation = animation::SampleRootTranslation(clip, t);
  if (!document_->state().translation_override.empty()) {
    offsets.translations = document_->state().translation_override;
  } else {
    animation::SampleClipTranslations(clip, t, n, &offsets.translations);
  }
  animation::SampleClipScales(clip, t, n, &offsets.scales);
  return offsets;
}

AffineList Editor::CurrentTransforms() const { return CurrentFrame().transforms; }

frame::Frame Editor::CurrentFrame() const {
  return frame::EvaluatePose(document_->rig(), CurrentPose(), CurrentOffsets());
}

void Editor::SetPlayhead(double t) {
  timeline_.SetPlayhead(t, document_->state().range);
  if (!dragging()) {
    document_->mutable_state().pose_override.clear();
    document_->mutable_state().translation_override.clear();
  }
}

bool Editor::AdvancePlayback(double elapsed) {
  const bool moved = timeline_.Advance(elapsed, document_->state().range);
  if (moved) SetPlayhead(timeline_.playhead());
  return moved;
}

void Editor::MovePlayheadLike(const std::function<void(Timeline*)>& move) {
  Timeline moved = timeline_;
  move(&moved);
  if (moved.playhead() != timeline_.playhead()) SetPlayhead(moved.playhead());
}

void Editor::StepFrames(int frames) {
  MovePlayheadLike([&](Timeline* t) { t->StepFrames(frames, document_->state().range); });
}

void Editor::JumpToStart() {
  MovePlayheadLike([&](Timeline* t) { t->JumpToStart(document_->state().range); });
}

void Editor::JumpToEnd() {
  MovePlayheadLike([&](Timeline* t) { t->JumpToEnd(document_->state().range); });
}

bool Editor::JumpToNextKey() {
  bool found = false;
  MovePlayheadLike([&](Timeline* t) {
    found = t->JumpToNextKey(document_->state().clip, document_->state().range);
  });
  return found;
}

bool Editor::JumpToPreviousKey() {
  bool found = false;
  MovePlayheadLike([&](Timeline* t) {
    found = t->JumpToPreviousKey(document_->state().clip, document_->state().range);
  });
  return found;
}

bool Editor::Undo() { return !dragging() && history_.Undo(document_.get()); }
bool Editor::Redo() { return !dragging() && history_.Redo(document_.get()); }

bool Editor::Apply(const std::string& label, const std::function<void(DocumentState*)>& edit) {
  if (dragging()) return false;
  DocumentState after = document_->state();
  edit(&after);
  return history_.Execute(document_.get(), Command::FromStates(label, document_->state(), after));
}

void Editor::BeginDrag(DragKind kind, int bone, const std::string& label) {
  assert(!dragging() && "one drag at a time");
  // Not emplace(): clang with libstdc++ rejects it for a nested struct with member initialisers.
  drag_ = Drag{};
  drag_->kind = kind;
  drag_->bone = bone;
  drag_->pose = CurrentPose();
  drag_->interaction = std::make_unique<Interaction>(document_.get(), label);
}

void Editor::BeginRotate(int bone) {
  BeginDrag(DragKind::kRotate, bone, "Rotate " + document_->rig().skeleton.bone(bone).name);
}

void Editor::UpdateRotate(const Vec3& xzx) {
  assert(dragging() && drag_->kind == DragKind::kRotate);
  std::vector<Vec3> pose = drag_->pose;
  const int bone = drag_->bone;
  pose[static_cast<size_t>(bone)] = ClampToLimits(document_->rig().skeleton.bone(bone), xzx);
  drag_->interaction->Update([&](DocumentState* s) { s->pose_override = pose; });
}

bool Editor::CanTranslate(int bone) const {
  return bone >= 0 && bone < document_->bone_count() &&
         document_->state().clip.FindTranslation(bone) != nullptr;
}

void Editor::BeginTranslate(int bone) {
  assert(CanTranslate(bone) && "only a bone with a translation track moves");
  BeginDrag(DragKind::kTranslate, bone, "Move " + document_->rig().skeleton.bone(bone).name);
  drag_->translations = CurrentOffsets().translations;
  const rig::Bone& b = document_->rig().skeleton.bone(bone);
  const Affine parent =
      b.parent < 0 ? Affine::Identity() : CurrentTransforms()[static_cast<size_t>(b.parent)];
  drag_->world_to_bone = (parent.linear() * b.rest_T.linear()).inverse();
}

void Editor::UpdateTranslate(const Vec3& world_offset) {
  assert(dragging() && drag_->kind == DragKind::kTranslate);
  std::vector<Vec3> translations = drag_->translations;
  translations[static_cast<size_t>(drag_->bone)] += drag_->world_to_bone * world_offset;
  drag_->interaction->Update([&](DocumentState* s) { s->translation_override = translations; });
}

void Editor::BeginIkDrag(int bone) {
  BeginDrag(DragKind::kIk, bone, "Drag " + document_->rig().skeleton.bone(bone).name);
  const frame::PoseOffsets offsets = CurrentOffsets();
  drag_->ik_skeleton = kinematics::OffsetRestSkeleton(
      document_->rig().skeleton, offsets.root_translation, offsets.translations);
}

ik::IkProblem Editor::IkDragProblem(const Vec3& target) const {
  ik::IkProblem problem;
  const rig::IkHandleSetup* dragged = rig::FindHandle(document_->state().handles, drag_->bone);
  problem.handles.push_back({drag_->bone, target, 1.0, dragged ? dragged->chain : 0});
  // Pinned handles hold their bones as they were when the drag began, for the whole drag.
  for (const rig::IkHandleSetup& h : document_->state().handles) {
    if (h.pinned && h.bone != drag_->bone) {
      problem.pins.push_back({h.bone, !h.position_only, h.chain});
    }
  }
  problem.pin_pose = drag_->pose;
  return problem;
}

ik::IkResult Editor::UpdateIkDrag(const Vec3& target, double budget_microseconds) {
  assert(dragging() && drag_->kind == DragKind::kIk);
  ik::FastSolverOptions options;
  options.max_microseconds = NextIkDragBudget(budget_microseconds);
  options.max_restarts = 0;  // successive frames stay continuous
  const double rig_size = document_->rig().skeleton.RestSize();
  options.max_change_degrees =
      ik::DragChangeCap(drag_->last_target ? (target - *drag_->last_target).norm() : 0.0, rig_size);
  drag_->last_target = target;
  // Warm start from the current preview (the previous frame's answer): called again with the
  // same target, the solve goes on from where the last frame stopped.
  const ik::IkResult result =
      ik::SolveFast(*drag_->ik_skeleton, IkDragProblem(target), CurrentPose(), options);
  drag_->interaction->Update([&](DocumentState* s) { s->pose_override = result.xzx; });
  const bool out_of_time = result.seconds * 1e6 >= options.max_microseconds;
  drag_->budget_scale =
      out_of_time ? std::min(2 * drag_->budget_scale, kMaxIkDragBudgetScale) : 1.0;
  return result;
}

double Editor::NextIkDragBudget(double budget_microseconds) const {
  return budget_microseconds *
         (dragging() && drag_->kind == DragKind::kIk ? drag_->budget_scale : 1.0);
}

std::vector<int> Editor::IkDragChain() const {
  if (!dragging() || drag_->kind != DragKind::kIk) return {};
  const rig::IkHandleSetup* dragged = rig::FindHandle(document_->state().handles, drag_->bone);
  return rig::ChainBones(document_->rig().skeleton, drag_->bone, dragged ? dragged->chain : 0);
}

void Editor::BeginMoveKeys() {
  BeginDrag(DragKind::kMoveKeys, -1, "Move keys");
  drag_->keys = selection_.keys;
}

void Editor::UpdateMoveKeys(double dt, bool snap) {
  assert(dragging() && drag_->kind == DragKind::kMoveKeys);
  const double fps = snap ? document_->state().range.fps : 0.0;
  std::vector<KeyRef> moved;
  drag_->interaction->Update([&](DocumentState* s) { moved = MoveKeys(s, drag_->keys, dt, fps); });
  selection_.keys = moved;
}

void Editor::BeginBreakdown() { BeginDrag(DragKind::kBreakdown, -1, "Breakdown"); }

void Editor::UpdateBreakdown(double factor) {
  assert(breakdown_open());
  const std::vector<int> bones = SelectedOrAllBones();
  std::vector<Vec3> pose;
  BreakdownPose(document_->state().clip, bones, timeline_.playhead(), factor, drag_->pose, &pose);
  drag_->interaction->Update([&](DocumentState* s) { s->pose_override = pose; });
}

void Editor::BeginGraphDrag() {
  BeginDrag(DragKind::kGraph, -1, "Move keys and handles");
  drag_->graph = selection_.graph;
}

void Editor::UpdateGraphDrag(std::span<const animation::CurvePoint> targets, bool snap) {
  assert(dragging() && drag_->kind == DragKind::kGraph);
  assert(targets.size() == drag_->graph.size());
  const double fps = snap ? document_->state().range.fps : 0.0;
  std::vector<animation::GraphPoint> moved;
  drag_->interaction->Update(
      [&](DocumentState* s) { moved = PlaceGraphPoints(s, drag_->graph, targets, fps); });
  selection_.graph = moved;
}

const std::vector<animation::GraphPoint>& Editor::GraphDragPoints() const {
  static const std::vector<animation::GraphPoint> kNone;
  return dragging() && drag_->kind == DragKind::kGraph ? drag_->graph : kNone;
}

std::vector<KeyRef> Editor::SelectedKeys() const {
  std::vector<KeyRef> keys = selection_.keys;
  for (const animation::GraphPoint& point : selection_.graph) {
    const bool listed = std::any_of(keys.begin(), keys.end(), [&](const KeyRef& key) {
      return key.bone == point.bone && std::abs(key.time - point.time) <= animation::kSameKeyTime;
    });
    if (!listed) keys.push_back({point.bone, point.time});
  }
  return keys;
}

bool Editor::SetKeyInterpolation(animation::Interpolation interpolation) {
  const std::vector<KeyRef> keys = SelectedKeys();
  return Apply("Interpolation: " + std::string(animation::InterpolationName(interpolation)),
               [&](DocumentState* s) { SetInterpolation(s, keys, interpolation); });
}

bool Editor::SetGraphHandleType(animation::HandleType type) {
  return Apply("Handle type: " + std::string(animation::HandleTypeName(type)),
               [&](DocumentState* s) { edit::SetGraphHandleType(s, selection_.graph, type); });
}

bool Editor::ApplyEase(EasePreset preset) {
  const std::vector<KeyRef> keys = SelectedKeys();
  return Apply("Ease", [&](DocumentState* s) { ApplyEasePreset(s, keys, preset); });
}

void Editor::AutoKey(DocumentState* state, const std::vector<int>& bones) const {
  if (!auto_key) return;
  if (!state->pose_override.empty()) {
    const std::vector<Vec3> pose = state->pose_override;
    edit::InsertKeys(state, bones, timeline_.playhead(), pose);
    state->pose_override.clear();
  }
  if (!state->translation_override.empty()) {
    const std::vector<Vec3> translations = state->translation_override;
    edit::InsertTranslationKeys(state, MovedBones(), timeline_.playhead(), translations);
    state->translation_override.clear();
  }
}

bool Editor::CommitDrag() {
  assert(dragging());
  if (auto_key && drag_->kind != DragKind::kMoveKeys && drag_->kind != DragKind::kGraph) {
    std::vector<int> changed;
    const std::vector<Vec3>& now = document_->state().pose_override;
    for (size_t b = 0; b < now.size(); ++b) {
      if (now[b] != drag_->pose[b]) changed.push_back(static_cast<int>(b));
    }
    DocumentState state = document_->state();
    AutoKey(&state, changed);
    drag_->interaction->Update([&](DocumentState* s) { *s = state; });
  }
  const bool recorded = drag_->interaction->Commit(&history_);
  drag_.reset();
  return recorded;
}

void Editor::CancelDrag() {
  assert(dragging());
  drag_->interaction->Cancel();
  if (drag_->kind == DragKind::kMoveKeys) selection_.keys = drag_->keys;
  if (drag_->kind == DragKind::kGraph) selection_.graph = drag_->graph;
  drag_.reset();
}

std::vector<int> Editor::AllBones() const {
  std::vector<int> all(static_cast<size_t>(document_->bone_count()));
  for (size_t b = 0; b < all.size(); ++b) all[b] = static_cast<int>(b);
  return all;
}

std::vector<int> Editor::SelectedOrAllBones() const {
  return selection_.bones.empty() ? AllBones() : selection_.bones;
}

std::vector<int> Editor::EditedBones() const {
  const std::vector<Vec3>& edited = document_->state().pose_override;
  std::vector<int> bones;
  if (edited.empty()) return bones;
  std::vector<Vec3> keyed;
  animation::SampleClip(document_->state().clip, timeline_.playhead(), document_->bone_count(),
                        &keyed);
  for (size_t b = 0; b < edited.size(); ++b) {
    if (edited[b] != keyed[b]) bones.push_back(static_cast<int>(b));
  }
  return bones;
}

std::vector<int> Editor::MovedBones() const {
  const std::vector<Vec3>& moved = document_->state().translation_override;
  std::vector<int> bones;
  if (moved.empty()) return bones;
  std::vector<Vec3> keyed;
  animation::SampleClipTranslations(document_->state().clip, timeline_.playhead(),
                                    document_->bone_count(), &keyed);
  for (size_t b = 0; b < moved.size(); ++b) {
    if (keyed.empty() || moved[b] != keyed[b]) bones.push_back(static_cast<int>(b));
  }
  return bones;
}

std::vector<std::string> Editor::ClipNames() const {
  // The names only (the timeline asks every frame): no clip's keys are copied.
  const DocumentState& state = document_->state();
  if (state.clips.empty()) return {state.clip.name};
  std::vector<std::string> names;
  for (const animation::Clip& clip : state.clips) names.push_back(clip.name);
  names[static_cast<size_t>(state.clip_index)] = state.clip.name;
  return names;
}

bool Editor::SwitchClip(int index) {
  const DocumentState& state = document_->state();
  if (dragging() || state.clips.empty() || index == state.clip_index || index < 0 ||
      index >= static_cast<int>(state.clips.size())) {
    return false;
  }
  const std::string name = state.clips[static_cast<size_t>(index)].name;
  selection_.keys.clear();
  selection_.graph.clear();
  const bool switched = Apply("Switch to clip " + name, [&](DocumentState* s) {
    s->clips[static_cast<size_t>(s->clip_index)] = std::move(s->clip);
    s->clip = std::move(s->clips[static_cast<size_t>(index)]);
    s->clips[static_cast<size_t>(index)] = animation::Clip{};
    s->clip_index = index;
    s->range = ClipRange(s->clip, s->range.fps);
    s->pose_override.clear();
    s->translation_override.clear();
  });
  SetPlayhead(timeline_.playhead());  // within the new range
  return switched;
}

bool Editor::InsertKeys(bool all) {
  std::vector<int> bones = all ? AllBones() : SelectedOrAllBones();
  for (int b : EditedBones()) {
    if (std::find(bones.begin(), bones.end(), b) == bones.end()) bones.push_back(b);
  }
  std::sort(bones.begin(), bones.end());
  // Translations: the keyed bones that have a translation track, and every moved bone.
  std::vector<int> moved;
  for (int b : bones) {
    if (CanTranslate(b)) moved.push_back(b);
  }
  for (int b : MovedBones()) {
    if (std::find(moved.begin(), moved.end(), b) == moved.end()) moved.push_back(b);
  }
  const std::vector<Vec3> pose = CurrentPose();
  const std::vector<Vec3> translations = CurrentOffsets().translations;
  const double t = timeline_.playhead();
  return Apply("Insert keys", [&](DocumentState* s) {
    edit::InsertKeys(s, bones, t, pose);
    if (!translations.empty()) edit::InsertTranslationKeys(s, moved, t, translations);
    s->pose_override.clear();
    s->translation_override.clear();
  });
}

bool Editor::DeleteSelectedKeys() {
  const std::vector<KeyRef> keys = SelectedKeys();
  const bool changed = Apply("Delete keys", [&](DocumentState* s) { DeleteKeys(s, keys); });
  if (changed) {
    selection_.keys.clear();
    selection_.graph.clear();
  }
  return changed;
}

bool Editor::DeleteKeysAtPlayhead() {
  const std::vector<int> bones = SelectedOrAllBones();
  const DocumentState& state = document_->state();
  const double t = timeline_.playhead(), half_frame = 0.5 / state.range.fps;
  std::vector<KeyRef> keys;
  for (const animation::Track& track : state.clip.tracks) {
    if (std::find(bones.begin(), bones.end(), track.bone) == bones.end()) continue;
    for (const animation::Key& key : track.keys) {
      if (std::abs(key.time - t) <= half_frame) keys.push_back({track.bone, key.time});
    }
  }
  if (!Apply("Delete keys", [&](DocumentState* s) { DeleteKeys(s, keys); })) return false;
  std::erase_if(selection_.keys, [&](const KeyRef& key) {
    return std::find(keys.begin(), keys.end(), key) != keys.end();
  });
  return true;
}

bool Editor::ResetBone(int bone) {
  std::vector<Vec3> pose = CurrentPose();
  pose[static_cast<size_t>(bone)] =
      ClampToLimits(document_->rig().skeleton.bone(bone), Vec3::Zero());
  return Apply("Reset " + document_->rig().skeleton.bone(bone).name,
               [&](DocumentState* s) { s->pose_override = pose; });
}

bool Editor::ToggleHandle(int bone) {
  return Apply("Toggle IK handle", [&](DocumentState* s) {
    auto& h = s->handles;
    const auto it = std::find_if(h.begin(), h.end(), [&](const auto& x) { return x.bone == bone; });
    if (it != h.end()) {
      h.erase(it);
    } else {
      h.push_back({bone, false});
    }
  });
}

bool Editor::TogglePin(int bone) {
  return Apply("Toggle pin", [&](DocumentState* s) {
    for (rig::IkHandleSetup& h : s->handles) {
      if (h.bone == bone) h.pinned = !h.pinned;
    }
  });
}

bool Editor::SetHandleChain(int bone, int chain) {
  const rig::IkHandleSetup* handle = rig::FindHandle(document_->state().handles, bone);
  if (handle == nullptr || chain < 0 || handle->chain == chain) return false;
  return Apply("Set IK chain length", [&](DocumentState* s) {
    for (rig::IkHandleSetup& h : s->handles) {
      if (h.bone == bone) h.chain = chain;
    }
  });
}

bool Editor::SetPinPositionOnly(int bone, bool position_only) {
  const rig::IkHandleSetup* handle = rig::FindHandle(document_->state().handles, bone);
  if (handle == nullptr || handle->position_only == position_only) return false;
  return Apply(position_only ? "Pin position only" : "Plant pin", [&](DocumentState* s) {
    for (rig::IkHandleSetup& h : s->handles) {
      if (h.bone == bone) h.position_only = position_only;
    }
  });
}

void Editor::CopyPose() {
  clipboard_ = edit::CopyPose(document_->rig().skeleton, CurrentPose(), SelectedOrAllBones());
}

bool Editor::PastePose(bool mirrored) {
  std::vector<Vec3> pose = CurrentPose();
  const rig::Skeleton& s = document_->rig().skeleton;
  const int matched =
      mirrored ? PastePoseMirrored(s, clipboard_, &pose) : edit::PastePose(s, clipboard_, &pose);
  if (matched == 0) return false;
  return Apply(mirrored ? "Paste pose mirrored" : "Paste pose",
               [&](DocumentState* st) { st->pose_override = pose; });
}

void Editor::MarkSaved(const std::string& path) {
  document_->path_ = path;
  history_.MarkSaved();
}

void Editor::MarkRecovered(double playhead) {
  timeline_.SetPlayhead(playhead, document_->state().range);
  history_.MarkUnsaved();
}

}  // namespace marionette::edit
