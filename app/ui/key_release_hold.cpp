#include "app/ui/key_release_hold.h"

#include <GLFW/glfw3.h>

#include <algorithm>
#include <utility>

namespace marionette::app {
namespace {

// Passes on and removes the releases of `key` in *events.
void Flush(int key, std::vector<KeyEvent>* events, const KeyReleaseHold::Forward& forward) {
  auto it = std::stable_partition(events->begin(), events->end(),
                                  [key](const KeyEvent& e) { return e.key != key; });
  for (auto e = it; e != events->end(); ++e) forward(*e);
  events->erase(it, events->end());
}

}  // namespace

void KeyReleaseHold::OnKey(const KeyEvent& event, const Forward& forward) {
  if (event.action == GLFW_PRESS) {
    // A new press after a held release: the release goes first, so the key ends up down.
    Flush(event.key, &due_, forward);
    Flush(event.key, &held_, forward);
    unseen_.insert(event.key);
  } else if (event.action == GLFW_RELEASE && unseen_.count(event.key) != 0) {
    held_.push_back(event);
    return;
  }
  forward(event);
}

void KeyReleaseHold::BeginFrame(const Forward& forward) {
  for (const KeyEvent& e : due_) forward(e);
  due_ = std::exchange(held_, {});
  unseen_.clear();
}

}  // namespace marionette::app
