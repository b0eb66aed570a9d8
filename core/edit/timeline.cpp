#include "core/edit/timeline.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace marionette::edit {

double FrameToSeconds(int frame, double fps) { return frame / fps; }

int SecondsToNearestFrame(double seconds, double fps) {
  return static_cast<int>(std::lround(seconds * fps));
}

void Timeline::SetPlayhead(double t, const animation::TimeRange& range) {
  playhead_ = std::clamp(t, range.StartSeconds(), range.EndSeconds());
}

bool Timeline::Advance(double elapsed, const animation::TimeRange& range) {
  if (!playing_ || elapsed <= 0) return false;
  const double start = range.StartSeconds(), end = range.EndSeconds();
  const double length = end - start;
  double t = playhead_ + elapsed;
  if (t > end) {
    if (loop_ && length > 0) {
      t = start + std::fmod(t - start, length);
    } else {
      t = end;
      playing_ = false;
    }
  }
  const bool moved = t != playhead_;
  playhead_ = std::clamp(t, start, end);
  return moved;
}

void Timeline::StepFrames(int frames, const animation::TimeRange& range) {
  const int frame = std::clamp(CurrentFrame(range) + frames, range.start_frame, range.end_frame);
  playhead_ = FrameToSeconds(frame, range.fps);
}

int Timeline::CurrentFrame(const animation::TimeRange& range) const {
  return SecondsToNearestFrame(playhead_, range.fps);
}

bool Timeline::JumpToNextKey(const animation::Clip& clip, const animation::TimeRange& range) {
  const std::optional<double> next = animation::NextKeyTime(clip, playhead_);
  if (next) SetPlayhead(*next, range);
  return next.has_value();
}

bool Timeline::JumpToPreviousKey(const animation::Clip& clip, const animation::TimeRange& range) {
  const std::optional<double> previous = animation::PreviousKeyTime(clip, playhead_);
  if (previous) SetPlayhead(*previous, range);
  return previous.has_value();
}

}  // namespace marionette::edit
