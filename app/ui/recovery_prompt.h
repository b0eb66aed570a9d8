// The modal shown at start when the document has a recovery file newer than itself (autosaved
// changes a crash or a kill left behind): Recover, Open Saved File, or Discard. Enter recovers,
// Esc opens the saved file and keeps the recovery file (File ▸ Recover Last Session still lists
// it); only Discard deletes it.
#pragma once

#include <imgui.h>

#include <map>
#include <optional>
#include <string>

#include "core/edit/recovery_store.h"

namespace marionette::app {

enum class RecoveryAnswer { kRecover, kOpenSaved, kDiscard };

// Draws the modal for `entry` this frame; the answer once given, nullopt while it waits.
// `buttons` gets each button's centre in window pixels ("Recover", "Open Saved File", "Discard")
// for the report file.
std::optional<RecoveryAnswer> DrawRecoveryPrompt(const edit::RecoveryEntry& entry,
                                                 std::map<std::string, ImVec2>* buttons);

// The popup's title, which OpenModal reports as "recovery".
inline constexpr const char* kRecoveryPopup = "Recover unsaved changes";

}  // namespace marionette::app
