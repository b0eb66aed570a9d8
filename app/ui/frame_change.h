// Whether a frame would draw anything other than what is on screen, so that an editor with
// nothing playing and nothing moving draws nothing: the bytes of what the frame draws (the 3D
// view's scene, app/render/scene_frame_bytes.h; the UI's draw data, draw_data_bytes.h; the
// framebuffer's size; whatever else the caller adds) against the last presented frame's.
#pragma once

#include <string>

namespace marionette::app {

class FrameChange {
 public:
  // True when `bytes` differ from the last presented frame's, or the screen was invalidated
  // since; `bytes` are then kept as the presented frame's (the caller presents it). False: the
  // screen already shows the frame, which may be skipped.
  bool Differs(std::string bytes);
  // The screen's pixels are no longer the last presented frame's (the window was exposed).
  void Invalidate() { valid_ = false; }

 private:
  std::string last_;
  bool valid_ = false;
};

}  // namespace marionette::app
