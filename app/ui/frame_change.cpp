#include "app/ui/frame_change.h"

#include <utility>

namespace marionette::app {

bool FrameChange::Differs(std::string bytes) {
  if (valid_ && bytes == last_) return false;
  last_ = std::move(bytes);
  valid_ = true;
  return true;
}

}  // namespace marionette::app
