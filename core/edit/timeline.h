// Timeline: the playhead and playback (view state, not undoable). Times are seconds; frames are
// at k / fps. Playback advances by real elapsed time, not by counted frames.
#pragma once

#include "core/animation/time_range.h"
#include "core/animation/track.h"

namespace marionette::edit {

class Timeline {
 public:
  double playhead() const { return playhead_; }
  bool playing() const { return playing_; }
  bool looping() const { return loop_; }

  void SetLooping(bool loop) { loop_ = loop; }
  void Play() { playing_ = true; }
  void Pause() { playing_ = false; }
  void TogglePlay() { playing_ = !playing_; }

  // Moves the playhead to t, clamped to the range.
  void SetPlayhead(double t, const animation::TimeRange& range);

  // Advances a playing playhead by `elapsed` seconds of wall time; past the end it wraps to the
  // start (loop) or stops at the end (clamp, which also pauses). Returns whether it moved.
  bool Advance(double elapsed, const animation::TimeRange& range);

  // Steps by `frames` whole frames from the nearest frame to the playhead, clamped to the range.
  void StepFrames(int frames, const animation::TimeRange& range);
  void JumpToStart(const animation::TimeRange& range) { SetPlayhead(range.StartSeconds(), range); }
  void JumpToEnd(const animation::TimeRange& range) { SetPlayhead(range.EndSeconds(), range); }

  // The first key time after (before) the playhead over all tracks, if any; returns whether
  // the playhead moved. Keys within half a microsecond of the playhead do not count.
  bool JumpToNextKey(const animation::Clip& clip, const animation::TimeRange& range);
  bool JumpToPreviousKey(const animation::Clip& clip, const animation::TimeRange& range);

  // The frame number nearest to the playhead.
  int CurrentFrame(const animation::TimeRange& range) const;

 private:
  double playhead_ = 0.0;
  bool playing_ = false;
  bool loop_ = true;
};

// Frame k at `fps` in seconds, and seconds to the nearest frame.
double FrameToSeconds(int frame, double fps);
int SecondsToNearestFrame(double seconds, double fps);

}  // namespace marionette::edit
