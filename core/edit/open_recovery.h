// Opening a recovery file (recovery_store.h) as the document it keeps.
#pragma once

#include <string>

#include "core/base/result.h"
#include "core/edit/open_document.h"

namespace marionette::edit {

struct RecoveredDocument {
  // The document as it was autosaved: its keys, range and IK handles, its unkeyed pose edit, and
  // its own file as path (a save goes there, not to the recovery file).
  OpenedDocument opened;
  double playhead = 0.0;  // seconds, where it was
};

// Opens the recovery file at `path` as OpenDocument opens a keyframe file. Errors name the file
// and the place; a keyframe file without a "recovery" member is an error ("x.keys.json: not a
// recovery file (no \"recovery\" member)"). Pass the result to an Editor, then call
// Editor::MarkRecovered(playhead): the document has unsaved changes.
Result<RecoveredDocument> OpenRecovery(const std::string& path);

}  // namespace marionette::edit
