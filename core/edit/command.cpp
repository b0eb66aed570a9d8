#include "core/edit/command.h"

#include <algorithm>
#include <set>
#include <tuple>

namespace marionette::edit {
namespace {

std::optional<animation::Track> TrackOf(const animation::Clip& clip, int bone) {
  const animation::Track* track = clip.FindTrack(bone);
  if (track == nullptr) return std::nullopt;
  return *track;
}

// Sets (or removes, for nullopt) the track of `bone`, keeping tracks sorted by bone.
void SetTrack(animation::Clip* clip, int bone, const std::optional<animation::Track>& track) {
  auto& tracks = clip->tracks;
  const auto it = std::find_if(tracks.begin(), tracks.end(),
                               [bone](const animation::Track& t) { return t.bone == bone; });
  if (!track) {
    if (it != tracks.end()) tracks.erase(it);
    return;
  }
  if (it != tracks.end()) {
    *it = *track;
    return;
  }
  const auto where = std::find_if(tracks.begin(), tracks.end(),
                                  [bone](const animation::Track& t) { return t.bone > bone; });
  tracks.insert(where, *track);
}

std::set<int> TrackedBones(const animation::Clip& a, const animation::Clip& b) {
  std::set<int> bones;
  for (const animation::Track& t : a.tracks) bones.insert(t.bone);
  for (const animation::Track& t : b.tracks) bones.insert(t.bone);
  return bones;
}

Command::Motion MotionOf(const animation::Clip& clip) {
  return {clip.translations, clip.scales, clip.root_translation};
}

void SetMotion(const Command::Motion& motion, animation::Clip* clip) {
  clip->translations = motion.translations;
  clip->scales = motion.scales;
  clip->root_translation = motion.root_translation;
}

size_t MotionBytes(const Command::Motion& m) {
  size_t bytes = m.root_translation.size() * sizeof(animation::TranslationKey);
  for (const auto* tracks : {&m.translations, &m.scales}) {
    for (const animation::VectorTrack& t : *tracks) {
      bytes += sizeof(t) + t.keys.size() * sizeof(animation::VectorKey);
    }
  }
  return bytes;
}

size_t TrackBytes(const std::optional<animation::Track>& t) {
  return t ? sizeof(animation::Track) + t->keys.size() * sizeof(animation::Key) : 0;
}

}  // namespace

std::unique_ptr<Command> Command::FromStates(std::string label, const DocumentState& before,
                                             const DocumentState& after) {
  auto command = std::unique_ptr<Command>(new Command());
  command->label_ = std::move(label);
  for (int bone : TrackedBones(before.clip, after.clip)) {
    std::optional<animation::Track> b = TrackOf(before.clip, bone), a = TrackOf(after.clip, bone);
    if (b != a) command->tracks_.push_back({bone, std::move(b), std::move(a)});
  }
  if (before.range != after.range) command->range_.emplace(before.range, after.range);
  if (before.handles != after.handles) command->handles_.emplace(before.handles, after.handles);
  if (before.pose_override != after.pose_override) {
    command->pose_.emplace(before.pose_override, after.pose_override);
  }
  if (before.translation_override != after.translation_override) {
    command->translation_override_.emplace(before.translation_override, after.translation_override);
  }
  if (Motion b = MotionOf(before.clip), a = MotionOf(after.clip); b != a) {
    command->motion_.emplace(std::move(b), std::move(a));
  }
  if (before.clips != after.clips || before.clip_index != after.clip_index) {
    command->shelf_.emplace(Shelf{before.clips, before.clip_index},
                            Shelf{after.clips, after.clip_index});
  }
  if (before.clip.name != after.clip.name)
    command->clip_name_.emplace(before.clip.name, after.clip.name);
  const bool empty = command->tracks_.empty() && !command->range_ && !command->handles_ &&
                     !command->pose_ && !command->translation_override_ && !command->motion_ &&
                     !command->shelf_ && !command->clip_name_;
  return empty ? nullptr : std::move(command);
}

void Command::Apply(DocumentState* state) const {
  for (const TrackChange& change : tracks_) SetTrack(&state->clip, change.bone, change.after);
  if (range_) state->range = range_->second;
  if (handles_) state->handles = handles_->second;
  if (pose_) state->pose_override = pose_->second;
  if (translation_override_) state->translation_override = translation_override_->second;
  if (motion_) SetMotion(motion_->second, &state->clip);
  if (shelf_) std::tie(state->clips, state->clip_index) = shelf_->second;
  if (clip_name_) state->clip.name = clip_name_->second;
}

void Command::Revert(DocumentState* state) const {
  for (const TrackChange& change : tracks_) SetTrack(&state->clip, change.bone, change.before);
  if (range_) state->range = range_->first;
  if (handles_) state->handles = handles_->first;
  if (pose_) state->pose_override = pose_->first;
  if (translation_override_) state->translation_override = translation_override_->first;
  if (motion_) SetMotion(motion_->first, &state->clip);
  if (shelf_) std::tie(state->clips, state->clip_index) = shelf_->first;
  if (clip_name_) state->clip.name = clip_name_->first;
}

size_t Command::ByteSize() const {
  size_t bytes = sizeof(Command) + label_.size();
  for (const TrackChange& change : tracks_) {
    bytes += sizeof(TrackChange) + TrackBytes(change.before) + TrackBytes(change.after);
  }
  if (handles_) {
    bytes += (handles_->first.size() + handles_->second.size()) * sizeof(rig::IkHandleSetup);
  }
  if (pose_) bytes += (pose_->first.size() + pose_->second.size()) * sizeof(Vec3);
  if (translation_override_) {
    bytes +=
        (translation_override_->first.size() + translation_override_->second.size()) * sizeof(Vec3);
  }
  if (motion_) bytes += MotionBytes(motion_->first) + MotionBytes(motion_->second);
  if (shelf_) {
    for (const auto* clips : {&shelf_->first.first, &shelf_->second.first}) {
      for (const animation::Clip& clip : *clips) {
        bytes += sizeof(clip) + static_cast<size_t>(clip.KeyCount()) * sizeof(animation::Key) +
                 MotionBytes(MotionOf(clip));
      }
    }
  }
  return bytes;
}

}  // namespace marionette::edit
