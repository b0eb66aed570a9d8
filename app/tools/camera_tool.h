// Orbit, pan and zoom of the view's camera with the mouse, Blender's and Maya's bindings:
// middle drag or Alt+left drag orbits; Shift+middle, Alt+middle or Alt+Shift+left drag pans; the
// wheel zooms.
#pragma once

#include "core/view/orbit_camera.h"

namespace marionette::app {

// The buttons and modifiers of a press this frame.
struct MousePress {
  bool left = false, middle = false;  // clicked this frame
  bool shift = false, alt = false;
};

class CameraTool {
 public:
  // Starts orbiting or panning when `press` is one of the bindings; returns whether it did.
  bool Begin(const MousePress& press);
  // The mouse moved (dx, dy) viewport pixels while held; `view_height` in pixels (panning keeps
  // the point under the mouse).
  void Drag(view::OrbitCamera* camera, double dx, double dy, double view_height) const;
  void End() { mode_ = Mode::kNone; }
  bool active() const { return mode_ != Mode::kNone; }

 private:
  enum class Mode { kNone, kOrbit, kPan };
  Mode mode_ = Mode::kNone;
};

}  // namespace marionette::app
