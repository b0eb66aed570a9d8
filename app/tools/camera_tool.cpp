#include "app/tools/camera_tool.h"

namespace marionette::app {

bool CameraTool::Begin(const MousePress& press) {
  if (press.middle) {
    mode_ = press.shift || press.alt ? Mode::kPan : Mode::kOrbit;
  } else if (press.left && press.alt) {
    mode_ = press.shift ? Mode::kPan : Mode::kOrbit;
  }
  return active();
}

void CameraTool::Drag(view::OrbitCamera* camera, double dx, double dy, double view_height) const {
  if (mode_ == Mode::kOrbit) camera->Orbit(dx, dy);
  if (mode_ == Mode::kPan) camera->Pan(dx, dy, view_height);
}

}  // namespace marionette::app
