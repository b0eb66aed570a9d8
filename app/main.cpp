// marionette: the editor (no verb) or one command-line verb (DESIGN §5, app/cli/command_line.h).
#include "app/cli/command_line.h"
#include "app/ui/editor_window.h"

int main(int argc, char** argv) {
  using namespace marionette;
  return cli::RunCommandLine(argc, argv, [](const cli::EditorLaunch& launch) {
    return app::RunEditorWindow(launch.file, {.benchmark_frames = launch.benchmark_frames});
  });
}
