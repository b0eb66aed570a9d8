// The editor's top-level window: a GLFW window with an OpenGL 3.3 core context, Dear ImGui on top,
// running the EditorApp.
#pragma once

#include <string>

namespace marionette::app {

struct WindowOptions {
  // > 0: run this many frames of playback, then as many of an IK drag, print frame-time
  // statistics and exit (vsync off).
  int benchmark_frames = 0;
};

// Opens `file_or_empty` (a path as typed by the user; "" = the default character,
// DefaultCharacterPath) as a document, then the editor window on it, and runs its event loop
// until the user quits (asking first about unsaved changes). Returns the process exit code: 0
// after a normal close; 2 when the file cannot be opened, 1 when no window can be opened (no
// display, or no OpenGL 3.3 core context), each after one line on stderr saying why.
// Environment: MARIONETTE_EXIT_AFTER_FRAMES=N (N > 0) closes the window with 0 after N frames
// (without asking), so tests can run the real window; MARIONETTE_REPORT_FILE=PATH writes the
// window's state there after each frame (app_report.h).
int RunEditorWindow(const std::string& file_or_empty, const WindowOptions& options = {});

}  // namespace marionette::app
