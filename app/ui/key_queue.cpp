#include "app/ui/key_queue.h"

#include <GLFW/glfw3.h>

#include <utility>

#include "app/ui/key_release_hold.h"

namespace marionette::app {
namespace {

std::vector<KeyPress>& Queue() {
  static std::vector<KeyPress> queue;
  return queue;
}

// Dear ImGui's key callback, which OnKey passes every event on to (some releases held back).
GLFWkeyfun& ImGuiKeyCallback() {
  static GLFWkeyfun callback = nullptr;
  return callback;
}

KeyReleaseHold& Hold() {
  static KeyReleaseHold hold;
  return hold;
}

GLFWwindow*& Window() {
  static GLFWwindow* window = nullptr;
  return window;
}

void ToImGui(const KeyEvent& e) {
  if (ImGuiKeyCallback() != nullptr) {
    ImGuiKeyCallback()(Window(), e.key, e.scancode, e.action, e.mods);
  }
}

void OnKey(GLFWwindow* /*window*/, int key, int scancode, int action, int mods) {
  if (action == GLFW_PRESS || action == GLFW_REPEAT) {
    Queue().push_back({key, (mods & GLFW_MOD_CONTROL) != 0, (mods & GLFW_MOD_SHIFT) != 0,
                       (mods & GLFW_MOD_ALT) != 0, action == GLFW_REPEAT});
  }
  Hold().OnKey({key, scancode, action, mods}, ToImGui);
}

// The presses TakeKeyPresses took last.
std::vector<KeyPress>& ThisFrame() {
  static std::vector<KeyPress> presses;
  return presses;
}

}  // namespace

void InstallKeyQueue(GLFWwindow* window) {
  Window() = window;
  ImGuiKeyCallback() = glfwSetKeyCallback(window, OnKey);
}

void BeginKeyFrame() { Hold().BeginFrame(ToImGui); }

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
