// The main menu bar: File, Edit, View and Help. View toggles and the skinning choice change
// their flags in place (pointer in); everything else comes back as the Action to dispatch, so
// the menu and the shortcuts take one path.
#pragma once

#include <string>
#include <vector>

#include "app/ui/app_action.h"
#include "app/ui/recent_files.h"
#include "app/ui/viewport.h"
#include "core/edit/editor.h"
#include "core/edit/recovery_store.h"

namespace marionette::app {

struct MenuChoice {
  Action action = Action::kNone;
  std::string path;         // with kOpen: the recent file picked ("" = choose one)
  bool show_about = false;  // Help > About
};

// Draws the menu bar for this frame; returns what was chosen.
// File ▸ Recover Last Session lists `recoveries` (recovery_store.h); picking one is kOpen with the
// recovery file's path.
MenuChoice DrawMenuBar(edit::Editor* editor, ViewOptions* view, const RecentFiles& recent,
                       const std::vector<edit::RecoveryEntry>& recoveries);

}  // namespace marionette::app
