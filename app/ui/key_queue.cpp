#include "app/ui/key_queue.h"

#include <GLFW/glfw3.h>

#include <utility>

namespace marionette::app {
namespace {

std::vector<KeyPress>& Queue() {
  static std::vector<KeyPress> queue;
  return queue;
}

void OnKey(GLFWwindow* /*window*/, int key, int /*scancode*/, int action, int mods) {
  if (action != GLFW_PRESS && action != GLFW_REPEAT) return;
  Queue().push_back({key, (mods & GLFW_MOD_CONTROL) != 0, (mods & GLFW_MOD_SHIFT) != 0,
                     (mods & GLFW_MOD_ALT) != 0, action == GLFW_REPEAT});
}

// The presses TakeKeyPresses took last.
std::vector<KeyPress>& ThisFrame() {
  static std::vector<KeyPress> presses;
  return presses;
}

}  // namespace

void InstallKeyQueue(GLFWwindow* window) { glfwSetKeyCallback(window, OnKey); }

std::vector<KeyPress> TakeKeyPresses() {
  ThisFrame() = std::exchange(Queue(), {});
  return ThisFrame();
}

const std::vector<KeyPress>& PressesThisFrame() { return ThisFrame(); }

bool PressedThisFrame(int key) {
  for (const KeyPress& press : ThisFrame()) {
    if (press.key == key) return true;
  }
  return false;
}

}  // namespace marionette::app
