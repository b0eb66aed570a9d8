// A clip's frame rate and frame range: how seconds map to frames on the timeline.
#pragma once

namespace marionette::animation {

struct TimeRange {
  double fps = 24.0;    // frames per second, > 0
  int start_frame = 0;  // first frame of the playback range
  int end_frame = 48;   // last frame, ≥ start_frame

  double StartSeconds() const { return start_frame / fps; }
  double EndSeconds() const { return end_frame / fps; }
  bool operator==(const TimeRange&) const = default;
};

}  // namespace marionette::animation
