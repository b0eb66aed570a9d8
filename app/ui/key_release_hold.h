// Holds back key releases that Dear ImGui 1.86 would otherwise never see pressed. Its GLFW backend
// only marks keys down or up, and a frame reads which are down when it starts, so a key pressed
// and released between two frames (a quick tap while a frame draws; X input sent by tools) is
// lost to every widget: Enter in a text field, Ctrl+A. A release of a key pressed since the last
// frame began is passed on when the next frame begins instead, after one frame has seen it down.
// Plain logic over key events (GLFW codes), tested without a window.
#pragma once

#include <functional>
#include <set>
#include <vector>

namespace marionette::app {

struct KeyEvent {
  int key = 0, scancode = 0, action = 0, mods = 0;  // as GLFW's key callback gives them
};

class KeyReleaseHold {
 public:
  using Forward = std::function<void(const KeyEvent&)>;

  // An event from GLFW: passed on to `forward` now, or (a release of a key no frame has seen
  // down) held until the frame after the one that sees it down begins.
  void OnKey(const KeyEvent& event, const Forward& forward);
  // Call as a frame begins, before the UI reads the keys: passes on the releases held before
  // the previous frame began.
  void BeginFrame(const Forward& forward);

 private:
  std::set<int> unseen_;        // keys pressed since the last frame began
  std::vector<KeyEvent> held_;  // releases of those, to pass on when the next frame begins
  std::vector<KeyEvent> due_;   // releases to pass on when this frame's successor begins
};

}  // namespace marionette::app
