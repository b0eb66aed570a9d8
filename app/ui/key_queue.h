// Key presses queued as GLFW reports them, so that a key pressed and released between two frames
// still counts (ImGui 1.86 only sees which keys are down when a frame starts).
#pragma once

#include <vector>

struct GLFWwindow;

namespace marionette::app {

struct KeyPress {
  int key = 0;  // GLFW key code
  bool ctrl = false, shift = false, alt = false;
  bool repeat = false;  // auto-repeat while held
};

// Sets the window's key callback, which passes every event on to Dear ImGui's (call after
// ImGui's GLFW backend installed its own), holding back releases ImGui would not see pressed
// (key_release_hold.h).
void InstallKeyQueue(GLFWwindow* window);
// Call as each frame begins, before Dear ImGui's NewFrame: passes on the held releases that are
// due.
void BeginKeyFrame();
// The presses since the last call, oldest first; they are also this frame's presses for
// PressedThisFrame until the next call.
std::vector<KeyPress> TakeKeyPresses();
// Whether `key` (a GLFW key code, any modifiers) was pressed since the frame began: for modals
// (Enter, Esc) that must not miss a quick tap.
bool PressedThisFrame(int key);
// This frame's presses (what TakeKeyPresses returned last), oldest first: for modal tools that
// read keys in order with their modifiers.
const std::vector<KeyPress>& PressesThisFrame();

}  // namespace marionette::app
