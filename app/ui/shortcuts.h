// The keyboard shortcuts (as in Blender where Blender has one), their list for Help ▸ Shortcuts
// and the README, and the lookup from this frame's key presses to an Action.
#pragma once

#include <span>

#include "app/ui/app_action.h"

namespace marionette::app {

struct Shortcut {
  const char* keys;         // as shown to the user, e.g. "Ctrl+Shift+Z"
  const char* description;  // what it does
  Action action;
};

// Every shortcut, in the order Help ▸ Shortcuts lists them.
std::span<const Shortcut> AllShortcuts();

// A key and its modifiers bound to an action.
struct KeyBinding {
  int key;  // GLFW key code
  bool ctrl, shift, alt;
  Action action;
};

// Every binding ShortcutFor looks up.
std::span<const KeyBinding> AllBindings();

struct KeyPress;

// The action bound to a key press (GLFW key code and modifiers), or kNone. Auto-repeat only
// repeats frame stepping.
Action ShortcutFor(const KeyPress& press);

}  // namespace marionette::app
