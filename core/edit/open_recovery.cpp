#include "core/edit/open_recovery.h"

#include "core/base/error_location.h"
#include "core/edit/open_rig_file.h"
#include "core/io/json_access.h"
#include "core/io/keyframe_recovery.h"

namespace marionette::edit {

Result<RecoveredDocument> OpenRecovery(const std::string& path) {
  Result<io::RigFile> file = OpenRigFile(path, {.automatic_weights = true, .choice = {}});
  if (!file.ok()) return file.error();
  if (file->kind != io::RigFileKind::kKeyframeFile) {
    return MakeError(BaseName(path), "", "not a recovery file (not a keyframe file)");
  }
  Result<io::JsonDocument> json = io::JsonDocument::Read(path);
  if (!json.ok()) return json.error();
  Result<std::optional<io::KeyframeRecovery>> recovery =
      io::ReadKeyframeRecovery(json->root(), file->rig.skeleton.size());
  if (!recovery.ok()) return recovery.error();
  if (!recovery->has_value()) {
    return MakeError(BaseName(path), "", "not a recovery file (no \"recovery\" member)");
  }
  io::KeyframeRecovery& kept = **recovery;
  RecoveredDocument recovered;
  recovered.playhead = kept.playhead;
  recovered.opened.warnings = std::move(file->warnings);
  file->path = kept.document;
  file->clip.name = kept.clip;
  recovered.opened.document = DocumentFromRigFile(std::move(file).value(), std::move(kept.pose));
  return recovered;
}

}  // namespace marionette::edit
