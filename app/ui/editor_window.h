// The editor's top-level window: a GLFW window with an OpenGL 3.3 core context, Dear ImGui on top.
#pragma once

#include <string>

namespace marionette::app {

// Opens `file_or_empty` (a path as typed by the user; "" = the default character,
// cli::DefaultCharacterPath) as a document, then the editor window on it, and runs its event loop
// until the window is closed, File > Quit is chosen or Ctrl+Q is pressed. Returns the process exit
// code: 0 after a normal close; 2 when the file cannot be opened, 1 when no window can be opened
// (no display, or no OpenGL 3.3 core context), each after one line on stderr saying why.
// The environment variable MARIONETTE_EXIT_AFTER_FRAMES=N (N > 0) closes the window with 0 after N
// frames, so tests can run the real window without input.
int RunEditorWindow(const std::string& file_or_empty);

}  // namespace marionette::app
