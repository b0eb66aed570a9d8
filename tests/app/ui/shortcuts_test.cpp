// The shortcut list (Help ▸ Shortcuts) and the README's table say the same.
#include "app/ui/shortcuts.h"

#include <gtest/gtest.h>

#include <fstream>
#include <set>
#include <sstream>
#include <string>
#include <tuple>

#include "app/ui/key_queue.h"

namespace marionette::app {
namespace {

std::string Readme() {
  std::ifstream in(std::string(MARIONETTE_SOURCE_DIR) + "/README.md");
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

TEST(Shortcuts, TheReadmeListsEveryShortcut) {
  const std::string readme = Readme();
  for (const Shortcut& s : AllShortcuts()) {
    const std::string row = std::string("| ") + s.keys + " | " + s.description + " |";
    EXPECT_NE(readme.find(row), std::string::npos) << "README.md lacks the row: " << row;
  }
}

TEST(Shortcuts, KeysMapToTheirActions) {
  // GLFW key codes: I = 73, S = 83, Z = 90, Space = 32, Right = 262.
  EXPECT_EQ(ShortcutFor({73, false, false, false, false}), Action::kInsertKey);
  EXPECT_EQ(ShortcutFor({73, false, false, true, false}), Action::kDeleteKey);
  EXPECT_EQ(ShortcutFor({73, false, true, false, false}), Action::kToggleIkHandle);
  EXPECT_EQ(ShortcutFor({83, true, false, false, false}), Action::kSave);
  EXPECT_EQ(ShortcutFor({83, true, true, false, false}), Action::kSaveAs);
  EXPECT_EQ(ShortcutFor({90, true, false, false, false}), Action::kUndo);
  EXPECT_EQ(ShortcutFor({90, true, true, false, false}), Action::kRedo);
  EXPECT_EQ(ShortcutFor({32, false, false, false, false}), Action::kPlayPause);
  EXPECT_EQ(ShortcutFor({262, false, false, false, true}), Action::kNextFrame);  // repeats
  EXPECT_EQ(ShortcutFor({73, false, false, false, true}), Action::kNone);        // no repeat
  EXPECT_EQ(ShortcutFor({83, false, false, false, false}), Action::kNone);       // plain S
}

TEST(Shortcuts, NoTwoBindingsShareAKeyAndModifiers) {
  std::set<std::tuple<int, bool, bool, bool>> keys;
  for (const KeyBinding& b : AllBindings()) {
    EXPECT_TRUE(keys.insert({b.key, b.ctrl, b.shift, b.alt}).second)
        << "key " << b.key << " ctrl " << b.ctrl << " shift " << b.shift << " alt " << b.alt;
  }
  std::set<std::string> shown;  // and the list shows each key once
  for (const Shortcut& s : AllShortcuts()) EXPECT_TRUE(shown.insert(s.keys).second) << s.keys;
}

}  // namespace
}  // namespace marionette::app
