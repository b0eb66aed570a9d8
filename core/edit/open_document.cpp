#include "core/edit/open_document.h"

#include <cmath>

namespace marionette::edit {

std::unique_ptr<Document> DocumentFromSeedRig(io::SeedRig seed, const std::string& path) {
  DocumentState state;
  state.clip = std::move(seed.clip);
  const double end = state.clip.EndTime();
  state.range.fps = 24.0;
  state.range.start_frame = 0;
  state.range.end_frame =
      state.clip.KeyCount() > 0 ? static_cast<int>(std::ceil(end * state.range.fps - 1e-9)) : 48;
  for (int bone : seed.ik_handle_bones) state.handles.push_back({bone, false});
  return std::make_unique<Document>(std::move(seed.rig), std::move(state), path);
}

Result<OpenedDocument> OpenDocument(const std::string& path) {
  Result<io::SeedRig> seed = io::ReadSeedRig(path);
  if (!seed.ok()) return seed.error();
  OpenedDocument opened;
  opened.warnings = seed->warnings;
  opened.document = DocumentFromSeedRig(std::move(seed).value(), path);
  return opened;
}

}  // namespace marionette::edit
