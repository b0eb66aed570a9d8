// Commands: the only way a document changes (DESIGN §3). A command holds just the parts of the
// state it changed, before and after, so applying and reverting are exact and memory stays
// proportional to what changed.
#pragma once

#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "core/edit/document_state.h"

namespace marionette::edit {

class Command {
 public:
  // The difference between two states, or nullptr when they are equal (nothing to undo).
  static std::unique_ptr<Command> FromStates(std::string label, const DocumentState& before,
                                             const DocumentState& after);

  void Apply(DocumentState* state) const;   // do / redo: the changed parts take their after value
  void Revert(DocumentState* state) const;  // undo: the changed parts take their before value
  const std::string& label() const { return label_; }
  size_t ByteSize() const;  // approximate heap bytes held, for the history's memory cap

  // What a clip holds besides its rotation tracks: its translation and scale tracks and root
  // translation (kept whole when a command changes them).
  struct Motion {
    std::vector<animation::VectorTrack> translations, scales;
    std::vector<animation::TranslationKey> root_translation;
    bool operator==(const Motion&) const = default;
  };

 private:
  struct TrackChange {
    int bone = -1;
    std::optional<animation::Track> before, after;  // nullopt: the bone had / has no track
  };
  std::string label_;
  std::vector<TrackChange> tracks_;
  std::optional<std::pair<animation::TimeRange, animation::TimeRange>> range_;
  std::optional<std::pair<std::vector<rig::IkHandleSetup>, std::vector<rig::IkHandleSetup>>>
      handles_;
  std::optional<std::pair<std::vector<Vec3>, std::vector<Vec3>>> pose_;
  std::optional<std::pair<std::vector<Vec3>, std::vector<Vec3>>> translation_override_;
  std::optional<std::pair<Motion, Motion>> motion_;
  // The document's other clips and which one is edited (DocumentState::clips, clip_index).
  using Shelf = std::pair<std::vector<animation::Clip>, int>;
  std::optional<std::pair<Shelf, Shelf>> shelf_;
  std::optional<std::pair<std::string, std::string>> clip_name_;
};

}  // namespace marionette::edit
