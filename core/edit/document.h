// Document: the rig, the keyframe tracks, the IK handle set-up and the file it came from
// (DESIGN §3). Its API is const; only commands (through UndoStack and Interaction) change it.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "core/edit/document_state.h"
#include "core/rig/rig.h"

namespace marionette::edit {

// What the document was opened from besides its rig: the skin it was made of (index and name in
// the file) and the file's clips as they were opened (what a save compares with to keep only the
// clips that were edited).
struct DocumentSource {
  int skin_index = 0;
  std::string skin_name;
  std::vector<animation::Clip> clips;
};

class Document {
 public:
  // Tracks of `state` are sorted by bone; a pose override must have #bones entries or none.
  // `path` is the file the document was opened from (or saved to); `rig_path` the rig file it
  // animates ("" = the same as path, for a document opened from a rig).
  Document(rig::Rig rig, DocumentState state, std::string path, std::string rig_path = "",
           DocumentSource source = {});

  const rig::Rig& rig() const { return rig_; }
  const DocumentState& state() const { return state_; }
  const std::string& path() const { return path_; }
  const std::string& rig_path() const { return rig_path_; }
  int bone_count() const { return rig_.skeleton.size(); }
  const DocumentSource& source() const { return source_; }
  // The clips in file order with the edited one in its place (DocumentState::clips).
  std::vector<animation::Clip> AllClips() const;

  // A number that changes whenever the state may have changed, unique across documents (two
  // documents never share one): caches of what is computed from the state key on it.
  uint64_t revision() const { return revision_; }

  // The pose shown at time t (seconds): the pose override when there is one, else the clip
  // sampled at t. #bones xzx angles, degrees.
  std::vector<Vec3> PoseAt(double t) const;

 private:
  friend class UndoStack;
  friend class Interaction;
  friend class Editor;  // sets the path after Save As

  // Write access to the state; a new revision.
  DocumentState& mutable_state() {
    revision_ = NextRevision();
    return state_;
  }
  static uint64_t NextRevision();

  rig::Rig rig_;
  DocumentState state_;
  std::string path_;
  std::string rig_path_;
  DocumentSource source_;
  uint64_t revision_ = NextRevision();
};

}  // namespace marionette::edit
