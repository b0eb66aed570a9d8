// The status bar along the window's bottom: frame time, the last IK solve, the skinning (with
// DQS's warning when bones scale or shear), the file, whether it has unsaved changes, and the last
// autosave or export.
#pragma once

#include <string>

#include "app/ui/viewport.h"
#include "core/edit/editor.h"

namespace marionette::app {

// What autosave or an export last did, for the status bar: "autosaved 17:42:10", "exported
// fox.glb: 2655 keys (a bake at every frame: 2655), worst error 1.46e-13 (tolerance 0.00139)"
// (edit::DescribeExport), or a failure to warn of.
struct AutosaveNote {
  std::string text;  // "" = nothing to show
  bool failed = false;
};

// Draws it at window pixels (0, y), `width` by `height`; `frame_ms` is the smoothed frame time
// while playing or dragging (0: none yet).
void DrawStatusBar(const edit::Editor& editor, const Viewport& viewport, double frame_ms,
                   const AutosaveNote& autosave, float y, float width, float height);

}  // namespace marionette::app
